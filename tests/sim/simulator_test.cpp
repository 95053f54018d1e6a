// Frames of a scenario: determinism for a seed, labels only in the camera view, levels
// of occlusion, calibration consistent with mot3d::io's camera conversion.
#include "mot3d/io/kitti.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scenario small_scene() {
  return parse_scenario(
      "duration_s: 1\n"
      "seed: 4\n"
      "detector: {Car: {false_positives_per_frame: 0.5}}\n"
      "actors:\n"
      "  - {name: ahead, type: Car, start: {x_m: 20, y_m: 0, yaw_deg: 30}, speed_mps: 5}\n"
      "  - {name: side, type: Car, start: {x_m: 10, y_m: 17.3}}\n"   // bearing 60 deg
      "  - {name: behind_wall, type: Car, start: {x_m: 30, y_m: -8}}\n"
      "  - {name: walker, type: Pedestrian, start: {x_m: 12, y_m: -3, yaw_deg: 90}, speed_mps: 1}\n"
      "static:\n"
      "  - {name: wall, x_m: 22, y_m: -6, size_m: [1, 4, 3]}\n",
      "small.yaml");
}

TEST(Simulator, DeterministicForASeed) {
  const Simulator a(small_scene(), 4), b(small_scene(), 4), c(small_scene(), 5);
  const SimFrame fa = a.frame(3), fb = b.frame(3), fc = c.frame(3);
  EXPECT_EQ(fa.scan.points, fb.scan.points);
  ASSERT_EQ(fa.detections.size(), fb.detections.size());
  for (std::size_t i = 0; i < fa.detections.size(); ++i) {
    EXPECT_EQ(fa.detections[i].detection.box.x, fb.detections[i].detection.box.x);
    EXPECT_EQ(fa.detections[i].detection.score, fb.detections[i].detection.score);
  }
  EXPECT_NE(fa.scan.points, fc.scan.points);
  // Without point output the labels and detections are the same.
  const SimFrame fn = a.frame(3, false);
  EXPECT_TRUE(fn.scan.points.empty());
  ASSERT_EQ(fn.detections.size(), fa.detections.size());
  for (std::size_t i = 0; i < fa.detections.size(); ++i)
    EXPECT_EQ(fn.detections[i].detection.box.y, fa.detections[i].detection.box.y);
  EXPECT_EQ(fn.labels.size(), fa.labels.size());
}

TEST(Simulator, LabelsOnlyInsideCameraViewButPointsAllAround) {
  const Simulator sim(small_scene(), 1);
  const SimFrame f = sim.frame(0);
  std::vector<int> labelled;
  for (const auto& l : f.labels) labelled.push_back(l.track_id);
  EXPECT_EQ(labelled, (std::vector<int>{0, 2, 3}));  // "side" at 60 deg is outside +-45 deg
  // ... yet it has LiDAR points (360 deg cloud) and none of them are in the label set.
  EXPECT_GT(f.objects[1].returned, 50);
  EXPECT_FALSE(f.objects[1].in_view);
  bool behind = false;
  for (std::size_t i = 0; i < f.scan.num_points(); ++i) behind |= f.scan.points[4 * i] < -5;
  EXPECT_TRUE(behind);
}

TEST(Simulator, WallHidesCarAndLevelsFollowVisibleShare) {
  const Simulator sim(small_scene(), 1);
  const SimFrame f = sim.frame(0);
  const auto& hidden = f.objects[2];
  EXPECT_GT(hidden.potential_hits, 0);
  EXPECT_LT(hidden.first_hits, hidden.potential_hits);
  for (const auto& l : f.labels)
    if (l.track_id == 2) {
      EXPECT_EQ(l.occluded, occlusion_level(hidden.first_hits, hidden.potential_hits));
    }
  EXPECT_EQ(occlusion_level(80, 100), 0);
  EXPECT_EQ(occlusion_level(50, 100), 1);
  EXPECT_EQ(occlusion_level(1, 100), 2);
  EXPECT_EQ(occlusion_level(0, 100), 3);
  EXPECT_EQ(occlusion_level(0, 0), 3);
}

TEST(Simulator, OcclusionScenarioHidesTheCarForOverASecond) {
  const Simulator sim(load_scenario(std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/occlusion.yaml"), 3);
  std::vector<bool> detected, dark;  // per frame: car detected; no ray reaches it
  for (int i = 0; i < sim.num_frames(); ++i) {
    const SimFrame f = sim.frame(i, false);
    bool d = false;
    for (const auto& det : f.detections) d |= det.actor == 0;
    detected.push_back(d);
    dark.push_back(f.objects[0].in_view && f.objects[0].first_hits == 0);
  }
  // Longest stretch without a detection that ends before the sequence does.
  int best_start = 0, best_len = 0;
  for (int i = 0; i < sim.num_frames();) {
    int j = i;
    while (j < sim.num_frames() && !detected[static_cast<std::size_t>(j)]) ++j;
    if (j < sim.num_frames() && j - i > best_len) best_start = i, best_len = j - i;
    i = j + 1;
  }
  int dark_frames = 0, seen_before = 0;
  for (int i = best_start; i < best_start + best_len; ++i) dark_frames += dark[static_cast<std::size_t>(i)];
  for (int i = 0; i < best_start; ++i) seen_before += detected[static_cast<std::size_t>(i)];
  EXPECT_GE(best_len, 11) << "frames at 10 Hz without a detection: more than a second";
  EXPECT_GE(dark_frames, 8) << "because the truck hides it, not by chance";
  EXPECT_GE(seen_before, 100) << "detected for about 10 s before it disappears";
}

TEST(Simulator, CalibAgreesWithGroundToCamera) {
  const io::KittiCalib k = make_calib(CameraConfig{});
  Box3D g{12.0, -3.0, -0.98, 4.0, 1.8, 1.5, 0.4};
  const io::CameraBox c = io::ground_to_camera(g);
  // The LiDAR point at the bottom-face centre maps onto the camera box's (x, y, z).
  const Eigen::Vector3d p = io::velo_to_camera({g.x, g.y, g.z - g.h / 2}, k);
  EXPECT_NEAR(p.x(), c.x, 1e-12);
  EXPECT_NEAR(p.y(), c.y, 1e-12);
  EXPECT_NEAR(p.z(), c.z, 1e-12);
}

TEST(Simulator, ImageBoxesHaveThePinholeSize) {
  // A 1.5 m tall car 20 m ahead, square to the camera: about f * h / z = 54 px tall.
  const Simulator sim(parse_scenario("actors:\n  - {type: Car, shape: box, size_m: [4, 1.8, 1.5], "
                                     "start: {x_m: 22, y_m: 0, yaw_deg: 90}}\n",
                                     "one.yaml"),
                      1);
  const SimFrame f = sim.frame(0);
  ASSERT_EQ(f.labels.size(), 1u);
  const Box2D& b = f.labels[0].image_box;
  // Nearest face at x = 22 - 0.9 (yawed 90 deg: width along x); bottom edge 1.73 m below.
  const double f_px = 721.5377, z_near = 22 - 0.9;
  EXPECT_NEAR(b.y2, 172.854 + f_px * 1.73 / z_near, 0.5);
  EXPECT_NEAR(b.y1, 172.854 + f_px * (1.73 - 1.5) / (22 + 0.9), 0.5);
  EXPECT_NEAR(b.x2 - b.x1, 2 * f_px * 2.0 / z_near, 0.5);
  EXPECT_GT(b.y2 - b.y1, 25);  // well above the evaluator's 25 px cut
  EXPECT_EQ(f.labels[0].truncated, 0);
  EXPECT_EQ(f.labels[0].occluded, 0);
  EXPECT_NEAR(std::abs(f.labels[0].box.ry), kPi, 1e-9);  // yaw 90 deg -> ry = -yaw - pi/2 = -pi
}

}  // namespace
}  // namespace mot3d::sim
