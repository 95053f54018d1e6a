// nuScenes detection and tracking submissions (the devkit's results JSON):
//   {"meta": {"use_camera": false, ...},
//    "results": {sample_token: [box, ...], ...}}
// Detection box: sample_token, translation, size, rotation, velocity, detection_name,
// detection_score, attribute_name. Tracking box: sample_token, translation, size,
// rotation, velocity, tracking_id, tracking_name, tracking_score. Global frame, metres,
// [w, l, h], quaternion [w, x, y, z], velocity [vx, vy] in m/s.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"

#include <array>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace mot3d::io::nuscenes {

enum class SubmissionKind { Detection, Tracking };

/// The 7 tracking classes, in the devkit's order.
const std::vector<std::string>& tracking_classes();
/// The 10 detection classes.
const std::vector<std::string>& detection_classes();
/// Tracking class of a category name ("vehicle.bus.rigid" -> "bus"), "" if none.
std::string tracking_class_of_category(const std::string& category);

struct SubmissionBox {
  Vec3 translation{};
  Vec3 size{};
  Quat rotation{1, 0, 0, 0};
  std::array<double, 2> velocity{};  ///< m/s, global frame; NaN allowed (the devkit allows it)
  std::string name;                  ///< detection_name or tracking_name
  double score = 0;                  ///< detection_score or tracking_score
  std::string tracking_id;           ///< tracking submissions only
  std::string attribute_name;        ///< detection submissions only
};

struct Submission {
  SubmissionKind kind = SubmissionKind::Tracking;
  std::vector<std::pair<std::string, bool>> meta;  ///< use_camera, use_lidar, ... in file order
  std::vector<Token> samples;                      ///< keys of "results", in file order
  std::vector<std::vector<SubmissionBox>> boxes;   ///< boxes[i] belong to samples[i]
  std::unordered_map<Token, int, TokenHash> index; ///< sample token -> position

  /// Boxes of a sample, nullptr if the sample is not a key.
  const std::vector<SubmissionBox>* find(const Token& sample) const;
  void add_sample(const Token& sample, std::vector<SubmissionBox> b);
};

/// Reads a submission; checks the devkit's rules (every box's sample_token equal to its
/// key, at most `max_boxes_per_sample` boxes, class names from the right list, finite
/// scores). Throws ParseError("path:line: message") naming the sample and box.
Submission read_submission(const std::string& path, SubmissionKind kind, int max_boxes_per_sample = 500);

/// read_submission for a database: also every key must be a sample of `db`, else ParseError
/// "path:0: sample T is not in DATAROOT/VERSION (K of the N samples of the submission are
/// not)". `mot3d track`, `eval` and `render` read nuScenes submissions through this.
Submission read_submission(const std::string& path, SubmissionKind kind, const Database& db);

/// Index into db.samples of every key of `submission`, in key order. Throws
/// std::invalid_argument "submission sample T is not in the database" for the first key
/// that is not a sample of `db`.
std::vector<int> submission_sample_indices(const Database& db, const Submission& submission);

/// Writes a tracking submission atomically. Throws std::invalid_argument (nothing written)
/// when a tracking_id carries two tracking_names, a name is not a tracking class, a score
/// is not finite, or a sample has more than 500 boxes.
void write_tracking_submission(const std::string& path, const Submission& submission);

/// The same text without writing it.
std::string tracking_submission_json(const Submission& submission);

}  // namespace mot3d::io::nuscenes
