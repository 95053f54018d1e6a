// Bad inputs through the built binary: non-zero exit, `path:line: message`, nothing
// under a final name in the output folder (no partial result, no temporaries), and a
// second run into a locked folder refused. Inputs: tests/data/robustness/.
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using mot3d::test::run_mot3d;
using mot3d::test::slurp;

namespace {

const std::string kData = std::string(MOT3D_SOURCE_DIR) + "/tests/data/robustness/";

// Names under `dir` (recursive), for "nothing was left" checks.
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  return out;
}

struct Case {
  const char* name;
  std::string args;      // after "mot3d"; OUT is the output folder
  std::string message;   // expected in the log
};

}  // namespace

TEST(RobustCli, BadInputsFailCleanlyAndLeaveNothing) {
  const std::string d = kData;
  const std::vector<Case> cases = {
      {"huge coordinate", "track --detections " + d + "huge_coordinate --output OUT --quiet",
       d + "huge_coordinate/0000.txt:2: field 'x' = 1e308 is outside"},
      {"frame 1e9", "track --detections " + d + "frame_1e9 --output OUT --quiet",
       d + "frame_1e9/0000.txt:2: field 'frame' = 1000000000 is outside [0, 1000000]"},
      {"frame overflow", "track --detections " + d + "frame_overflow --output OUT --quiet",
       d + "frame_overflow/0000.txt:2: field 'frame' = 99999999999999999999 is outside"},
      {"pose gap in the second sequence",
       "track --detections " + d + "pose_gap/det --poses " + d + "pose_gap/poses --output OUT --quiet",
       d + "pose_gap/poses/0001.txt:0: no ego pose for frame 2"},
      {"unbounded history", "track --detections " + d + "pose_gap/det --config " + d +
                                "config/history_length.yaml --output OUT --quiet",
       d + "config/history_length.yaml:2: key 'history_length': value 100000000 out of range"},
      {"yaml bad conversion", "track --detections " + d + "pose_gap/det --config " + d +
                                  "config/bad_conversion.yaml --output OUT --quiet",
       d + "config/bad_conversion.yaml:1: "},
      {"directory as config", "track --detections " + d + "pose_gap/det --config " + d + "config --output OUT --quiet",
       "mot3d: error: --config: expected a file, found a folder: '" + d + "config'"},
      {"missing detections", "track --detections " + d + "no_such --output OUT --quiet",
       "mot3d: error: --detections: '" + d + "no_such' not found (expected a file or a folder)"},
      {"file as ground-truth folder", "eval --gt " + d + "seqmap/first_frame.seqmap --results " + d +
                                          "seqmap/res --json OUT/m.json --quiet",
       "mot3d: error: --gt: expected a folder, found a regular file: '" + d + "seqmap/first_frame.seqmap'"},
      {"file as crossval ground truth", "crossval --gt " + d + "seqmap/first_frame.seqmap --detections " + d +
                                            "seqmap/res --candidate a=preset:kitti --output OUT/r.json --quiet",
       "mot3d: error: --gt: expected a folder, found a regular file: '" + d + "seqmap/first_frame.seqmap'"},
      {"file as a part to merge", "merge --output OUT/merged " + d + "seqmap/first_frame.seqmap",
       "mot3d: error: parts: expected a folder, found a regular file: '" + d + "seqmap/first_frame.seqmap'"},
      {"seqmap first frame", "eval --gt " + d + "seqmap/gt --results " + d + "seqmap/res --seqmap " + d +
                                 "seqmap/first_frame.seqmap --json OUT/m.json --quiet",
       d + "seqmap/first_frame.seqmap:1: seqmap: first frame 000005 is not supported"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string dir = mot3d::test::temp_dir("robust_cli");
    const std::string out = dir + "/out";
    fs::create_directories(out);
    std::ofstream(out + "/0000.txt") << "previous result\n";  // must survive a failed run
    std::string args = c.args;
    for (std::size_t p; (p = args.find("OUT")) != std::string::npos;) args.replace(p, 3, out);
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = run_mot3d(args, dir + "/log");
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(rc, 0);
    EXPECT_LT(secs, 10.0);
    const std::string log = slurp(dir + "/log");
    EXPECT_NE(log.find(c.message), std::string::npos) << log;
    EXPECT_EQ(log.find("bad_alloc"), std::string::npos) << log;
    EXPECT_EQ(log.find("stoll"), std::string::npos) << log;
    EXPECT_EQ(entries(out), std::vector<std::string>{out + "/0000.txt"});
    EXPECT_EQ(slurp(out + "/0000.txt"), "previous result\n");
  }
}

// One bad field of a megabyte gives a message of one short line: the value is cut at 80
// characters and its length given.
TEST(RobustCli, HugeBadValuesGiveShortMessages) {
  const std::string dir = mot3d::test::temp_dir("robust_long");
  const std::string huge(1 << 20, 'a');
  std::ofstream(dir + "/long_value.yaml") << "solver: " << huge << "\n";
  fs::create_directories(dir + "/det");
  std::ofstream(dir + "/det/0000.txt") << "0,2,0,0,0,0,0.9,1.5,1.8,4.0," << huge << ",1.6,10,0,0\n";
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{"track --detections " + dir + "/det --config " + dir + "/long_value.yaml --output " + dir + "/out --quiet",
             dir + "/long_value.yaml:1: key 'solver': '" + huge.substr(0, 80) + "...' (1048576 characters) is not one of"},
        Case{"track --detections " + dir + "/det --output " + dir + "/out --quiet",
             dir + "/det/0000.txt:1: field 'x' is not a number: '" + huge.substr(0, 80) + "...' (1048576 characters)"}}) {
    SCOPED_TRACE(c.args);
    EXPECT_EQ(run_mot3d(c.args, dir + "/log"), 1);
    const std::string log = slurp(dir + "/log");
    EXPECT_NE(log.find(c.message), std::string::npos) << log.substr(0, 2000);
    EXPECT_LT(log.size(), 2000u);
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
}

// A bad command-line value is quoted cut at 80 characters with its length, by the option that
// rejects it, not only by the final guard on the whole message.
TEST(RobustCli, HugeBadArgumentsAreQuotedCut) {
  const std::string dir = mot3d::test::temp_dir("robust_long_arg");
  const std::string huge(100000, 'b');  // under the kernel's 128 KiB limit for one argument
  const std::string cut = "'" + huge.substr(0, 80) + "...' (100000 characters)";
  fs::create_directories(dir + "/det");
  std::ofstream(dir + "/det/0000.txt") << "0,2,0,0,0,0,0.9,1.5,1.8,4.0,1,1.6,10,0,0\n";
  const std::vector<std::string> args = {
      "track --format nuscenes --dataroot " + dir + " --version v1.0-mini --detections " + dir +
          "/det --output " + dir + "/out --score-floor " + huge,
      "track --format nuscenes --dataroot " + dir + " --version v1.0-mini --detections " + dir +
          "/det --output " + dir + "/out --score-floor car=" + huge,
      "simulate --output " + dir + "/out --seed " + huge,
      "render --tracks " + dir + "/det --output " + dir + "/out --size " + huge,
      "render --tracks " + dir + "/det --output " + dir + "/out --color-by " + huge,
      "render --tracks " + dir + "/det --output " + dir + "/out --failure-kinds " + huge,
      "crossval --gt " + dir + "/det --output " + dir + "/out --candidate a=preset:kitti --base " + huge,
  };
  for (const std::string& a : args) {
    SCOPED_TRACE(a.substr(0, 120));
    EXPECT_NE(run_mot3d(a, dir + "/log"), 0);
    const std::string log = slurp(dir + "/log");
    EXPECT_NE(log.find(cut), std::string::npos) << log.substr(0, 2000);
    EXPECT_LT(log.size(), 1000u);
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
  // An option of the other format is refused, not ignored.
  EXPECT_EQ(run_mot3d("track --detections " + dir + "/det --output " + dir + "/out --score-floor car=0.5", dir + "/log"), 1);
  EXPECT_NE(slurp(dir + "/log").find("--score-floor is an option of --format nuscenes only"), std::string::npos)
      << slurp(dir + "/log");
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(RobustCli, AFarLegalFrameWithAStateExportStaysSmall) {
  const std::string dir = mot3d::test::temp_dir("robust_far");
  ASSERT_EQ(run_mot3d("track --detections " + kData + "frame_far/det --output " + dir + "/out --export-states " +
                          dir + "/states --quiet",
                      dir + "/log"),
            0)
      << slurp(dir + "/log");
  EXPECT_NE(slurp(dir + "/log").find("1000000 frames"), std::string::npos) << slurp(dir + "/log");
  EXPECT_LT(fs::file_size(dir + "/states/0000.jsonl"), 1u << 20);
  EXPECT_EQ(entries(dir + "/out"), std::vector<std::string>{dir + "/out/0000.txt"});
}

TEST(RobustCli, EvalWarnsAboutGroundTruthBeyondTheSeqmap) {
  const std::string dir = mot3d::test::temp_dir("robust_seqmap");
  fs::create_directories(dir + "/gt");
  fs::copy_file(kData + "seqmap/gt/0000.txt", dir + "/gt/0000.txt");
  ASSERT_EQ(run_mot3d("eval --gt " + dir + "/gt --results " + kData + "seqmap/res --seqmap " + kData +
                          "seqmap/short.seqmap --quiet",
                      dir + "/log"),
            0)
      << slurp(dir + "/log");
  EXPECT_NE(slurp(dir + "/log").find("1 ground-truth lines after the seqmap's last frame 0"), std::string::npos)
      << slurp(dir + "/log");
  // A GT line at frame 3e7 is refused by the frame cap instead of costing seconds and gigabytes.
  fs::copy_file(kData + "seqmap/gt_far.txt", dir + "/gt/0000.txt", fs::copy_options::overwrite_existing);
  EXPECT_EQ(run_mot3d("eval --gt " + dir + "/gt --results " + kData + "seqmap/res --quiet", dir + "/log2"), 1);
  EXPECT_NE(slurp(dir + "/log2").find(dir + "/gt/0000.txt:2: field 'frame' = 30000000 is outside"), std::string::npos)
      << slurp(dir + "/log2");
}

TEST(RobustCli, ALockedOutputFolderIsRefused) {
  const std::string dir = mot3d::test::temp_dir("robust_lock");
  fs::create_directories(dir + "/out");
  const int fd = ::open((dir + "/out").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a concurrent run holds it
  EXPECT_EQ(run_mot3d("track --detections " + kData + "pose_gap/det --output " + dir + "/out --quiet", dir + "/log"), 1);
  EXPECT_NE(slurp(dir + "/log").find("another mot3d run is writing into this output folder"), std::string::npos)
      << slurp(dir + "/log");
  ::close(fd);
  EXPECT_TRUE(entries(dir + "/out").empty());
  EXPECT_EQ(run_mot3d("track --detections " + kData + "pose_gap/det --output " + dir + "/out --quiet", dir + "/log"), 0)
      << slurp(dir + "/log");
  EXPECT_TRUE(fs::exists(dir + "/out/0001.txt"));
}

TEST(RobustCli, SigintRemovesTemporaries) {
  const std::string dir = mot3d::test::temp_dir("robust_sigint");
  // Enough work to be interrupted: 1500 frames of 30 cars (tenths of a second of tracking or more).
  fs::create_directories(dir + "/det");
  {
    std::ofstream f(dir + "/det/0000.txt");
    for (int i = 0; i < 1500; ++i)
      for (int k = 0; k < 30; ++k)
        f << i << ",2,500,150,600,250,0.9,1.5,1.6,3.9," << -60 + 4.0 * k << ",1.6," << 10 + 0.1 * i
          << ",-1.5708,-1.6\n";
  }
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(MOT3D_BINARY, MOT3D_BINARY, "track", "--detections", (dir + "/det").c_str(), "--output",
            (dir + "/out").c_str(), "--jobs", "1", "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the run has started writing (its staging folder exists), then interrupt.
  bool staged = false;
  for (int i = 0; i < 400 && !staged; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    for (const auto& e : entries(dir + "/out")) staged = staged || e.find(".mot3d-staging") != std::string::npos;
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(staged) << "the run never created its staging folder";
  ASSERT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the run finished before it was interrupted";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT);
  EXPECT_TRUE(entries(dir + "/out").empty()) << entries(dir + "/out").front();
}
