// CLEAR MOT events of one class as py-motmetrics 1.4.0's MOTAccumulator.update produces
// them (carried-over matches first, then a minimum-cost assignment), and the metrics the
// devkit computes from them.
#pragma once

#include "nuscenes_tracks.hpp"

#include <limits>
#include <vector>

namespace mot3d::eval::nuscenes::detail {

/// One class's boxes of one sample, with the centre distances that can match (< 2 m).
struct ClassFrame {
  std::vector<int> gt_ids, pred_ids;
  std::vector<double> pred_scores;
  std::vector<double> dist;  ///< gt x pred, row-major; NaN where no match is allowed
};

/// Frames of one class per scene (every sample, also empty ones).
using ClassScenes = std::vector<std::vector<ClassFrame>>;

ClassScenes class_frames(const Tracks& tracks, int cls, double dist_th_tp);

/// sklearn.metrics.pairwise.euclidean_distances for 2-D points (the expanded form
/// sqrt(max(0, -2 a.b + |a|^2 + |b|^2)), as the devkit computes it).
double sklearn_distance(double ax, double ay, double bx, double by);

/// Metrics of one pass at one score threshold (the devkit's MOT_METRIC_MAP values).
struct PassMetrics {
  double gt = 0, tp = 0, fp = 0, fn = 0, ids = 0, frag = 0, mt = 0, ml = 0;
  double recall = 0, motar = 0, mota = 0, motp = 0, faf = 0, tid = 0, lgd = 0;
};

/// Runs the matching with predictions whose score >= threshold (all if NaN). With
/// `match_scores`, collects the scores of predictions whose id had a MATCH in their frame.
PassMetrics accumulate(const ClassScenes& frames, double threshold, std::vector<double>* match_scores);

}  // namespace mot3d::eval::nuscenes::detail
