// `mot3d demo` orchestration in-process: every step is a library call, the renderer is
// the caller's, and a failing step fails the demo with its message.
#include "mot3d/pipeline/demo.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace mot3d::pipeline {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> step_names(const DemoReport& r) {
  std::vector<std::string> out;
  for (const auto& s : r.steps) out.push_back(s.name);
  return out;
}

TEST(Demo, RunsEveryStepInProcessAndHandsTheRendererItsPaths) {
  const std::string dir = test::temp_dir("demo_all");
  DemoOptions o;
  o.output = dir;
  std::optional<DemoPaths> seen;
  bool seen_states = false;
  std::ostringstream text;
  const auto rep = run_demo(o, text, [&](const DemoPaths& p, bool with_states) {
    seen = p;
    seen_states = with_states;
  });
  ASSERT_TRUE(rep.ok) << text.str();
  // The embedded intersection has cars, pedestrians and a cyclist.
  EXPECT_EQ(step_names(rep), (std::vector<std::string>{"simulate", "track", "eval Car", "eval Pedestrian",
                                                       "eval Cyclist", "render"}));
  EXPECT_TRUE(fs::is_regular_file(dir + "/data/label_02/0000.txt"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/tracks/0000.txt"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/states/0000.jsonl"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/metrics_Car.json"));
  ASSERT_TRUE(seen);
  EXPECT_TRUE(seen_states);
  EXPECT_EQ(seen->states, dir + "/states");
  EXPECT_EQ(seen->video, dir + "/demo.mp4");
  EXPECT_NE(text.str().find("Metrics (KITTI protocol"), std::string::npos) << text.str();
  fs::remove_all(dir);
}

TEST(Demo, FailingStepFailsTheDemoWithItsMessageAndSkipsWhatDependsOnIt) {
  const std::string dir = test::temp_dir("demo_fail");
  DemoOptions o;
  o.output = dir;
  o.scenario = dir + "/missing.yaml";
  std::ostringstream text;
  bool rendered = false;
  const auto rep = run_demo(o, text, [&](const DemoPaths&, bool) { rendered = true; });
  EXPECT_FALSE(rep.ok);
  EXPECT_FALSE(rendered);
  EXPECT_EQ(step_names(rep), (std::vector<std::string>{"simulate", "track", "eval", "render"}));
  EXPECT_NE(text.str().find("simulate ... FAILED: "), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("missing.yaml"), std::string::npos) << "the error names the file: " << text.str();
  fs::remove_all(dir);
}

TEST(Demo, RendererErrorFailsTheDemo) {
  const std::string dir = test::temp_dir("demo_render_fail");
  DemoOptions o;
  o.output = dir;
  o.scenario = std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/occlusion.yaml";
  std::ostringstream text;
  const auto rep = run_demo(o, text, [](const DemoPaths&, bool) { throw std::runtime_error("encoder broke"); });
  EXPECT_FALSE(rep.ok);
  EXPECT_NE(text.str().find("render ... FAILED: encoder broke"), std::string::npos) << text.str();
  fs::remove_all(dir);
}

TEST(Demo, WithoutARendererTheRenderStepIsSkipped) {
  const std::string dir = test::temp_dir("demo_norender");
  DemoOptions o;
  o.output = dir;
  o.scenario = std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/occlusion.yaml";
  o.seed = "5";
  std::ostringstream text;
  const auto rep = run_demo(o, text);
  EXPECT_TRUE(rep.ok) << text.str();
  EXPECT_NE(text.str().find("render ... skipped (this build has no renderer)"), std::string::npos) << text.str();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::pipeline
