// TrackerConfig from YAML (examples/config/*.yaml) and from `--set key=value`
// overrides. Unknown keys and bad values are errors naming the file and line.
//
// Schema (every key optional; unspecified fields keep the base preset's value):
//   preset: kitti | seed | nuscenes   # base values (default: kitti)
//   solver: greedy | hungarian
//   termination: seed | paper
//   history_length: 32                # states kept per tracklet
//   max_dt: 10.0                      # seconds
//   predict_dt: 0.1                   # seconds, horizon of the reported prediction
//   output: {skip_newborn, only_associated, only_high: bool, image_box: detection|projection,
//            box: filter|detection (3D box written; detection: the associated detection's),
//            score: detection|confidence|product (sets every class)}
//   ablation: {reidentification, local_stage, force_cv, size_affinity: bool}
//   classes:
//     all | Car | Pedestrian | Cyclist:   # "all" is applied first, then each class
//       motion: ctrv | cv | seed_ctrv | seed_cv
//       size_form: product | sum, size_update: window_mean | recursive,
//       tracklet_affinity: filter | mean_velocity
//       position_affinity: mahalanobis | giou, position_giou_scale, position_giou_min
//                                                 # tracklet-detection position term and its gate
//       giou_weight                                                  # extra w * (GIoU - 1) term
//       beta, tau_c, gate_log_affinity, size_window, termination_constant,
//       birth_confidence_factor, min_report_confidence, max_missed_seconds,
//       score: detection|confidence|product   # reported score of this class
//       process: {accel, yaw_accel, vertical_accel, position, yaw, sensor_frame_position}
//       measurement: {xy, z, yaw}
//       initial: {speed, yaw_rate, vertical}
//       step: {seconds, initial: [4], initial_rate, process: [4], process_rate: [4],
//              process_speed, measurement: [4]}   # seed_* models: variances per step, camera axes
#pragma once

#include "mot3d/config.hpp"

#include <string>
#include <vector>

namespace mot3d::io {

/// Loads a config file; its `preset` (default kitti) is the base.
TrackerConfig load_tracker_config(const std::string& path);
/// Applies YAML text on top of `base` (`name` is used in error messages).
TrackerConfig apply_tracker_config_yaml(const TrackerConfig& base, const std::string& yaml_text,
                                        const std::string& name);
/// Applies one `dotted.key=value` override, e.g. `classes.Car.beta=5.0` or `solver=hungarian`.
void apply_override(TrackerConfig& cfg, const std::string& assignment);
/// The whole configuration as YAML (round-trips through apply_tracker_config_yaml).
std::string tracker_config_to_yaml(const TrackerConfig& cfg);

}  // namespace mot3d::io
