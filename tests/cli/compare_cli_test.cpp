// `mot3d compare` through the built binary: JSON output, error cases, and our
// tracker's output against the official two-stage code's (../shared).
#include "mot3d/io/kitti.hpp"
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using mot3d::test::run_mot3d;
using mot3d::test::slurp;

namespace {

std::string car_line(int frame, int id, double x) {
  mot3d::io::KittiObject o;
  o.frame = frame;
  o.track_id = id;
  o.type = "Car";
  o.image_box = {500, 150, 560, 250};
  o.box = {1.5, 1.6, 3.9, x, 1.6, 20, 0};
  o.score = 0.9;
  return mot3d::io::format_kitti_object(o) + "\n";
}

// A: one car, frames 0-5, id 1. B: the same, but id 2 from frame 3, an extra box at 4 and
// its frame-5 box moved.
std::string make_pair(const std::string& name) {
  const std::string dir = mot3d::test::temp_dir(name);
  fs::create_directories(dir + "/a");
  fs::create_directories(dir + "/b");
  std::ofstream a(dir + "/a/0000.txt"), b(dir + "/b/0000.txt");
  for (int f = 0; f < 5; ++f) {
    a << car_line(f, 1, 0.2 * f);
    b << car_line(f, f < 3 ? 1 : 2, 0.2 * f);
  }
  b << car_line(4, 5, 30);
  b << car_line(5, 1, 1.5);  // frame 5: A at x 1.0, B 0.5 m further (IoU 0.77): a moved box
  a << car_line(5, 1, 1.0);
  return dir;
}

}  // namespace

TEST(CompareCli, TextAndJson) {
  const std::string dir = make_pair("comparecli");
  ASSERT_EQ(run_mot3d("compare " + dir + "/a " + dir + "/b --class Car --json " + dir + "/out.json", dir + "/log"), 0)
      << slurp(dir + "/log");
  const std::string text = slurp(dir + "/log");
  EXPECT_NE(text.find("3: B changes id: A 1 kept, B 1 -> 2"), std::string::npos) << text;
  EXPECT_NE(text.find("only in B: 5"), std::string::npos) << text;
  const auto j = nlohmann::json::parse(slurp(dir + "/out.json"));
  EXPECT_EQ(j["total"]["matched"], 5);
  EXPECT_EQ(j["total"]["moved"], 1);
  EXPECT_NE(text.find("5: only in A: 1; only in B: 1; moved: A 1 ~ B 1 (IoU 0.773)"), std::string::npos) << text;
  EXPECT_EQ(j["total"]["only_b"], 2);  // the extra box and the moved one
  EXPECT_EQ(j["total"]["only_a"], 1);
  EXPECT_EQ(j["total"]["id_changes_b"], 1);
  EXPECT_EQ(j["total"]["id_changes_a"], 0);
  ASSERT_EQ(j["differences"].size(), 3u);
  EXPECT_EQ(j["differences"][1]["frame"], 4);
  // --json - prints the JSON instead of the table; --frames 0 lists no frame.
  ASSERT_EQ(run_mot3d("compare " + dir + "/a " + dir + "/b --json - --frames 0", dir + "/log2"), 0);
  const auto k = nlohmann::json::parse(slurp(dir + "/log2"));
  EXPECT_TRUE(k["differences"].empty());
  EXPECT_EQ(k["classes"].size(), 3u);
}

TEST(CompareCli, ErrorsExitNonZeroWithPathAndLine) {
  const std::string dir = make_pair("comparecli_bad");
  EXPECT_EQ(run_mot3d("compare " + dir + "/missing " + dir + "/b", dir + "/log"), 1);
  EXPECT_NE(slurp(dir + "/log").find("mot3d: error: A: '" + dir + "/missing' not found (expected a file or a folder)"), std::string::npos)
      << slurp(dir + "/log");
  std::ofstream(dir + "/b/0001.txt") << car_line(0, 1, 0) << "0 2 Car 0 0 -1.57 1 2 3\n";
  EXPECT_EQ(run_mot3d("compare " + dir + "/a " + dir + "/b --json " + dir + "/out.json", dir + "/log2"), 1);
  EXPECT_NE(slurp(dir + "/log2").find("0001.txt:2: expected 17 or 18 fields"), std::string::npos) << slurp(dir + "/log2");
  EXPECT_FALSE(fs::exists(dir + "/out.json"));
  EXPECT_EQ(run_mot3d("compare " + dir + "/a " + dir + "/a --iou 1.5", dir + "/log3"), 1);
  EXPECT_NE(slurp(dir + "/log3").find("(0, 1]"), std::string::npos) << slurp(dir + "/log3");
  EXPECT_NE(run_mot3d("compare " + dir + "/a", dir + "/log4"), 0);  // B missing: usage error
}

TEST(CompareCli, OurCarTracksAgainstTheOfficialCode) {
  MOT3D_REQUIRE_SHARED("data/kitti/detection/pointrcnn_Car");
  MOT3D_REQUIRE_SHARED("reference/kitti_train/tracks/twc_Car");
  const std::string dir = mot3d::test::temp_dir("compare_twc");
  ASSERT_EQ(run_mot3d("track --detections " + mot3d::test::shared_path("data/kitti/detection") + " --calib " +
                          mot3d::test::shared_path("data/kitti/calib") + " --category Car --preset ground --output " + dir +
                          "/ours --quiet",
                      dir + "/track.log"),
            0)
      << slurp(dir + "/track.log");
  const std::string twc = mot3d::test::shared_path("reference/kitti_train/tracks/twc_Car");
  ASSERT_EQ(run_mot3d("compare " + dir + "/ours " + twc + " --class Car --iou 0.5 --json " + dir + "/cmp.json --quiet",
                      dir + "/cmp.log"),
            0)
      << slurp(dir + "/cmp.log");
  const auto j = nlohmann::json::parse(slurp(dir + "/cmp.json"));
  // B's box count is the number of lines of the official files (read here line by line).
  long lines = 0;
  for (const auto& e : fs::directory_iterator(twc)) {
    std::ifstream in(e.path());
    for (std::string l; std::getline(in, l);) lines += !l.empty();
  }
  const auto& t = j["total"];
  EXPECT_EQ(t["boxes_b"].get<long>(), lines);
  EXPECT_EQ(t["matched"].get<long>() + t["only_a"].get<long>(), t["boxes_a"].get<long>());
  EXPECT_EQ(t["matched"].get<long>() + t["only_b"].get<long>(), t["boxes_b"].get<long>());
  long matched = 0;
  for (const auto& s : j["sequences"]) matched += s["matched"].get<long>();
  EXPECT_EQ(matched, t["matched"].get<long>());
  EXPECT_EQ(j["sequences"].size(), 10u);
  // Same objects (IoU >= 0.5): measured 96.0 % of the official boxes and 92.7 % of ours
  // with the ground preset, mean IoU 0.858 (docs/compare.md); floors a few points below.
  // (The default kitti preset reproduces every official box: the SeedPreset test.)
  EXPECT_GE(t["matched_fraction_b"].get<double>(), 0.90);
  EXPECT_GE(t["matched_fraction_a"].get<double>(), 0.85);
  EXPECT_GE(t["mean_iou"].get<double>(), 0.8);
}
