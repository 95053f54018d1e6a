// `mot3d demo` orchestration with a fake child runner: order, arguments, and how a
// sub-command that is "not built yet" (exit 2) or fails is reported.
#include "mot3d/sim/demo.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mot3d::sim {
namespace {

namespace fs = std::filesystem;

struct FakeChildren {
  std::map<std::string, int> exit_codes;  // by sub-command name; default 0
  std::vector<std::vector<std::string>> calls;
  std::string out;

  StepRunner runner() {
    return [this](const std::string&, const std::vector<std::string>& args, const std::string& log) {
      calls.push_back(args);
      std::ofstream(log) << "fake " << args.front() << "\n";
      const int code = exit_codes.count(args.front()) ? exit_codes[args.front()] : 0;
      if (code == 0 && args.front() == "simulate") {  // what the real one leaves behind
        fs::create_directories(out + "/data/label_02");
        std::ofstream(out + "/data/label_02/0000.txt")
            << "0 0 Car 0 0 0 1 1 2 2 1.5 1.8 4 0 1.73 10 0\n0 1 Pedestrian 0 0 0 1 1 2 2 1.7 0.6 0.8 1 1.73 9 0\n";
      }
      return code;
    };
  }
};

std::string arg_after(const std::vector<std::string>& args, const std::string& flag) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag) return args[i + 1];
  return "";
}

TEST(Demo, RunsEveryStepInOrderWithTheDatasetPaths) {
  FakeChildren kids;
  kids.out = test::temp_dir("demo_all");
  DemoOptions o;
  o.executable = "/bin/false";
  o.output = kids.out;
  std::ostringstream text;
  const auto rep = run_demo(o, text, kids.runner());
  EXPECT_TRUE(rep.ok);
  std::vector<std::string> order;
  for (const auto& c : kids.calls) order.push_back(c.front() + (c.front() == "eval" ? ":" + arg_after(c, "--category") : ""));
  EXPECT_EQ(order, (std::vector<std::string>{"simulate", "track", "eval:Car", "eval:Pedestrian", "render"}));
  EXPECT_EQ(arg_after(kids.calls[0], "--output"), kids.out + "/data");
  EXPECT_EQ(arg_after(kids.calls[0], "--scenario"), "");  // the embedded default
  EXPECT_EQ(arg_after(kids.calls[1], "--detections"), kids.out + "/data/detection");
  EXPECT_EQ(arg_after(kids.calls[1], "--poses"), kids.out + "/data/poses");
  EXPECT_EQ(arg_after(kids.calls[2], "--results"), kids.out + "/tracks");
  EXPECT_EQ(arg_after(kids.calls[4], "--tracks"), kids.out + "/states");  // with confidence
  EXPECT_EQ(arg_after(kids.calls[4], "--points"), kids.out + "/data/velodyne/0000");
  EXPECT_NE(text.str().find("video        " + kids.out + "/demo.mp4"), std::string::npos) << text.str();
  fs::remove_all(kids.out);
}

TEST(Demo, NotBuiltTrackerIsReportedAndTheRestCarriesOn) {
  FakeChildren kids;
  kids.out = test::temp_dir("demo_nb");
  kids.exit_codes["track"] = kNotBuiltExit;
  DemoOptions o;
  o.output = kids.out;
  o.scenario = "my.yaml";
  std::ostringstream text;
  const auto rep = run_demo(o, text, kids.runner());
  EXPECT_TRUE(rep.ok) << "a step that is not built yet is not a failure";
  ASSERT_EQ(kids.calls.size(), 3u);  // simulate, track, render (eval needs tracks)
  EXPECT_EQ(kids.calls[2].front(), "render");
  EXPECT_EQ(arg_after(kids.calls[2], "--tracks"), "");
  EXPECT_EQ(arg_after(kids.calls[0], "--scenario"), "my.yaml");
  const std::string s = text.str();
  EXPECT_NE(s.find("NOT BUILT YET: `mot3d track` exited 2"), std::string::npos) << s;
  EXPECT_NE(s.find("eval ... skipped (no tracks)"), std::string::npos) << s;
  fs::remove_all(kids.out);
}

TEST(Demo, FailingStepMakesTheDemoFail) {
  FakeChildren kids;
  kids.out = test::temp_dir("demo_fail");
  kids.exit_codes["simulate"] = 1;
  DemoOptions o;
  o.output = kids.out;
  std::ostringstream text;
  const auto rep = run_demo(o, text, kids.runner());
  EXPECT_FALSE(rep.ok);
  EXPECT_EQ(kids.calls.size(), 1u);
  EXPECT_NE(text.str().find("FAILED (exit 1)"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("fake simulate"), std::string::npos) << "the log tail is shown";
  fs::remove_all(kids.out);
}

TEST(Demo, ChildProcessExitCodesAndLog) {
  const std::string dir = test::temp_dir("demo_proc");
  EXPECT_EQ(run_child_process("/bin/sh", {"-c", "echo hello; echo oops >&2; exit 3"}, dir + "/log"), 3);
  std::ifstream in(dir + "/log");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "hello\noops\n");
  EXPECT_EQ(run_child_process("/nonexistent/binary", {}, dir + "/log2"), 127);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mot3d::sim
