// Small synthetic clouds with known answers for the detector and odometry tests.
#pragma once

#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <cmath>
#include <random>
#include <string>

namespace mot3d::test {

/// Points on the faces of an upright box (centre cx, cy; bottom at z0; metres, yaw in
/// radians) that face the sensor at the origin, `step` metres apart: what a LiDAR sees.
inline void add_visible_box(pointcloud::PointCloud& c, double cx, double cy, double z0, double l, double w, double h, double yaw,
                            double step) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  // Four side faces: outward normal n, face centre offset and extent along the face.
  struct Face {
    double nx, ny, half_len;
  };
  const Face faces[] = {{1, 0, w / 2}, {-1, 0, w / 2}, {0, 1, l / 2}, {0, -1, l / 2}};
  for (const Face& f : faces) {
    const double ox = f.nx * l / 2, oy = f.ny * w / 2;  // face centre, object frame
    const double wx = cx + cs * ox - sn * oy, wy = cy + sn * ox + cs * oy;
    const double nwx = cs * f.nx - sn * f.ny, nwy = sn * f.nx + cs * f.ny;
    if (nwx * wx + nwy * wy >= 0) continue;  // faces away from the sensor
    const double tx = -f.ny, ty = f.nx;      // along the face, object frame
    for (double s = -f.half_len; s <= f.half_len + 1e-9; s += step)
      for (double z = z0; z <= z0 + h + 1e-9; z += step) {
        const double px = ox + tx * s, py = oy + ty * s;
        c.push_back(static_cast<float>(cx + cs * px - sn * py), static_cast<float>(cy + sn * px + cs * py),
                    static_cast<float>(z), 0.5f);
      }
  }
}

/// Ground points on a grid: z = height(x, y), over the square |x|, |y| <= half metres.
template <class Height>
void add_ground(pointcloud::PointCloud& c, double half, double step, Height height, double min_range = 2.0) {
  for (double x = -half; x <= half; x += step)
    for (double y = -half; y <= half; y += step)
      if (std::hypot(x, y) >= min_range) c.push_back(static_cast<float>(x), static_cast<float>(y),
                                                    static_cast<float>(height(x, y)), 0.2f);
}

/// The first scan of a noiseless simulated scene: the ego at the origin facing +x, and the
/// given `actors:` entries (YAML lines).
inline pointcloud::PointCloud simulated_scan(const std::string& actors) {
  const sim::Scenario s = sim::parse_scenario("name: t\nduration_s: 1\nlidar: {range_noise_m: 0, dropout: 0}\n"
                                              "ego:\n  start: {x_m: 0, y_m: 0, yaw_deg: 0}\nactors:\n" + actors, "t.yaml");
  return pointcloud::from_xyzi(sim::Simulator(s, 1).frame(0).scan.points);
}

}  // namespace mot3d::test
