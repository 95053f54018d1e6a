// nuScenes tracking evaluation, reproducing the official devkit (nuscenes-devkit
// TrackingEval, config tracking_nips_2019, py-motmetrics 1.4.0) number for number:
// range filter on the LIDAR_TOP keyframe's ego distance, zero-point GT removal,
// bicycle racks, per-track score averaging, interpolation with the devkit's weights,
// CLEAR MOT with carried-over matches at 2 m centre distance, 40 recall thresholds,
// AMOTA/AMOTP and the overall means/sums. See docs/nuscenes.md.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace mot3d::eval::nuscenes {

struct TrackingEvalConfig {
  /// Metres of ego distance (x-y, global axes) below which boxes count, per class.
  std::map<std::string, double> class_range{{"car", 50},        {"truck", 50},     {"bus", 50},
                                            {"trailer", 50},    {"pedestrian", 40}, {"motorcycle", 40},
                                            {"bicycle", 40}};
  double dist_th_tp = 2.0;  ///< metres; a centre distance >= this is no match
  double min_recall = 0.1;
  int num_thresholds = 40;
};

/// The 17 metrics of one class or of the overall row; NaN where the devkit has NaN.
struct TrackingMetrics {
  double amota, amotp, recall, motar, gt, mota, motp, mt, ml, faf, tp, fp, fn, ids, frag, tid, lgd;
};
/// Names in the order of TrackingMetrics' fields.
const std::array<const char*, 17>& metric_names();
double metric(const TrackingMetrics& m, std::size_t i);

/// The devkit's metrics_details of one class: 40 values per metric, from the highest
/// target recall (1.0) to the lowest (0.1).
struct ClassDetails {
  std::vector<double> confidence, recall_hypo;
  std::map<std::string, std::vector<double>> values;  ///< recall motar mota motp faf gt tp mt ml fp fn ids frag tid lgd
};

/// Boxes left after each loading stage (the devkit's filter_eval_boxes / create_tracks).
struct StageCounts {
  long loaded = 0, after_range = 0, after_points = 0, after_bike_rack = 0, after_interpolation = 0;
  long tracks_after_filter = 0;  ///< distinct (scene, tracking id) after the filters
};

struct TrackingEvalResult {
  std::vector<std::string> classes;           ///< the 7 tracking classes
  std::vector<TrackingMetrics> per_class;
  TrackingMetrics overall{};
  std::vector<ClassDetails> details;
  std::map<std::string, StageCounts> gt_counts, pred_counts;  ///< per class and "all"
  std::vector<std::string> scenes;            ///< evaluated scene names, in evaluation order
  double seconds = 0;                         ///< wall time of the evaluation proper
};

/// Evaluates `submission` on the scenes `scenes` (indices into db.scenes). Every sample
/// of those scenes must be a key of the submission. Samples of other scenes are an error
/// when `strict_sample_set` (the devkit's rule when it evaluates a whole split), ignored
/// otherwise. Throws std::invalid_argument with the offending sample.
TrackingEvalResult evaluate_tracking(const io::nuscenes::Database& db, const io::nuscenes::Submission& submission,
                                     const std::vector<int>& scenes, const TrackingEvalConfig& config = {},
                                     bool strict_sample_set = true);

/// Metrics as JSON: {"overall": {...}, "per_class": {class: {...}}, "metrics_details": ...,
/// "counts": ...}, NaN written as null.
std::string tracking_result_json(const TrackingEvalResult& r);
/// Human-readable table (per class and overall).
std::string format_tracking_result(const TrackingEvalResult& r);

}  // namespace mot3d::eval::nuscenes
