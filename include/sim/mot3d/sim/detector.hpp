// Detector model: turns ground-truth boxes and their LiDAR point counts into noisy,
// scored detections with misses and false positives.
//
// For an object of class c at range r with n returned points:
//   detected with probability  p_max * n^2 / (n^2 + points_half^2)   (0 if n < min_points)
//   position noise             N(0, (position_sigma + position_sigma_per_m * r)^2) on x, y, z
//   size noise                 l, w, h times (1 + N(0, size_sigma_rel^2))
//   heading noise              N(0, (yaw_sigma + yaw_sigma_per_m * r)^2), plus pi with
//                              probability flip_probability
//   score                      clamp(n / (n + points_half) * exp(-|dp| / score_error_scale)
//                                    * (0.7 if flipped) + N(0, score_noise^2), 0.01, 1)
// False positives: Poisson(false_positives_per_frame) per class, uniform over the camera
// field of view between fp_range_min and fp_range_max, class-typical size, score uniform in
// [fp_score_min, fp_score_max].
#pragma once

#include "mot3d/sim/scenario.hpp"
#include "mot3d/types.hpp"

#include <vector>

namespace mot3d::sim {

class Rng;

struct TruthObservation {
  Box3D box;            ///< sensor frame
  Category category = Category::Unknown;
  int points = 0;       ///< returned LiDAR points on the object
  int actor = -1;       ///< index into Scenario::actors
};

struct SimDetection {
  Detection detection;  ///< sensor frame box; image_box filled by the caller
  int actor = -1;       ///< -1 for a false positive
  bool flipped = false;
};

/// Class-typical size (l, w, h in metres) used for false positives.
Eigen::Vector3d typical_size(Category c);
/// p_max * n^2 / (n^2 + points_half^2), or 0 below min_points.
double detection_probability(const DetectorClassConfig& c, int points);

std::vector<SimDetection> detect(const DetectorConfig& config, const CameraConfig& camera,
                                 double ground_z, const std::vector<TruthObservation>& truth,
                                 Rng& rng);

}  // namespace mot3d::sim
