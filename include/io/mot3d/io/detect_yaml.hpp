// Detector and odometry parameters from YAML (examples/config/detect_*.yaml). Unknown keys
// and bad values are errors naming the file and line; unspecified fields keep the preset.
//
// Schema (every key optional):
//   detector:
//     preset: hdl64 | vlp32                 # base values (default hdl64); vlp32 also for 16 beams
//     crop: {min_range_m, max_range_m, min_z_m, max_z_m}     # sensor frame, metres
//     voxel_leaf_m: 0.1
//     ground: {method: ransac_bands | morphological, sensor_height_m, sectors,
//              band_edges_m: [metres...], distance_threshold_m, max_slope_deg, max_step_m,
//              seed_margin_m, min_cell_points, ransac_iterations,
//              pmf_cell_m, pmf_max_window_m, pmf_slope, pmf_initial_distance_m, pmf_max_distance_m}
//     cluster: {method: euclidean | conditional, tolerance_m, min_tolerance_m, tolerance_per_m,
//               max_tolerance_m, min_points, min_fragment_points, max_points, merge_gap_m, merge_min_extent_m,
//               fragment_gap_m, fragment_radial_deg, fragment_stacked_gap_m, wheel_max_width_m, threads}
//     classify:
//       min_score: 0.15                     # (0, 1]
//       max_footprint_m: 8.0
//       top_cut_margin_m, fov_top_deg, beam_step_deg   # drop clusters cut by the top of the view
//       car_length_along_sight: false       # ambiguous car views: length along the line of sight
//       car_length_by_profile_m             # ... or along the side whose top steps more (bonnet to roof)
//       car_overlap_min_points, car_overlap_shrink_m  # ... or the other way when that one overlaps others
//       car_min_top_step_m                  # flat-topped clusters (hedges, walls) are no car
//       car_narrow_along_sight_deg          # cyclist-sized clusters along the line of sight are no car
//       car_ambiguous_score_factor          # score factor of a car view whose heading is a guess
//       cyclist_min_depth_step_m            # a wheel nearer than the rider: a cyclist end on
//       cyclist_min_top_step_m              # a head a metre above the wheels: a cyclist side on
//       Car | Pedestrian | Cyclist: {length_m: [min, max], width_m: [min, max],
//                                    height_m: [min, max], prior_lwh_m: [l, w, h], full_score_points}
//   odometry: {method: ndt | gicp, min_range_m, max_range_m, ndt_voxel_leaf_m, gicp_voxel_leaf_m,
//              gicp_ground_margin_m, gicp_ground_voxel_leaf_m, object_margin_m, ndt_resolution_m, ndt_step_m,
//              gicp_max_correspondence_m, max_iterations, epsilon_m, constant_velocity_guess,
//              keyframe_distance_m, keyframe_angle_deg}
#pragma once

#include "mot3d/detect_config.hpp"

#include <string>

namespace mot3d::io {

struct DetectFileConfig {
  detect::DetectorConfig detector;
  detect::OdometryConfig odometry;
};

/// Loads a file on top of `base` (a `detector.preset` key in the file replaces the base detector).
DetectFileConfig load_detect_config(const std::string& path, const DetectFileConfig& base = {});
/// Applies YAML text on top of `base` (`name` is used in error messages).
DetectFileConfig apply_detect_config_yaml(const DetectFileConfig& base, const std::string& yaml_text,
                                          const std::string& name);

}  // namespace mot3d::io
