// Small synthetic clouds with known answers for the detector and odometry tests.
#pragma once

#include "mot3d/pointcloud/pointcloud.hpp"

#include <cmath>
#include <random>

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

}  // namespace mot3d::test
