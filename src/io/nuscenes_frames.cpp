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

namespace {

Eigen::Isometry3d rigid(const Vec3& t, const Quat& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return T;
}

}  // namespace

Eigen::Isometry3d global_from_ego(const LidarKeyframe& kf) { return rigid(kf.ego_translation, kf.ego_rotation); }

Eigen::Isometry3d ego_from_sensor(const LidarKeyframe& kf) { return rigid(kf.sensor_translation, kf.sensor_rotation); }

Box3D to_ego(const Box3D& b, const LidarKeyframe& kf) {
  const Eigen::Isometry3d ego_from_global = global_from_ego(kf).inverse();
  const Eigen::Vector3d c = ego_from_global * Eigen::Vector3d(b.x, b.y, b.z);
  const Eigen::Vector3d heading = ego_from_global.linear() * Eigen::Vector3d(std::cos(b.yaw), std::sin(b.yaw), 0.0);
  Box3D e = b;
  e.x = c.x();
  e.y = c.y();
  e.z = c.z();
  e.yaw = wrap_angle(std::atan2(heading.y(), heading.x()));
  return e;
}

}  // namespace mot3d::io::nuscenes
