// Drift of an estimated ego trajectory against the true one: both are expressed relative
// to their first pose, then the end-point errors are divided by the distance travelled.
#pragma once

#include "mot3d/types.hpp"

#include <vector>

namespace mot3d::eval {

struct OdometryDrift {
  double distance_m = 0;             ///< length of the true path
  double translation_error_m = 0;    ///< at the last pose, ground plane
  double heading_error_deg = 0;      ///< at the last pose
  double translation_per_100m = 0;   ///< metres of error per 100 m travelled
  double heading_per_100m_deg = 0;   ///< degrees of error per 100 m travelled
  double max_translation_error_m = 0;  ///< over all poses
};

/// `truth` and `estimate` are world <- ego per frame, same frames, same order (at least 2).
/// Throws std::invalid_argument on mismatched sizes or a path shorter than 1 m.
OdometryDrift odometry_drift(const std::vector<EgoPose>& truth, const std::vector<EgoPose>& estimate);

}  // namespace mot3d::eval
