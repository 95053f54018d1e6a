// `mot3d render --trace ...` end to end as a child process (DISPLAY unset): events marked,
// --only-failures keeps the event frames and their context, --sheet writes one sheet,
// and the new options fail cleanly (exit 1, nothing written).
#include "media_util.hpp"
#include "tiny_dataset.hpp"
#include "tiny_trace.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace mot3d::test {
namespace {

struct Result {
  int rc;
  std::string log;
};

Result render(const std::string& args) {
  const std::string log = temp_dir("cli_debug_log") + "/log";
  const std::string cmd = "env -u DISPLAY '" MOT3D_BINARY "' render --quiet " + args + " > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

std::set<std::string> files(const std::string& dir) {
  std::set<std::string> out;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

TEST(CliDebug, OnlyFailuresKeepsEventFramesWithContext) {
  if (!fs::exists(MOT3D_BINARY)) GTEST_SKIP() << "mot3d binary not built";
  const std::string d = write_tiny_dataset("cli_debug_only");
  write_tiny_trace(d + "/trace");
  const std::string base = "--tracks " + d + "/states --trace " + d + "/trace --size 160x120 ";
  // The termination is at frame 1: context 0 keeps frame 1 only.
  auto r = render(base + "--only-failures --failure-kinds termination --context 0 --output " + d + "/o0");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(files(d + "/o0/frames"), (std::set<std::string>{"000001.png"}));
  r = render(base + "--only-failures --failure-kinds termination --context 1 --output " + d + "/o1");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(files(d + "/o1/frames"), (std::set<std::string>{"000000.png", "000001.png", "000002.png"}));
  // Marks change the pixels of the event frame only.
  r = render(base + "--lifecycle --output " + d + "/marked");
  ASSERT_EQ(r.rc, 0) << r.log;
  r = render("--tracks " + d + "/states --size 160x120 --output " + d + "/plain");
  ASSERT_EQ(r.rc, 0) << r.log;
  auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_NE(bytes(d + "/marked/frames/000001.png"), bytes(d + "/plain/frames/000001.png"));
  EXPECT_EQ(bytes(d + "/marked/frames/000000.png"), bytes(d + "/plain/frames/000000.png"));
}

TEST(CliDebug, SheetAndErrors) {
  if (!fs::exists(MOT3D_BINARY)) GTEST_SKIP() << "mot3d binary not built";
  const std::string d = write_tiny_dataset("cli_debug_sheet");
  write_tiny_trace(d + "/trace");
  auto r = render("--tracks " + d + "/states --gt " + d + "/label_02 --trace " + d +
                  "/trace --sequence 0000 --sheet 1 --size 960x540 --output " + d + "/sheet");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(files(d + "/sheet"), (std::set<std::string>{"sheet_0000_000001.png"}));
  // No event of the kinds asked for: an error, nothing written.
  r = render("--tracks " + d + "/states --trace " + d + "/trace --only-failures --failure-kinds merge --output " + d +
             "/none");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("no frame"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(d + "/none"));
  r = render("--tracks " + d + "/states --only-failures --output " + d + "/notrace");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_FALSE(fs::exists(d + "/notrace"));
  r = render("--tracks " + d + "/states --trace " + d + "/trace --only-failures --failure-kinds bogus --output " + d +
             "/bogus");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("bogus"), std::string::npos) << r.log;
  // A malformed trace: path:line, nothing written.
  std::ofstream(d + "/bad.trace.jsonl") << "{\"format\":\"mot3d-trace\",\"version\":2}\n{not json\n";
  r = render("--tracks " + d + "/states --trace " + d + "/bad.trace.jsonl --output " + d + "/bad");
  EXPECT_EQ(r.rc, 1) << r.log;
  EXPECT_NE(r.log.find("bad.trace.jsonl:2"), std::string::npos) << r.log;
  EXPECT_FALSE(fs::exists(d + "/bad"));
}

}  // namespace
}  // namespace mot3d::test
