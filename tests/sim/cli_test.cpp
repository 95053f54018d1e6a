// The built `mot3d` binary: `simulate` without arguments uses the embedded scenario
// (no examples/ needed), bad scenarios give file:line and exit 1 with no output,
// and `mot3d demo` runs end to end, reporting sub-commands that are not built yet.
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using mot3d::test::slurp;
int sh(const std::string& cmd, const std::string& log) { return mot3d::test::run_shell(cmd, log); }

// Runs a shell command line, output to `log`; returns the exit status.
TEST(SimulateCli, EmbeddedScenarioFromAnEmptyFolder) {
  const std::string dir = mot3d::test::temp_dir("cli_embedded");
  const int rc = sh("cd '" + dir + "' && '" MOT3D_BINARY "' simulate --output out --no-clouds", dir + "/log");
  ASSERT_EQ(rc, 0) << slurp(dir + "/log");
  const auto m = nlohmann::json::parse(slurp(dir + "/out/manifest.json"));
  EXPECT_EQ(m["scenario"]["source"], "<embedded>/intersection.yaml");
  EXPECT_EQ(m["sequences"][0]["frames"], 100);
  EXPECT_TRUE(fs::exists(dir + "/out/label_02/0000.txt"));
  fs::remove_all(dir);
}

TEST(SimulateCli, BadScenarioNamesFileAndLineAndWritesNothing) {
  const std::string dir = mot3d::test::temp_dir("cli_bad");
  std::ofstream(dir + "/bad.yaml") << "name: bad\nduration_s: 2\nactors:\n  - {type: Car, speed_mps: fast}\n";
  const int rc = sh("'" MOT3D_BINARY "' simulate --scenario '" + dir + "/bad.yaml' --output '" + dir + "/out'",
                    dir + "/log");
  EXPECT_EQ(rc, 1);
  EXPECT_NE(slurp(dir + "/log").find("bad.yaml:4: key 'actors[0].speed_mps': expected a number, not 'fast'"), std::string::npos)
      << slurp(dir + "/log");
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

// Sizes are bounded by physics with clouds on or off: the same refusal, naming the actor.
TEST(SimulateCli, AbsurdActorSizeIsRefusedWithCloudsOnOrOff) {
  const std::string dir = mot3d::test::temp_dir("cli_size");
  std::ofstream(dir + "/huge.yaml") << "name: huge\nduration_s: 1\nactors:\n"
                                       "  - {name: a, type: Car, size_m: [4.5, 1.8, 1.5]}\n"
                                       "  - {name: big, type: Car, size_m: [1000000, 1.8, 1.5]}\n";
  for (const std::string clouds : {" --no-clouds", ""}) {
    const int rc = sh("'" MOT3D_BINARY "' simulate --scenario '" + dir + "/huge.yaml' --output '" + dir + "/out'" + clouds,
                      dir + "/log");
    EXPECT_EQ(rc, 1) << clouds;
    EXPECT_NE(slurp(dir + "/log").find("key 'actors': actor 'big': size [1e+06, 1.8, 1.5] m exceeds 100 m a side"),
              std::string::npos)
        << clouds << ": " << slurp(dir + "/log");
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
  fs::remove_all(dir);
}

TEST(DemoCli, ShortScenarioEndToEnd) {
  const std::string dir = mot3d::test::temp_dir("cli_demo");
  std::ofstream(dir + "/short.yaml")
      << "name: short\nduration_s: 1.5\nseed: 2\n"
         "actors:\n"
         "  - {name: a, type: Car, start: {x_m: 15, y_m: 2, yaw_deg: 10}, speed_mps: 5}\n"
         "  - {name: b, type: Pedestrian, start: {x_m: 10, y_m: -3, yaw_deg: 90}, speed_mps: 1}\n";
  const int rc = sh("'" MOT3D_BINARY "' demo --scenario '" + dir + "/short.yaml' --output '" + dir + "/demo'",
                    dir + "/log");
  const std::string out = slurp(dir + "/log");
  ASSERT_EQ(rc, 0) << out;
  EXPECT_NE(out.find("simulate ... ok"), std::string::npos) << out;
  for (const char* step : {"track", "render"}) {
    const std::string ok = std::string(step) + " ... ok", nb = "NOT BUILT YET: `mot3d " + std::string(step) + "`";
    EXPECT_TRUE(out.find(ok) != std::string::npos || out.find(nb) != std::string::npos) << step << "\n" << out;
  }
  EXPECT_TRUE(fs::exists(dir + "/demo/data/manifest.json"));
  EXPECT_EQ(fs::file_size(dir + "/demo/data/velodyne/0000/000014.bin") % 16, 0u);
  if (out.find("track ... ok") != std::string::npos) {
    EXPECT_TRUE(fs::exists(dir + "/demo/tracks/0000.txt"));
    EXPECT_NE(out.find("Metrics"), std::string::npos) << out;
  }
  fs::remove_all(dir);
}

}  // namespace
