// `mot3d eval --each-sequence` (every sequence evaluated on its own) split with --shard I/N
// and put together by `mot3d merge`: 1, 2 and 3 parts give the files one run writes, byte for
// byte, on a simulated dataset and on the KITTI train split; a one-sequence report is what
// `mot3d eval --json` writes for that sequence alone; --shard of the pooled metrics and merges
// of incomplete, duplicated or foreign parts are refused.
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

namespace fs = std::filesystem;
using mot3d::test::run_mot3d;
using mot3d::test::run_shell;
using mot3d::test::slurp;

namespace {

// Every file under `dir` (relative name -> bytes).
std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).generic_string()] = slurp(e.path().string());
  return out;
}

// The files of `dir` equal `expected` (names and bytes).
void expect_same_files(const std::map<std::string, std::string>& expected, const std::string& dir, const std::string& what) {
  const auto got = files_of(dir);
  for (const auto& [name, bytes] : expected) {
    const auto it = got.find(name);
    if (it == got.end()) ADD_FAILURE() << what << ": " << name << " missing";
    else EXPECT_TRUE(it->second == bytes) << what << ": " << name << " differs";
  }
  for (const auto& [name, bytes] : got) EXPECT_TRUE(expected.count(name)) << what << ": extra file " << name;
}

// `eval_args` once with --each-sequence, then split into 1, 2 and 3 parts and merged (parts
// given in reverse order): the same files each time. Returns the folder of the single run.
std::string check_parts_merge(const std::string& dir, const std::string& eval_args, std::size_t sequences) {
  const std::string one = dir + "/one";
  EXPECT_EQ(run_mot3d(eval_args + " --quiet --each-sequence '" + one + "'", dir + "/one.log"), 0) << slurp(dir + "/one.log");
  const auto expected = files_of(one);
  EXPECT_EQ(expected.size(), sequences + 1) << "one SSSS.json per sequence and sequences.txt";
  EXPECT_TRUE(expected.count("sequences.txt"));
  for (int n = 1; n <= 3; ++n) {
    std::string parts;
    for (int i = 0; i < n; ++i) {
      const std::string part = dir + "/p" + std::to_string(n) + "." + std::to_string(i);
      const std::string log = part + ".log";
      EXPECT_EQ(run_mot3d(eval_args + " --quiet --shard " + std::to_string(i) + "/" + std::to_string(n) + " --each-sequence '" +
                              part + "'", log), 0) << slurp(log);
      EXPECT_TRUE(fs::exists(part + "/mot3d-part.json"));
      EXPECT_FALSE(fs::exists(part + "/sequences.txt")) << "a part holds only its sequences' reports";
      parts = "'" + part + "' " + parts;
    }
    const std::string merged = dir + "/m" + std::to_string(n), log = merged + ".log";
    EXPECT_EQ(run_mot3d("merge --quiet --output '" + merged + "' " + parts, log), 0) << slurp(log);
    expect_same_files(expected, merged, std::to_string(n) + " parts merged");
  }
  return one;
}

// The message of a refused command; the command must fail and leave `absent` unwritten.
std::string refused(const std::string& args, const std::string& log, const std::string& absent) {
  EXPECT_NE(run_mot3d(args, log), 0) << args << " accepted";
  EXPECT_FALSE(fs::exists(absent)) << args << " wrote " << absent;
  return slurp(log);
}

}  // namespace

TEST(EvalShard, SimulatedSequencesMergeIntoOneRunsFiles) {
  const std::string dir = mot3d::test::temp_dir("eval_shard_sim");
  // Four simulated sequences of 2 s (bench/sim_dataset.sh runs `mot3d simulate`), tracked.
  ASSERT_EQ(run_shell("bash '" + std::string(MOT3D_SOURCE_DIR) + "/bench/sim_dataset.sh' -b '" +
                          fs::path(MOT3D_BINARY).parent_path().string() +
                          "' -s crosswalk,intersection,occlusion,street_drive -n 1 -t 2 '" + dir + "/ds'",
                      dir + "/sim.log"),
            0)
      << slurp(dir + "/sim.log");
  ASSERT_EQ(run_mot3d("track --detections '" + dir + "/ds/detection' --calib '" + dir + "/ds/calib' --poses '" + dir +
                          "/ds/poses' --output '" + dir + "/tracks' --quiet",
                      dir + "/track.log"),
            0)
      << slurp(dir + "/track.log");
  const std::string eval = "eval --gt '" + dir + "/ds/label_02' --results '" + dir + "/tracks' --category all";
  const std::string one = check_parts_merge(dir, eval, 4);

  // Each report is that of the sequence evaluated alone, as `mot3d eval --json` writes it.
  ASSERT_EQ(run_mot3d(eval + " --sequences 0002 --quiet --json '" + dir + "/alone.json'"), 0);
  EXPECT_EQ(slurp(dir + "/alone.json"), slurp(one + "/0002.json"));
  // The table: a row per sequence and class, in list order.
  const std::string table = slurp(one + "/sequences.txt");
  EXPECT_NE(table.find("\n0000       car "), std::string::npos) << table;
  EXPECT_LT(table.find("\n0001       cyclist "), table.find("\n0002       car ")) << table;
  EXPECT_NE(table.find("\n0003       pedestrian "), std::string::npos) << table;

  // Refusals: one message each, nothing written.
  std::string log = refused(eval + " --shard 0/2 --json '" + dir + "/pooled.json'", dir + "/r1.log", dir + "/pooled.json");
  EXPECT_NE(log.find("--shard needs --each-sequence DIR: the pooled metrics cannot be merged from parts"), std::string::npos)
      << log;
  EXPECT_NE(log.find("every sequence at once"), std::string::npos) << log;
  log = refused("merge --output '" + dir + "/bad' '" + dir + "/p3.0' '" + dir + "/p3.2'", dir + "/r2.log", dir + "/bad");
  EXPECT_NE(log.find("1 of 3 parts missing (shard 1 of 3)"), std::string::npos) << log;
  fs::copy(dir + "/p3.1", dir + "/copy", fs::copy_options::recursive);
  log = refused("merge --output '" + dir + "/bad' '" + dir + "/p3.0' '" + dir + "/p3.1' '" + dir + "/copy' '" + dir + "/p3.2'",
                dir + "/r3.log", dir + "/bad");
  EXPECT_NE(log.find("part 1/3 is given twice"), std::string::npos) << log;
  ASSERT_EQ(run_mot3d("track --detections '" + dir + "/ds/detection' --calib '" + dir + "/ds/calib' --poses '" + dir +
                      "/ds/poses' --shard 1/2 --output '" + dir + "/track.1' --quiet"),
            0);
  log = refused("merge --output '" + dir + "/bad' '" + dir + "/p2.0' '" + dir + "/track.1'", dir + "/r4.log", dir + "/bad");
  EXPECT_NE(log.find("are parts of different commands (track, eval)"), std::string::npos) << log;
  ASSERT_EQ(run_mot3d(eval + " --iou 0.5 --shard 1/2 --quiet --each-sequence '" + dir + "/iou.1'"), 0);
  log = refused("merge --output '" + dir + "/bad' '" + dir + "/p2.0' '" + dir + "/iou.1'", dir + "/r5.log", dir + "/bad");
  EXPECT_NE(log.find("ran with different options"), std::string::npos) << log;
  log = refused(eval + " --each-sequence '" + dir + "/x' --json '" + dir + "/x.json'", dir + "/r6.log", dir + "/x");
  EXPECT_NE(log.find("excludes"), std::string::npos) << log;
  fs::remove_all(dir);
}

// The KITTI train split (AB3DMOT's results, its seqmap, all three classes).
TEST(EvalShard, KittiTrainSplitMergesIntoOneRunsFiles) {
  MOT3D_REQUIRE_SHARED("data/kitti/label_02");
  MOT3D_REQUIRE_SHARED("reference/kitti_train/tracks/ab3dmot");
  const std::string dir = mot3d::test::temp_dir("eval_shard_kitti");
  const std::string seqmap = mot3d::test::shared_path("reference/kitti_train/seqmap.train");
  const std::string eval = "eval --gt '" + mot3d::test::shared_path("data/kitti/label_02") + "' --results '" +
                           mot3d::test::shared_path("reference/kitti_train/tracks/ab3dmot") + "' --seqmap '" + seqmap +
                           "' --category all";
  std::size_t n = 0;
  {
    std::ifstream in(seqmap);
    for (std::string line; std::getline(in, line);) n += !line.empty();
  }
  const std::string one = check_parts_merge(dir, eval, n);
  // A sequence alone, with its seqmap frame range: what `mot3d eval --json` writes for it.
  {
    std::ifstream in(seqmap);
    std::string first;
    std::getline(in, first);
    std::ofstream(dir + "/seqmap.one") << first << "\n";
    const std::string name = first.substr(0, 4);
    const std::string alone = eval.substr(0, eval.find(" --seqmap")) + " --seqmap '" + dir + "/seqmap.one' --category all";
    ASSERT_EQ(run_mot3d(alone + " --quiet --json '" + dir + "/alone.json'"), 0);
    EXPECT_EQ(slurp(dir + "/alone.json"), slurp(one + "/" + name + ".json"));
  }
  fs::remove_all(dir);
}
