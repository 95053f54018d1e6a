// GT and predicted tracks of the evaluated scenes, built the way the devkit's
// load_gt / load_prediction / filter_eval_boxes / create_tracks build them.
#pragma once

#include "mot3d/eval/nuscenes.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mot3d::eval::nuscenes::detail {

/// One box as the matching sees it: centre in the global x-y plane (metres).
struct EvalBox {
  double x = 0, y = 0;
  double score = -1;  ///< averaged track score (predictions), -1 for GT
  int id = -1;        ///< per-scene track id (GT: instance, predictions: tracking_id)
  int cls = -1;       ///< index into io::nuscenes::tracking_classes()
};

struct SceneTracks {
  std::string name;
  std::vector<std::vector<EvalBox>> gt, pred;  ///< per sample, in time order
  int num_gt_ids = 0, num_pred_ids = 0;
  std::vector<int> gt_instance;                ///< per-scene GT id -> instance index
};

struct Tracks {
  std::vector<SceneTracks> scenes;
  std::map<std::string, StageCounts> gt_counts, pred_counts;
};

Tracks build_tracks(const io::nuscenes::Database& db, const io::nuscenes::Submission& sub,
                    const std::vector<int>& scenes, const TrackingEvalConfig& cfg, bool strict_sample_set);

/// points_in_box of the devkit for one point: the box's corners from centre, size [w, l, h]
/// and rotation, projections onto three edges, bounds inclusive.
bool point_in_box(const io::nuscenes::Vec3& point, const io::nuscenes::Vec3& centre, const io::nuscenes::Vec3& wlh,
                  const io::nuscenes::Quat& rotation);

/// Interpolation of one scene's frames (devkit interpolate_tracks): fills, per track id,
/// the frames strictly between its first and last box, weight (t_R - t)/(t_R - t_L) on
/// the right box; appended after each frame's own boxes.
void interpolate(std::vector<std::vector<EvalBox>>& frames, const std::vector<std::int64_t>& timestamps_us);

/// Replaces every box's score by the numpy mean of its track's scores (predictions).
void average_track_scores(std::vector<std::vector<EvalBox>>& frames, int num_ids);

}  // namespace mot3d::eval::nuscenes::detail
