#include "mot3d/io/sensor_frames.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d::io {

Eigen::Isometry3d ground_from_velodyne(const std::optional<KittiCalib>& calib) {
  if (!calib) return Eigen::Isometry3d::Identity();
  // camera <- velodyne, then ground <- camera (the fixed axis permutation of io/kitti.hpp).
  Eigen::Isometry3d cam_from_velo = Eigen::Isometry3d::Identity();
  cam_from_velo.linear() = calib->R_rect * calib->Tr_velo_cam.leftCols<3>();
  cam_from_velo.translation() = calib->R_rect * calib->Tr_velo_cam.col(3);
  Eigen::Matrix3d ground_from_cam;
  ground_from_cam << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.linear() = ground_from_cam * cam_from_velo.linear();
  g.translation() = ground_from_cam * cam_from_velo.translation();
  // Keep it rigid: calibration files carry rounded rotations.
  g.linear() = Eigen::Quaterniond(g.rotation()).normalized().toRotationMatrix();
  return g;
}

Detection to_tracking_frame(const Detection& d, const Eigen::Isometry3d& G, const std::optional<KittiCalib>& calib) {
  Detection out = d;
  const Eigen::Vector3d c = G * Eigen::Vector3d(d.box.x, d.box.y, d.box.z);
  const Eigen::Vector3d heading = G.linear() * Eigen::Vector3d(std::cos(d.box.yaw), std::sin(d.box.yaw), 0);
  out.box.x = c.x(), out.box.y = c.y(), out.box.z = c.z();
  out.box.yaw = wrap_angle(std::atan2(heading.y(), heading.x()));
  if (calib) {
    const auto ib = project_to_image(ground_to_camera(out.box), *calib);
    if (ib) out.image_box = *ib;
  }
  return out;
}

Eigen::Isometry3d pose_in_tracking_frame(const Eigen::Isometry3d& P, const Eigen::Isometry3d& G) {
  return G * P * G.inverse();
}

}  // namespace mot3d::io
