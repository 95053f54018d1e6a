// The dataset folder: every file readable by mot3d::io, consistent with the simulator.
#include "run_binary.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/writer.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace mot3d::sim {
namespace {

namespace fs = std::filesystem;
std::string slurp(const fs::path& p) { return mot3d::test::slurp(p.string()); }

Scenario short_intersection() {
  Scenario s = default_scenario();
  s.duration = 0.5;
  return s;
}

TEST(Writer, LayoutReadableByTheKittiReaders) {
  const std::string dir = test::temp_dir("sim_writer");
  SimulateOptions o;
  o.output_dir = dir;
  o.seed = 7;
  o.sequence = "0003";
  const Scenario scen = short_intersection();
  const auto sum = write_simulation(scen, o);
  EXPECT_EQ(sum.frames, 5);

  const auto labels = io::read_kitti_tracking(dir + "/label_02/0003.txt");
  EXPECT_EQ(labels.size(), sum.labels);
  const Simulator sim(scen, 7);
  std::size_t dets = 0, points = 0;
  for (int f = 0; f < 5; ++f) {
    const SimFrame fr = sim.frame(f);
    dets += fr.detections.size();
    points += fr.scan.num_points();
    const auto bytes = fs::file_size(dir + "/velodyne/0003/00000" + std::to_string(f) + ".bin");
    EXPECT_EQ(bytes, fr.scan.num_points() * 16);
  }
  EXPECT_EQ(points, sum.points);

  std::size_t read = 0;
  for (const char* cls : {"Car", "Pedestrian", "Cyclist"}) {
    const auto d = io::read_kitti_detections(dir + "/detection/sim_" + cls + "/0003.txt");
    for (const auto& k : d) EXPECT_STREQ(to_string(k.detection.category), cls);
    read += d.size();
  }
  EXPECT_EQ(read, dets);

  // Round trip of one detection through the AB3DMOT text: same ground-plane box to the
  // 4 decimals written.
  const SimFrame f0 = sim.frame(0, false);
  ASSERT_FALSE(f0.detections.empty());
  const auto back = io::parse_kitti_detections(io::format_kitti_detection({0, f0.detections[0].detection, 0.0}), "x");
  const Box3D &a = f0.detections[0].detection.box, &b = back[0].detection.box;
  EXPECT_NEAR(a.x, b.x, 1e-4);
  EXPECT_NEAR(a.y, b.y, 1e-4);
  EXPECT_NEAR(a.z, b.z, 2e-4);
  EXPECT_NEAR(a.l, b.l, 1e-4);
  EXPECT_NEAR(std::cos(a.yaw - b.yaw), 1, 1e-7);
  EXPECT_NEAR(back[0].detection.score, f0.detections[0].detection.score, 1e-4);

  const auto calib = io::read_kitti_calib(dir + "/calib/0003.txt");
  EXPECT_NEAR(calib.P2(0, 0), 721.5377, 1e-9);
  EXPECT_NEAR(calib.Tr_velo_cam(2, 0), 1, 1e-12);
  EXPECT_NEAR(calib.Tr_velo_cam(0, 1), -1, 1e-12);

  // Poses through the io reader (the file starts with a '#' comment line).
  const auto poses = io::read_poses(dir + "/poses/0003.txt");
  int n = 0;
  double x = 0;
  for (const auto& [frame, p] : poses) {
    EXPECT_EQ(frame, n);
    EXPECT_NEAR(p.time, n * 0.1, 1e-6);
    EXPECT_NEAR(p.pose.z, 1.73, 1e-6);
    EXPECT_NEAR(p.pose.y, -1.75, 1e-6);
    x = p.pose.x;
    ++n;
  }
  EXPECT_EQ(n, 5);
  EXPECT_NEAR(x, 4 * 0.4 - 0.5 * 0.16, 1e-6);  // 4 m/s braking at 1 m/s^2, t = 0.4 s

  const auto m = nlohmann::json::parse(slurp(dir + "/manifest.json"));
  EXPECT_EQ(m["seed"], 7);
  EXPECT_EQ(m["sequences"][0]["name"], "0003");
  EXPECT_EQ(m["sequences"][0]["frames"], 5);
  fs::remove_all(dir);
}

TEST(Writer, NoCloudsAndBadSequenceName) {
  const std::string dir = test::temp_dir("sim_writer_nc");
  SimulateOptions o;
  o.output_dir = dir;
  o.write_clouds = false;
  write_simulation(short_intersection(), o);
  EXPECT_FALSE(fs::exists(dir + "/velodyne/0000"));
  EXPECT_TRUE(fs::exists(dir + "/label_02/0000.txt"));
  o.sequence = "12";
  EXPECT_THROW(write_simulation(short_intersection(), o), std::invalid_argument);
  fs::remove_all(dir);
}

TEST(Writer, SameSeedSameFiles) {
  const std::string a = test::temp_dir("sim_same_a"), b = test::temp_dir("sim_same_b");
  SimulateOptions o;
  o.seed = 99;
  o.output_dir = a;
  write_simulation(short_intersection(), o);
  o.output_dir = b;
  write_simulation(short_intersection(), o);
  for (const char* f : {"label_02/0000.txt", "detection/sim_Car/0000.txt", "detection/sim_Pedestrian/0000.txt",
                        "poses/0000.txt", "velodyne/0000/000004.bin"})
    EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f;
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace mot3d::sim
