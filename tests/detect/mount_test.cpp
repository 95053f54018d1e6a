// The detector on a LiDAR mounted higher than KITTI's 1.73 m: the sensor's height is measured
// in each scan (GroundConfig::sensor_height_m 0), not assumed.
#include "mot3d/detect/detector.hpp"
#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::detect {
namespace {

struct Recall {
  int found = 0, counted = 0;
  double rate() const { return counted ? static_cast<double>(found) / counted : 0.0; }
};

// Car recall (a Car detection within 1 m of the centre) over every 8th of the first 40 frames
// of the street drive with the LiDAR `mount_m` above the road; cars within 40 m, occlusion <= 1.
Recall car_recall(double mount_m, const DetectorConfig& cfg, double* measured_m = nullptr) {
  sim::Scenario s = sim::load_scenario(std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/street_drive.yaml");
  s.lidar.height = mount_m;
  const sim::Simulator sim(s, s.seed);
  Recall r;
  for (int f = 0; f < 40; f += 8) {
    const sim::SimFrame fr = sim.frame(f, true);
    const pointcloud::PointCloud cloud = pointcloud::from_xyzi(fr.scan.points);
    if (measured_m) *measured_m = detect_stages(cloud, cfg).sensor_height_m;
    const std::vector<Detection> dets = detect(cloud, cfg);
    for (const sim::ObjectTruth& o : fr.objects) {
      const auto cat = sim::detected_category(s.actors[static_cast<std::size_t>(o.actor)].type);
      if (cat != Category::Car || std::hypot(o.box.x, o.box.y) > 40 ||
          sim::occlusion_level(o.first_hits, o.potential_hits) > 1)
        continue;
      ++r.counted;
      for (const Detection& d : dets)
        if (d.category == Category::Car && std::hypot(d.box.x - o.box.x, d.box.y - o.box.y) <= 1.0) {
          ++r.found;
          break;
        }
    }
  }
  return r;
}

// Measured (bench/RESULTS.md, Detection by stage): with the LiDAR 2.6 m high the street drive's
// Car recall is 0.95 with the height measured and 0.27 with 1.73 m assumed, which seeds the
// ground 0.87 m above the road and takes the lower part of every car for ground.
TEST(DetectMount, ATallMountIsMeasuredNotAssumed) {
  const DetectorConfig measured = detector_preset_64();
  ASSERT_EQ(measured.ground.sensor_height_m, 0) << "the default measures the height";
  double seen_m = 0;
  const Recall tall = car_recall(2.6, measured, &seen_m);
  std::cout << "[ street drive, LiDAR 2.6 m high ] Car recall " << tall.rate() << " (" << tall.counted
            << " cars), height measured " << seen_m << " m\n";
  ASSERT_GT(tall.counted, 10);
  EXPECT_NEAR(seen_m, 2.6, 0.05);
  EXPECT_GT(tall.rate(), 0.8);

  DetectorConfig assumed = measured;
  assumed.ground.sensor_height_m = 1.73;
  const Recall wrong = car_recall(2.6, assumed);
  std::cout << "[ street drive, LiDAR 2.6 m high, 1.73 m assumed ] Car recall " << wrong.rate() << "\n";
  EXPECT_LT(wrong.rate(), 0.6) << "the scene no longer shows what measuring the height prevents";

  const Recall usual = car_recall(1.73, measured, &seen_m);
  EXPECT_NEAR(seen_m, 1.73, 0.05);
  EXPECT_GT(usual.rate(), 0.8);
}

TEST(DetectMount, NoRoadReturnsGiveNoMeasuredHeight) {
  pointcloud::PointCloud near_only;  // everything within 3 m of the sensor
  for (int i = 0; i < 100; ++i) near_only.push_back(1.0f + 0.01f * static_cast<float>(i), 0.5f, -1.7f, 0.1f);
  EXPECT_FALSE(measured_sensor_height(near_only).has_value());
  EXPECT_FALSE(measured_sensor_height(pointcloud::PointCloud{}).has_value());
  GroundConfig g;
  EXPECT_EQ(sensor_height_for(near_only, g), GroundConfig::kFallbackSensorHeightM);
  g.sensor_height_m = 2.1;
  EXPECT_EQ(sensor_height_for(near_only, g), 2.1) << "a set height is used as it is";
}

}  // namespace
}  // namespace mot3d::detect
