// nuScenes global-frame boxes <-> the tracker's ground-plane frame (mot3d/types.hpp).
//
// nuScenes: centre [x, y, z] in the global frame (metres), size [w, l, h] with the box's
// own x axis along the length, rotation quaternion [w, x, y, z]. The global frame is
// already x/y on the ground and z up, so the conversion keeps x, y, z, takes l = size[1],
// w = size[0], h = size[2] and yaw = the rotation's heading about +z, wrapped to (-pi, pi].
// Pitch and roll of a box (zero in nuScenes annotations) are dropped.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/types.hpp"

namespace mot3d::io::nuscenes {

/// Heading about +z of a rotation quaternion [w, x, y, z], radians in (-pi, pi].
double yaw_of(const Quat& q);
/// Rotation by `yaw` radians about +z.
Quat quaternion_of_yaw(double yaw);

Box3D to_box3d(const Vec3& translation, const Vec3& size_wlh, const Quat& rotation);
void from_box3d(const Box3D& box, Vec3& translation, Vec3& size_wlh, Quat& rotation);

/// Planar ego pose (world <- ego) of a keyframe: translation and heading of its ego pose.
EgoPose ego_pose_of(const LidarKeyframe& kf);

}  // namespace mot3d::io::nuscenes
