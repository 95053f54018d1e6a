// Moving boxes between an ego frame and the world frame (ground-plane frames).
#pragma once

#include "mot3d/types.hpp"

namespace mot3d {

/// A box given in the ego frame of `pose` (world <- ego), expressed in the world frame.
Box3D to_world(const Box3D& box_in_ego, const EgoPose& pose);

}  // namespace mot3d
