// Folder-level evaluation and `mot3d eval`: seqmaps, missing and malformed files,
// frame counts, JSON output.
#include "eval_test_util.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

using namespace mot3d;
namespace fs = std::filesystem;

namespace {

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

// frame id type trunc occ alpha x1 y1 x2 y2 h w l x y z ry [score]
std::string car(int frame, int id, double x, const char* score = nullptr) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%d %d Car 0 0 0 100 100 200 200 1.5 2 4 %g 1.5 20 0%s%s\n", frame, id, x,
                score ? " " : "", score ? score : "");
  return buf;
}

struct Folder {
  std::string root, gt, res;
  explicit Folder(const std::string& name) : root(test::temp_dir(name)), gt(root + "/label_02"), res(root + "/res") {
    // 0000: GT frames 0..4 (one car), results match frames 0..3 and add one FP in frame 4.
    std::string g, r;
    for (int f = 0; f < 5; ++f) g += car(f, 1, 0);
    for (int f = 0; f < 4; ++f) r += car(f, 9, 0, "0.8");
    r += car(4, 7, 30, "0.8");
    write(gt + "/0000.txt", g);
    write(res + "/0000.txt", r);
    // 0001: GT only (its result file is missing).
    write(gt + "/0001.txt", car(0, 1, 0) + car(1, 1, 0));
  }
};

struct CommandResult {
  int status = -1;
  std::string out, err;
};

CommandResult run_cli(const std::string& args, const std::string& dir) {
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  const std::string cmd = std::string(MOT3D_BINARY) + " eval " + args + " >" + out + " 2>" + err;
  CommandResult r;
  const int st = std::system(cmd.c_str());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream o(out), e(err);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

}  // namespace

TEST(KittiFolders, MissingResultFileIsAnEmptySequenceWithAWarning) {
  Folder d("eval_missing");
  eval::KittiEvalRequest req;
  req.gt_dir = d.gt;
  req.results_dir = d.res;
  const auto rep = eval::evaluate_kitti(req);
  ASSERT_EQ(rep.sequences, (std::vector<std::string>{"0000", "0001"}));
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("0001.txt"), std::string::npos);
  const auto& c = rep.classes.at(0);
  EXPECT_EQ(c.best.tp, 4);
  EXPECT_EQ(c.best.fn, 1 + 2);  // 0000 frame 4 and both boxes of 0001
  EXPECT_EQ(c.best.fp, 1);
  EXPECT_EQ(c.sequences[1].clear.fn, 2);
}

TEST(KittiFolders, FrameCountFromGtOrSeqmap) {
  Folder d("eval_frames");
  eval::KittiEvalRequest req;
  req.gt_dir = d.gt;
  req.results_dir = d.res;
  req.sequences = {"0"};  // normalised to 0000
  // No seqmap: N = max GT frame + 1 = 5, read like a seqmap entry -> 6 frame slots.
  auto rep = eval::evaluate_kitti(req);
  EXPECT_EQ(rep.sequences, (std::vector<std::string>{"0000"}));
  EXPECT_DOUBLE_EQ(rep.classes[0].best.far, 1.0 / 6);
  // A seqmap saying N = 9 gives 10 slots.
  write(d.root + "/seqmap", "0000 empty 000000 000009\n");
  req.sequences.clear();
  req.seqmap = d.root + "/seqmap";
  rep = eval::evaluate_kitti(req);
  EXPECT_DOUBLE_EQ(rep.classes[0].best.far, 1.0 / 10);
}

TEST(KittiFolders, MalformedInputNamesFileAndLine) {
  Folder d("eval_bad");
  write(d.res + "/0000.txt", car(0, 9, 0, "0.8") + car(1, 9, 0, "0.8") + "2 9 Car 0 0 0 100 100 200 200 1.5 2 nan 0 1.5 20 0 0.8\n");
  eval::KittiEvalRequest req;
  req.gt_dir = d.gt;
  req.results_dir = d.res;
  try {
    eval::evaluate_kitti(req);
    FAIL() << "NaN accepted";
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(e.path().find("0000.txt"), std::string::npos);
  }
  write(d.root + "/seqmap", "0000 empty 000000 000009\n0001 empty 0 x\n");
  req.seqmap = d.root + "/seqmap";
  try {
    eval::read_seqmap(req.seqmap);
    FAIL() << "bad seqmap accepted";
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.line(), 2u);
  }
  write(d.root + "/seqmap", "0000 empty 000000 000009\n0005 empty 000000 000009\n");
  EXPECT_THROW(eval::evaluate_kitti(req), io::ParseError);  // no GT file for 0005
  write(d.root + "/seqmap", "\n");
  EXPECT_THROW(eval::read_seqmap(req.seqmap), io::ParseError);  // empty seqmap
}

#define REQUIRE_BINARY() \
  if (!fs::exists(MOT3D_BINARY)) GTEST_SKIP() << MOT3D_BINARY << " not built (build the mot3d target)"

TEST(EvalCli, PrintsTableAndWritesJson) {
  REQUIRE_BINARY();
  Folder d("eval_cli");
  const std::string json_path = d.root + "/out.json";
  const auto r = run_cli("--format kitti --gt " + d.gt + " --results " + d.res +
                             " --category all --iou 0.5 --json " + json_path,
                         d.root);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("sAMOTA"), std::string::npos);
  EXPECT_NE(r.out.find("overall"), std::string::npos);
  EXPECT_NE(r.err.find("warning"), std::string::npos);  // 0001 has no result file
  std::ifstream in(json_path);
  const auto j = nlohmann::json::parse(in);
  ASSERT_EQ(j["classes"].size(), 3u);
  EXPECT_EQ(j["classes"][0]["class"], "car");
  EXPECT_EQ(j["classes"][0]["TP"], 4);
  EXPECT_EQ(j["classes"][0]["FP"], 1);
  EXPECT_TRUE(j["classes"][0].contains("HOTA"));
  EXPECT_EQ(j["classes"][0]["per_sequence"].size(), 2u);
  EXPECT_TRUE(j.contains("overall"));
}

TEST(EvalCli, MaxRangeLeavesTheFalsePositiveBeyondItOut) {
  REQUIRE_BINARY();
  Folder d("eval_cli_range");  // the false positive is 36 m away (x 30, z 20)
  const std::string base = "--gt " + d.gt + " --results " + d.res + " --iou 0.5 --quiet --json " + d.root;
  ASSERT_EQ(run_cli(base + "/all.json", d.root).status, 0);
  const auto r = run_cli(base + "/near.json --max-range 30 --max-occlusion 1", d.root);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto all = nlohmann::json::parse(std::ifstream(d.root + "/all.json"));
  const auto near = nlohmann::json::parse(std::ifstream(d.root + "/near.json"));
  EXPECT_EQ(all["classes"][0]["FP"], 1);
  EXPECT_EQ(near["classes"][0]["FP"], 0);
  EXPECT_EQ(near["classes"][0]["TP"], 4);
  for (const char* bad : {" --max-range 0", " --max-range -5", " --max-occlusion 4"}) {
    const auto b = run_cli(base + "/bad.json" + bad, d.root);
    EXPECT_NE(b.status, 0) << bad;
    EXPECT_NE(b.err.find("--max-"), std::string::npos) << b.err;
    EXPECT_FALSE(fs::exists(d.root + "/bad.json"));
  }
}

TEST(EvalCli, BadInputExitsOneWithFileAndLineAndNoOutput) {
  REQUIRE_BINARY();
  Folder d("eval_cli_bad");
  write(d.res + "/0000.txt", car(0, 9, 0, "0.8") + "1 9 Car 0 0\n");
  const std::string json_path = d.root + "/out.json";
  const auto r = run_cli("--gt " + d.gt + " --results " + d.res + " --json " + json_path, d.root);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("0000.txt:2:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(json_path));
  for (const auto& e : fs::directory_iterator(d.root))
    EXPECT_EQ(e.path().filename().string().find("out.json"), std::string::npos) << e.path();
  const auto r2 = run_cli("--gt " + d.gt + " --results " + d.res + " --category Truck", d.root);
  EXPECT_EQ(r2.status, 1);
  const auto r3 = run_cli("--gt " + d.root + "/nope --results " + d.res, d.root);
  EXPECT_EQ(r3.status, 1);
  EXPECT_NE(r3.err.find("nope"), std::string::npos);
}
