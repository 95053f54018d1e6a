// LiDAR odometry on the simulator, where the true poses are known: drift over a 120 m drive.
#include "mot3d/detect/detector.hpp"
#include "mot3d/detect/odometry.hpp"
#include "mot3d/eval/odometry_drift.hpp"
#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace mot3d::detect {
namespace {

// The default odometry over every frame of a bundled scene, against the simulator's poses.
// lidar_height_m: the scenario's mount (<= 0) or this many metres above the road.
// with_detections: each scan's detections (the default detector) are given, as `mot3d run` does.
eval::OdometryDrift drift_on(const std::string& scenario_file, double lidar_height_m = 0,
                             const OdometryConfig& cfg = OdometryConfig{}, bool with_detections = false) {
  sim::Scenario s = sim::load_scenario(std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/" + scenario_file);
  if (lidar_height_m > 0) s.lidar.height = lidar_height_m;
  const sim::Simulator sim(s, s.seed);
  LidarOdometry odo{cfg};
  const DetectorConfig detector = detector_preset_64();
  std::vector<EgoPose> truth, estimate;
  for (int f = 0; f < sim.num_frames(); ++f) {
    const sim::SimFrame fr = sim.frame(f, true);
    truth.push_back(fr.ego);
    const pointcloud::PointCloud scan = pointcloud::from_xyzi(fr.scan.points);
    std::vector<Box3D> objects;
    if (with_detections)
      for (const Detection& d : detect(scan, detector)) objects.push_back(d.box);
    estimate.push_back(to_ego_pose(odo.add_scan(scan, objects)));
  }
  return eval::odometry_drift(truth, estimate);
}

TEST(OdometryDrift, StreetDriveStaysUnderTheBound) {
  const eval::OdometryDrift d = drift_on("street_drive.yaml");
  std::cout << "[ street_drive ] " << d.distance_m << " m: translation drift " << d.translation_per_100m
            << " m/100 m, heading drift " << d.heading_per_100m_deg << " deg/100 m, max error "
            << d.max_translation_error_m << " m\n";
  EXPECT_GT(d.distance_m, 100.0);
  // Measured (bench/RESULTS.md): GICP with keyframes (the default) 0.061 m and 0.015 deg per
  // 100 m; NDT with keyframes 0.23 m, 0.055 deg; scan to scan GICP 1.75 m, 0.55 deg. The bounds
  // fail on scan-to-scan GICP, a frame or sign error, or a registration that stops converging.
  EXPECT_LT(d.translation_per_100m, 0.25);
  EXPECT_LT(d.heading_per_100m_deg, 0.2);
}

// The occlusion scene: the ego stands while a truck and cars pass close by. Measured, largest
// error: GICP with keyframes (the default) 30 mm (1.4 mm with every point at 1 m voxels, the
// ground's rings holding it); NDT with keyframes 0.43 m (while the truck
// fills much of the view); scan to scan GICP 2.3 m, NDT 43 m.
TEST(OdometryDrift, StandingEgoAmongPassingTrafficStaysPut) {
  const sim::Scenario s = sim::load_scenario(std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/occlusion.yaml");
  const sim::Simulator sim(s, s.seed);
  LidarOdometry odo{OdometryConfig{}};
  double worst_m = 0;
  for (int f = 0; f < sim.num_frames(); ++f) {
    const sim::SimFrame fr = sim.frame(f, true);
    ASSERT_NEAR(fr.ego.x, sim.frame(0, false).ego.x, 1e-9) << "the scene's ego should stand";
    worst_m = std::max(worst_m, odo.add_scan(pointcloud::from_xyzi(fr.scan.points)).translation().head<2>().norm());
  }
  std::cout << "[ occlusion, standing ego ] largest position error " << worst_m << " m\n";
  EXPECT_LT(worst_m, 0.1);
}

// The parking lot: rows of cars 2.7 m apart and open ground. Measured, largest error over the
// 24 m drive (bench/RESULTS.md, Odometry): 0.36 m with the defaults and no detections given
// (0.035 m with them, below); 19.4 m with every point
// at 1 m voxels (the ground's rings, which travel with the sensor, held it still), 1.1 m
// without the ground at 1 m voxels (the rows alias with the grid).
TEST(OdometryDrift, ParkingRowsAndOpenGroundDoNotHoldTheSensorStill) {
  const eval::OdometryDrift d = drift_on("parking_lot.yaml");
  std::cout << "[ parking_lot ] " << d.distance_m << " m: largest error " << d.max_translation_error_m << " m\n";
  EXPECT_GT(d.distance_m, 20.0);
  EXPECT_LT(d.max_translation_error_m, 0.5);
}

// Given the scan's detections, the odometry leaves their points out: the car leaving its space
// no longer pulls the registration with it. Measured, largest error on the parking lot: 0.035 m
// with them (margin 0.3 m, the default), 0.36 m without; margin 0 m 0.051 m, 1 m 0.115 m.
TEST(OdometryDrift, DetectedObjectsAreLeftOutOfTheRegistration) {
  const eval::OdometryDrift with = drift_on("parking_lot.yaml", 0, OdometryConfig{}, true);
  OdometryConfig keep;
  keep.object_margin_m = -1;  // their points kept although they are given
  const eval::OdometryDrift kept = drift_on("parking_lot.yaml", 0, keep, true);
  std::cout << "[ parking_lot ] largest error with the detections left out " << with.max_translation_error_m
            << " m, kept " << kept.max_translation_error_m << " m\n";
  EXPECT_LT(with.max_translation_error_m, 0.1);
  EXPECT_GT(kept.max_translation_error_m, 0.2) << "the scene no longer shows what leaving objects out prevents";
}

// The ground is found in each scan, not assumed 1.73 m below the sensor. With a cut fixed
// 1.2 m below the sensor, a tall mount sets the lower part of every car apart as ground, at the
// coarse leaf. Measured on the parking lot, largest error with the level found / with the cut
// 1.2 m below the sensor: 2.0 m mount 0.12 / 0.35 m, 2.6 m 0.19 / 0.28 m, 3.0 m 0.12 / 3.35 m.
// The registration there swings with centimetres of the cut (0.22-0.36 m at 1.73 m), hence
// three mounts. Below 1.5 m both fail there (docs/detect.md, Limits).
TEST(OdometryDrift, TheGroundIsMeasuredInTheScanNotAssumed) {
  for (double mount_m : {2.0, 2.6, 3.0}) {
    const eval::OdometryDrift d = drift_on("parking_lot.yaml", mount_m);
    std::cout << "[ parking_lot, LiDAR " << mount_m << " m high ] largest error " << d.max_translation_error_m << " m\n";
    EXPECT_LT(d.max_translation_error_m, 0.3) << "mount " << mount_m << " m";
  }
  OdometryConfig fixed_cut;
  fixed_cut.gicp_ground_margin_m = 3.0 - 1.2;  // the ground 3.0 m down: the cut 1.2 m below the sensor
  const eval::OdometryDrift fixed = drift_on("parking_lot.yaml", 3.0, fixed_cut);
  std::cout << "[ parking_lot, LiDAR 3.0 m high, cut 1.2 m below it ] largest error " << fixed.max_translation_error_m
            << " m\n";
  EXPECT_GT(fixed.max_translation_error_m, 0.5) << "the scene no longer shows what finding the ground prevents";
}

TEST(OdometryDrift, MetricOnAKnownOffset) {
  // Truth: 100 m straight. Estimate: 2 m short and 1 degree off at the end.
  std::vector<EgoPose> truth, est;
  for (int k = 0; k <= 10; ++k) {
    truth.push_back({10.0 * k, 0, 0, 0});
    est.push_back({9.8 * k, 0, 0, k == 10 ? 3.14159265358979 / 180 : 0});
  }
  const auto d = eval::odometry_drift(truth, est);
  EXPECT_NEAR(d.distance_m, 100, 1e-9);
  EXPECT_NEAR(d.translation_per_100m, 2.0, 1e-9);
  EXPECT_NEAR(d.heading_per_100m_deg, 1.0, 1e-9);
  EXPECT_THROW(eval::odometry_drift(truth, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mot3d::detect
