// LiDAR odometry by scan-to-keyframe registration with PCL (GICP or NDT): each new scan is
// registered against the current keyframe, starting from the previous motion (constant
// velocity), and chained into world <- sensor poses; the scan becomes the keyframe once the
// sensor has moved or turned far enough from it (OdometryConfig::keyframe_*), so a standing
// or slow ego adds no error per scan. The world frame is the sensor frame of the first scan.
#pragma once

#include "mot3d/detect_config.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/types.hpp"

#include <Eigen/Geometry>
#include <memory>
#include <vector>

namespace mot3d::detect {

/// Rigid 3D motion -> the ground-plane pose the tracker uses (x, y, z, yaw about +z).
EgoPose to_ego_pose(const Eigen::Isometry3d& world_from_sensor);

class LidarOdometry {
 public:
  explicit LidarOdometry(const OdometryConfig& cfg);
  ~LidarOdometry();
  LidarOdometry(const LidarOdometry&) = delete;
  LidarOdometry& operator=(const LidarOdometry&) = delete;

  /// Adds the next scan; returns world <- sensor for it. The first scan is the identity.
  /// A scan with too few points to register keeps the constant-velocity prediction.
  /// `objects`: boxes of what was detected in this scan, in its frame (detect()'s output);
  /// their points are left out (OdometryConfig::object_margin_m), for objects may move.
  Eigen::Isometry3d add_scan(const pointcloud::PointCloud& scan, const std::vector<Box3D>& objects = {});
  /// Motion of the last scan relative to the one before: previous <- current.
  const Eigen::Isometry3d& last_motion() const { return motion_; }
  /// Whether the last registration converged (false for the first scan).
  bool last_converged() const { return converged_; }

  /// One registration, target <- source, from `guess`: the unit tested core.
  static Eigen::Isometry3d register_scans(const pointcloud::PointCloud& target, const pointcloud::PointCloud& source,
                                          const Eigen::Isometry3d& guess, const OdometryConfig& cfg,
                                          bool* converged = nullptr);

 private:
  struct Impl;
  OdometryConfig cfg_;
  std::unique_ptr<Impl> impl_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d motion_ = Eigen::Isometry3d::Identity();
  bool converged_ = false;
  int scans_ = 0;
};

}  // namespace mot3d::detect
