#include "mot3d/io/nuscenes_frames.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d::io::nuscenes {

double yaw_of(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return wrap_angle(std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)));
}

Quat quaternion_of_yaw(double yaw) { return {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)}; }

Box3D to_box3d(const Vec3& t, const Vec3& wlh, const Quat& q) {
  Box3D b;
  b.x = t[0];
  b.y = t[1];
  b.z = t[2];
  b.w = wlh[0];
  b.l = wlh[1];
  b.h = wlh[2];
  b.yaw = yaw_of(q);
  return b;
}

void from_box3d(const Box3D& b, Vec3& t, Vec3& wlh, Quat& q) {
  t = {b.x, b.y, b.z};
  wlh = {b.w, b.l, b.h};
  q = quaternion_of_yaw(b.yaw);
}

EgoPose ego_pose_of(const LidarKeyframe& kf) {
  EgoPose p;
  p.x = kf.ego_translation[0];
  p.y = kf.ego_translation[1];
  p.z = kf.ego_translation[2];
  p.yaw = yaw_of(kf.ego_rotation);
  return p;
}

}  // namespace mot3d::io::nuscenes
