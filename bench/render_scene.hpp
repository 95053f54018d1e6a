// The synthetic frame the render benchmarks draw: one 64-beam sweep (120,000 points) and
// 50 tracks with covariances and detections.
#pragma once

#include "mot3d/scene/scene.hpp"

#include <cmath>
#include <memory>

namespace mot3d::bench {

using namespace mot3d::viewer;

constexpr double kGroundZ = -1.73;

// A 64-beam spinning LiDAR 1.73 m above a flat road inside a 40 m cylinder of "walls":
// 64 x 1875 = 120,000 returns, like one HDL-64 frame.
inline std::shared_ptr<pointcloud::PointCloud> synthetic_cloud() {
  auto c = std::make_shared<pointcloud::PointCloud>();
  c->has_intensity = true;
  for (int beam = 0; beam < 64; ++beam) {
    const double elev = (-24.8 + 26.8 * beam / 63.0) * M_PI / 180.0;
    for (int k = 0; k < 1875; ++k) {
      const double az = 2 * M_PI * k / 1875;
      double r = elev < 0 ? -kGroundZ / std::tan(-elev) : 1e9;
      const double wall = 40 + 5 * std::sin(3 * az);
      if (r > wall) r = wall;
      c->push_back(static_cast<float>(r * std::cos(az)), static_cast<float>(r * std::sin(az)),
                   static_cast<float>(r * std::tan(elev)), static_cast<float>((beam * 7 + k) % 100) / 100.0f);
    }
  }
  return c;
}

inline FrameInput scene() {
  FrameInput in;
  in.frame = 42;
  in.time = 4.2;
  in.points = synthetic_cloud();
  for (int i = 0; i < 50; ++i) {
    TrackReport t;
    t.id = i;
    t.category = i % 5 == 0 ? Category::Pedestrian : Category::Car;
    const double a = 0.7 * i, r = 6 + 0.6 * i;
    t.box = {r * std::cos(a), r * std::sin(a), kGroundZ + 0.8, 4.2, 1.8, 1.6, a};
    t.confidence = (i % 10) / 9.0;
    t.high_confidence = t.confidence >= 0.45;
    t.reported = true;
    t.predicted_xy = {t.box.x + 0.8 * std::cos(a), t.box.y + 0.8 * std::sin(a)};
    t.predicted_cov_xy << 0.4 + 0.01 * i, 0.05, 0.05, 0.2;
    in.tracks.push_back(t);
    Detection d;
    d.box = t.box;
    d.box.x += 0.3;
    in.detections.push_back(d);
  }
  return in;
}

}  // namespace mot3d::bench
