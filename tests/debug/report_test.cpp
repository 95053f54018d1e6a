// Severity, ordering, JSON, input errors and the CLI of the failure finder.
#include "run_binary.hpp"
#include "scene.hpp"

#include "mot3d/io/errors.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace mot3d;
using namespace mot3d::test;

namespace {

Scene occlusion_scene() {
  Scene sc;
  for (int f = 0; f < 60; ++f) {
    SceneObject o{1, Category::Car, box_at(Category::Car, 5 + 0.8 * f, 3.0)};
    o.detected = f < 20 || f >= 35;
    sc.frames.push_back({o});
  }
  return sc;
}

int run(const std::string& args) { return mot3d::test::run_mot3d(args); }

}  // namespace

TEST(FailureReport, SeverityOrdersIdentityErrorsFirstThenByPersistence) {
  EXPECT_DOUBLE_EQ(debug::severity_of(debug::FailureKind::IdSwitch, 1), 3.01);
  EXPECT_DOUBLE_EQ(debug::severity_of(debug::FailureKind::Fragmentation, 250), 3.0);
  EXPECT_DOUBLE_EQ(debug::severity_of(debug::FailureKind::Miss, 40), 1.4);
  std::vector<debug::FailureEvent> ev(4);
  ev[0].kind = debug::FailureKind::Miss, ev[0].run = 90, ev[0].frame = 1;
  ev[1].kind = debug::FailureKind::IdSwitch, ev[1].run = 1, ev[1].frame = 9;
  ev[2].kind = debug::FailureKind::Fragmentation, ev[2].run = 20, ev[2].frame = 5;
  ev[3].kind = debug::FailureKind::Fragmentation, ev[3].run = 20, ev[3].frame = 2;
  for (auto& e : ev) e.severity = debug::severity_of(e.kind, e.run);
  debug::sort_events(ev);
  EXPECT_EQ(ev[0].frame, 9);
  EXPECT_EQ(ev[1].frame, 2);  // ties: by frame
  EXPECT_EQ(ev[2].frame, 5);
  EXPECT_EQ(ev[3].frame, 1);
}

TEST(FailureReport, JsonHoldsEveryEventAndTheCounts) {
  const SceneRun r = run_scene(occlusion_scene(), "json");
  const auto rep = inspect_scene(r, Category::Car);
  const std::string path = r.dir + "/f.json";
  debug::write_failures_json(path, rep);
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("format"), "mot3d-failures");
  ASSERT_EQ(j.at("events").size(), rep.events.size());
  EXPECT_EQ(j.at("events")[0].at("kind"), "fragmentation");
  EXPECT_EQ(j.at("events")[0].at("stage"), "termination_birth");
  EXPECT_EQ(j.at("counts").at("fragmentations"), 1);
  EXPECT_EQ(j.at("counts").at("misses"), rep.misses);
  EXPECT_NE(debug::format_failures(rep, 2).find("more events"), std::string::npos);
}

TEST(FailureReport, BadInputThrowsAndNamesTheFile) {
  const SceneRun r = run_scene(occlusion_scene(), "badinput");
  debug::InspectRequest q;
  q.trace = r.dir + "/nope";
  q.gt_dir = r.gt;
  q.results_dir = r.results;
  EXPECT_THROW(debug::find_failures(q), std::runtime_error);
  q.trace = r.trace;
  q.sequences = {"0001"};  // no such trace
  EXPECT_THROW(debug::find_failures(q), std::runtime_error);
  q.sequences = {};
  q.iou = 0;
  EXPECT_THROW(debug::find_failures(q), std::invalid_argument);
  q.iou = 0.25;
  // A truncated trace line: ParseError naming file and line.
  const std::string file = r.trace + "/0000.trace.jsonl";
  // The bad line comes after the header and one line per traced frame.
  std::size_t lines = 0;
  {
    std::ifstream in(file);
    for (std::string l; std::getline(in, l);) ++lines;
  }
  ASSERT_GT(lines, 10u);
  std::ofstream(file, std::ios::app) << "{\"sequence\":\"0000\",\"frame\":";
  try {
    debug::find_failures(q);
    FAIL() << "no error";
  } catch (const mot3d::io::ParseError& e) {
    EXPECT_EQ(e.line(), lines + 1);
    EXPECT_NE(std::string(e.what()).find("0000.trace.jsonl:" + std::to_string(lines + 1)), std::string::npos);
  }
}

TEST(InspectCli, WritesJsonAndFailsCleanly) {
  if (!std::filesystem::exists(MOT3D_BINARY)) GTEST_SKIP() << "mot3d binary not built";
  const SceneRun r = run_scene(occlusion_scene(), "cli");
  const std::string base = "inspect --trace " + r.trace + " --gt " + r.gt + " --results " + r.results;
  EXPECT_EQ(run(base + " --json " + r.dir + "/out.json --top 5"), 0);
  EXPECT_TRUE(std::filesystem::exists(r.dir + "/out.json"));
  EXPECT_EQ(run(base + " --category Truck --json " + r.dir + "/bad.json"), 1);
  EXPECT_EQ(run("inspect --trace " + r.dir + "/missing --gt " + r.gt + " --results " + r.results + " --json " + r.dir +
                "/bad.json"),
            1);
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/bad.json"));
  EXPECT_EQ(run(base + " --frame 36"), 1);  // --frame needs --sequence and --output
}
