// bench/detection_noise.sh on hand-made detections with known errors.
#include "run_binary.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST(DetectionNoiseScript, BiasAndSpreadOfMatchedDetections) {
  const std::string dir = mot3d::test::temp_dir("detection_noise");
  fs::create_directories(dir + "/label_02");
  fs::create_directories(dir + "/detection/test_Car");
  std::ofstream gt(dir + "/label_02/0000.txt"), det(dir + "/detection/test_Car/0000.txt");
  for (int f = 0; f < 4; ++f) {
    // A car at x = f, z = 20 (camera axes), and a pedestrian the Car rows must not match.
    gt << f << " 1 Car 0 0 0 500 150 560 250 1.5 1.6 3.9 " << f << " 1.6 20 0\n";
    gt << f << " 2 Pedestrian 0 0 0 100 150 120 250 1.7 0.6 0.7 " << f + 0.3 << " 1.6 20 0\n";
    // Detections: x off by +0.1 / -0.1 in turn, z by +0.2, y by 0; then one 5 m away.
    det << f << ",2,500,150,560,250,0.9,1.5,1.6,3.9," << f + (f % 2 ? -0.1 : 0.1) << ",1.6,20.2,0,0\n";
    det << f << ",2,500,150,560,250,0.9,1.5,1.6,3.9," << f + 5 << ",1.6,20,0,0\n";
  }
  gt.close();
  det.close();
  const std::string log = dir + "/out.md";
  ASSERT_EQ(mot3d::test::run_shell("'" MOT3D_SOURCE_DIR "/bench/detection_noise.sh' '" + dir + "'", log), 0)
      << mot3d::test::slurp(log);
  const std::string out = mot3d::test::slurp(log);
  EXPECT_NE(out.find("| Car | 4 | +0.000 | 0.100 | +0.200 | 0.000 | +0.000 | 0.000 |"), std::string::npos) << out;
  EXPECT_EQ(out.find("| Pedestrian"), std::string::npos) << out;  // no pedestrian detections
  fs::remove_all(dir);
}
