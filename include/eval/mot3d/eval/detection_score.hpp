// Scoring of a 3D object detector frame by frame, and of its stages, against ground truth
// in the sensor frame (x forward, y left, z up, metres):
//  - detections matched to objects of their class by centre distance on the ground plane
//    (gates per class), counted per class, per range band and per occlusion level;
//  - a confusion matrix of the whole output, with a row for detections on clutter (walls,
//    poles, trees, shelters, trucks: objects no class stands for) and one for detections on
//    nothing at all;
//  - box errors (centre, size, heading) of the matched detections;
//  - what ground removal and clustering lose, from a label per point.
// Plain data in, counts out: no file, no detector, no simulator.
#pragma once

#include "mot3d/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace mot3d::eval {

/// One object of the truth. category Unknown: clutter, which no detection should report.
struct DetTruth {
  Box3D box;
  Category category = Category::Unknown;
  int occlusion = 0;  ///< KITTI level 0..3 (3: not seen at all)
};

struct DetScoreConfig {
  double gate_car_m = 1.0;    ///< centre distance (metres, ground plane) to match a Car
  double gate_small_m = 0.5;  ///< the same for Pedestrian and Cyclist
  /// Range bands (horizontal distance of the centre, metres): [edges[k], edges[k+1]).
  /// Objects and detections beyond the last edge are ignored.
  std::vector<double> range_edges_m = {0, 20, 40, 60};
  /// Objects above this occlusion level are not counted (neither found nor missed), and a
  /// detection on them is no false positive.
  int max_occlusion = 2;
  /// A detection whose centre lies within this distance (metres) of a clutter box's
  /// footprint is a detection on clutter.
  double clutter_margin_m = 0.3;
  double gate(Category c) const { return c == Category::Car ? gate_car_m : gate_small_m; }
};

struct PrCounts {
  long tp = 0, fn = 0, fp = 0;
  double recall() const { return tp + fn > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fn) : 0.0; }
  double precision() const { return tp + fp > 0 ? static_cast<double>(tp) / static_cast<double>(tp + fp) : 0.0; }
  PrCounts& operator+=(const PrCounts& o) { return tp += o.tp, fn += o.fn, fp += o.fp, *this; }
};

/// Sums of the errors of matched detections (divide by `count`).
struct BoxErrorSums {
  long count = 0;
  double centre_m = 0, length_m = 0, width_m = 0, height_m = 0;  ///< |detected - true|
  double heading_rad = 0;  ///< |difference| modulo pi, in [0, pi/2] (a box has no front)
  BoxErrorSums& operator+=(const BoxErrorSums& o);
};

/// Rows of the confusion matrix: the truth classes, then detections on clutter, then
/// detections on nothing (background). Columns: the detected classes, then "missed".
constexpr int kConfusionClutter = kNumCategories, kConfusionBackground = kNumCategories + 1;
constexpr int kConfusionRows = kNumCategories + 2, kConfusionMissed = kNumCategories, kConfusionCols = kNumCategories + 1;

struct DetectionScore {
  /// [class][range band]: tp and fn by the object's range, fp by the detection's.
  std::array<std::vector<PrCounts>, kNumCategories> by_range;
  /// [class][occlusion level 0..2]: tp and fn only (a false positive has no occlusion).
  std::array<std::array<PrCounts, 3>, kNumCategories> by_occlusion{};
  std::array<std::array<long, kConfusionCols>, kConfusionRows> confusion{};
  std::array<BoxErrorSums, kNumCategories> box{};
  long frames = 0;

  /// Counts of one class summed over the bands below `max_range_m` (band edges only).
  PrCounts total(Category c, const std::vector<double>& edges, double max_range_m) const;
  DetectionScore& operator+=(const DetectionScore& o);
};

/// The matching score_frame counts: per class, pairs within the gate, closest first
/// (ties: lower truth, then lower detection index). Indices are -1 where unmatched.
struct DetectionMatch {
  std::vector<int> truth_match;      ///< per truth object: its detection
  std::vector<int> detection_match;  ///< per detection: its truth object
  std::vector<bool> counted;         ///< per truth object: a class, occlusion <= max, within the bands
  std::vector<int> truth_band, detection_band;  ///< range band, -1 beyond the last edge
  /// Per detection: unmatched and counted as a false positive (not one within the gate of
  /// an object that is not counted, unless it also lies on a counted object of another class).
  std::vector<bool> false_positive;
  std::vector<int> other_class;  ///< per false positive: the counted object of another class it lies on, or -1
};
DetectionMatch match_detections(const std::vector<DetTruth>& truth, const std::vector<Detection>& detections,
                                const DetScoreConfig& cfg);
/// Scores one frame into `score` (which must come from `empty_score(cfg)` or an earlier
/// call with the same cfg). Matching: per class, pairs within the gate, closest first.
/// Detections of class Unknown are ignored.
void score_frame(const std::vector<DetTruth>& truth, const std::vector<Detection>& detections,
                 const DetScoreConfig& cfg, DetectionScore& score);
DetectionScore empty_score(const DetScoreConfig& cfg);

// --- Stages, from a label per point ----------------------------------------------------

/// A point's truth: the index of the truth object whose box (grown by `margin_m` on every
/// side) holds it, else kGroundPoint when it lies within `ground_band_m` of the ground
/// height, else kNoObject.
constexpr int kGroundPoint = -2, kNoObject = -1;
std::vector<int> label_points(const std::vector<float>& x, const std::vector<float>& y, const std::vector<float>& z,
                              const std::vector<DetTruth>& truth, double ground_z_m, double margin_m = 0.1,
                              double ground_band_m = 0.15);

struct GroundScore {
  long object_points = 0, object_points_kept = 0;  ///< points of truth objects, and those not called ground
  long ground_points = 0, ground_points_left = 0;  ///< ground points, and those not called ground
  GroundScore& operator+=(const GroundScore& o);
};
/// labels: label_points of the cloud; is_ground: the ground filter's output (same order).
GroundScore score_ground(const std::vector<int>& labels, const std::vector<std::uint8_t>& is_ground);

struct ClusterScore {
  long objects = 0;      ///< counted objects (a class, at most max_occlusion, in range) with >= min_points obstacle points
  long unclustered = 0;  ///< of those, without a cluster holding min_points of their points
  long split = 0;        ///< their points fall in two or more clusters of min_points and 10 % each
  long merged = 0;       ///< their largest cluster also holds another object's points (min_points and 10 % of it)
  ClusterScore& operator+=(const ClusterScore& o);
};
/// labels: label_points of the clustered cloud; clusters: point indices into it.
ClusterScore score_clusters(const std::vector<int>& labels, const std::vector<std::vector<int>>& clusters,
                            const std::vector<DetTruth>& truth, const DetScoreConfig& cfg, int min_points = 5);

/// Why each counted object was missed and what each false positive was made of, from the
/// clusters and the detection each became. An object's main cluster is the one holding most
/// of its points.
enum class MissCause {
  FewPoints,   ///< fewer than min_points obstacle points (hidden, or called ground)
  Split,       ///< its main cluster holds less than half of its clustered points
  Merged,      ///< a quarter or more of its main cluster is other things' points
  Dropped,     ///< its main cluster gave no detection
  WrongClass,  ///< ... a detection of another class
  Misplaced,   ///< ... one of its class, beyond the gate
  Taken,       ///< ... one within the gate, matched to another object
};
constexpr int kMissCauses = 7;
enum class FalseCause {
  SameClass,   ///< most of its points are an object of its class: a fragment or a misplaced box
  OtherClass,  ///< ... an object of another class
  Clutter,     ///< ... a clutter object (a truth object of no class)
  Nothing,     ///< ... no object (buildings, or anything the truth does not hold)
  Ground,      ///< ... within the ground band
};
constexpr int kFalseCauses = 5;
struct LossCounts {
  std::array<std::array<long, kMissCauses>, kNumCategories> missed{};
  std::array<std::array<long, kFalseCauses>, kNumCategories> false_positives{};  ///< by the class reported
  LossCounts& operator+=(const LossCounts& o);
};
/// labels: label_points of the clustered cloud; clusters: point indices into it;
/// per_cluster[k]: what clusters[k] became (Category::Unknown: dropped). Matching as
/// score_frame's with `cfg`. `dropped_cluster`, when given, receives per truth object its
/// main cluster where the object was missed for MissCause::Dropped (else -1), so that a
/// caller can tell which of its rules dropped it.
LossCounts attribute_losses(const std::vector<DetTruth>& truth, const std::vector<int>& labels,
                            const std::vector<std::vector<int>>& clusters, const std::vector<Detection>& per_cluster,
                            const DetScoreConfig& cfg, std::vector<int>* dropped_cluster = nullptr, int min_points = 5);
}  // namespace mot3d::eval
