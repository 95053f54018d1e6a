#include "mot3d/ego_pose.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d {

Box3D to_world(const Box3D& b, const EgoPose& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  Box3D w = b;
  w.x = p.x + c * b.x - s * b.y;
  w.y = p.y + s * b.x + c * b.y;
  w.z = p.z + b.z;
  w.yaw = wrap_angle(b.yaw + p.yaw);
  return w;
}

}  // namespace mot3d
