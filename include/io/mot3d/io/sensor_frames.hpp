// Sensor (velodyne) frame -> the frame the result files use: the one place where a
// sensor-frame transform is made (clouds, detections and odometry poses all go through it). Without a calibration the
// LiDAR frame itself is the tracking frame; with a KITTI calibration boxes and poses move
// to the ground-plane frame under the rectified camera (x_g = z_c, y_g = -x_c, z_g = -y_c).
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/types.hpp"

#include <Eigen/Geometry>
#include <optional>

namespace mot3d::io {

/// camera-ground <- velodyne as a rigid motion (identity without calib).
Eigen::Isometry3d ground_from_velodyne(const std::optional<KittiCalib>& calib);
/// A box from the sensor frame into the tracking frame; its image box (with calib) from P2.
Detection to_tracking_frame(const Detection& d, const Eigen::Isometry3d& ground_from_velo,
                            const std::optional<KittiCalib>& calib);
/// world <- velodyne poses (world = first scan) -> world' <- camera-ground poses with
/// world' the camera-ground frame of the first scan: G * P * G^-1.
Eigen::Isometry3d pose_in_tracking_frame(const Eigen::Isometry3d& world_from_velo, const Eigen::Isometry3d& ground_from_velo);

}  // namespace mot3d::io
