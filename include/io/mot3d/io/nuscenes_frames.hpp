// nuScenes global-frame boxes <-> the tracker's ground-plane frame (mot3d/types.hpp).
//
// nuScenes: centre [x, y, z] in the global frame (metres), size [w, l, h] with the box's
// own x axis along the length, rotation quaternion [w, x, y, z]. The global frame is
// already x/y on the ground and z up, so the conversion keeps x, y, z, takes l = size[1],
// w = size[0], h = size[2] and yaw = the rotation's heading about +z, wrapped to (-pi, pi].
// Pitch and roll of a box (zero in nuScenes annotations) are dropped.
//
// Ego and sensor frames (rendering): a keyframe's ego pose (global <- ego) and its
// LIDAR_TOP calibration (ego <- sensor) as full 3D rigid transforms, and a global box in
// the keyframe's ego frame.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/types.hpp"

#include <Eigen/Geometry>

namespace mot3d::io::nuscenes {

/// Heading about +z of a rotation quaternion [w, x, y, z], radians in (-pi, pi].
double yaw_of(const Quat& q);
/// Rotation by `yaw` radians about +z.
Quat quaternion_of_yaw(double yaw);

Box3D to_box3d(const Vec3& translation, const Vec3& size_wlh, const Quat& rotation);
void from_box3d(const Box3D& box, Vec3& translation, Vec3& size_wlh, Quat& rotation);

/// Planar ego pose (world <- ego) of a keyframe: translation and heading of its ego pose.
EgoPose ego_pose_of(const LidarKeyframe& kf);

/// global <- ego of a keyframe (its ego_pose: translation in metres, full rotation).
Eigen::Isometry3d global_from_ego(const LidarKeyframe& kf);
/// ego <- sensor of a keyframe (its calibrated_sensor: translation in metres, full rotation).
Eigen::Isometry3d ego_from_sensor(const LidarKeyframe& kf);
/// A ground-plane box given in the global frame (to_box3d), in the keyframe's ego frame:
/// the centre moved by ego <- global, yaw = the heading of the box's x axis in the ego
/// frame (the ego's pitch and roll, a few milliradians, are dropped with it).
Box3D to_ego(const Box3D& global_box, const LidarKeyframe& kf);

}  // namespace mot3d::io::nuscenes
