// Frame-by-frame comparison of two KITTI-format result sets (two trackers, or two
// versions of one): which boxes both report, which only one reports, and where one
// keeps an identity that the other changes. No ground truth is involved.
//
// Boxes are compared per sequence, per class and per frame. A and B boxes of one class
// in one frame are matched one-to-one on 3D IoU (the evaluator's IoU and its matching
// rule: the most pairs with IoU >= threshold, and among those the largest total IoU).
//
// Identity changes (gaps allowed: "previous" is the track's last matched frame, however
// far back, as CLEAR MOT's IDS):
//  - in B: an A track matched at frame f to B track b, whose previous match was to a
//    B track other than b. A keeps its id, B changes (B split or swapped a track).
//  - in A: the same with the roles exchanged (B keeps its id, A changes).
// A swap of two tracks in one result set counts 2 changes on each side; a track that
// B breaks into two (new id, same object) counts 1 change in B and 0 in A.
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/types.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace mot3d::eval {

struct CompareOptions {
  /// A and B boxes of one frame match when their 3D IoU >= this, in (0, 1]. 0.9 by
  /// default: "the same output box" (the reproduction criterion of an implementation
  /// against the code it re-implements), not "the same object" (use 0.25-0.5 for that).
  double iou_threshold = 0.9;
  /// Boxes left without a match that overlap one-to-one with IoU >= this are reported as
  /// "moved" (the same object, another box); 0 turns it off. They still count as only A
  /// and only B. 0.25: the evaluator's usual "same object" threshold.
  double moved_iou = 0.25;
  std::vector<Category> categories = {Category::Car, Category::Pedestrian, Category::Cyclist};
  std::vector<std::string> sequences;  ///< empty: every sequence of either set
  std::size_t max_listed_frames = 20;  ///< first differing frames kept in the report
};

/// Result lines of one sequence, every class together, in file order.
struct ResultSequence {
  std::string name;                     ///< e.g. "0000"
  std::vector<io::KittiObject> objects;
  std::string source;                   ///< file (or files) read, for messages
};
struct ResultSet {
  std::string label;                    ///< the folder, for reports
  std::vector<ResultSequence> sequences;  ///< sorted by name
};

/// Reads a result folder: SSSS.txt with every class, or one `<prefix>_<Class>/SSSS.txt`
/// sub-folder per class (io::class_folder), or a single SSSS.txt file. Keeps the lines
/// whose type is one of `categories` (case-insensitive); other types (Van, DontCare...)
/// are left out. Throws io::ParseError (path:line) on malformed lines, path: message
/// when the folder does not exist or holds no result file.
ResultSet read_result_set(const std::string& path, const std::vector<Category>& categories,
                          const std::vector<std::string>& sequences = {});

struct CompareCounts {
  long frames = 0;            ///< frames with a box in A or B
  long differing_frames = 0;  ///< of those, frames with any difference below
  long boxes_a = 0, boxes_b = 0;
  long matched = 0;           ///< one-to-one pairs with IoU >= threshold
  long only_a = 0, only_b = 0;
  long moved = 0;             ///< only-A/only-B pairs with moved_iou <= IoU < threshold
  long id_changes_a = 0;      ///< B keeps an id where A changes (see the header comment)
  long id_changes_b = 0;      ///< A keeps an id where B changes
  double iou_sum = 0;         ///< over matched pairs
  double matched_fraction_a() const { return boxes_a ? double(matched) / boxes_a : 1.0; }
  double matched_fraction_b() const { return boxes_b ? double(matched) / boxes_b : 1.0; }
  double mean_iou() const { return matched ? iou_sum / matched : 0.0; }
  bool identical() const { return only_a == 0 && only_b == 0 && id_changes_a == 0 && id_changes_b == 0; }
  CompareCounts& operator+=(const CompareCounts& o);
};

/// One identity change: `kept` is the track id on the side that keeps it; its partner
/// on the other side went from `from` to `to`.
struct IdChange {
  int kept = -1, from = -1, to = -1;
};

/// An only-A box and an only-B box on the same object (moved_iou <= IoU < threshold).
struct MovedBox {
  int a = -1, b = -1;  ///< track ids
  double iou = 0;
};

/// What differs in one frame of one class.
struct FrameDifference {
  std::string sequence;
  Category category = Category::Car;
  int frame = 0;
  std::vector<int> only_a, only_b;           ///< track ids, file order
  std::vector<MovedBox> moved;               ///< pairs among only_a x only_b
  std::vector<IdChange> id_changes_a, id_changes_b;
};

struct SequenceComparison {
  std::string sequence;
  Category category = Category::Car;
  CompareCounts counts;
};

struct ClassComparison {
  Category category = Category::Car;
  CompareCounts counts;
};

struct ComparisonReport {
  std::string label_a, label_b;
  double iou_threshold = 0.9;
  double moved_iou = 0.25;
  std::vector<SequenceComparison> sequences;  ///< per class, then sequence name
  std::vector<ClassComparison> classes;       ///< in the order of CompareOptions::categories
  CompareCounts total;
  /// The first CompareOptions::max_listed_frames differing frames, by sequence, frame, class.
  std::vector<FrameDifference> differences;
  std::vector<std::string> warnings;          ///< e.g. a sequence present on one side only
};

/// Compares two result sets. A sequence missing from one set is compared as empty (a
/// warning says so). Throws io::ParseError when a track id appears twice in one frame
/// of one class, std::invalid_argument for bad options.
ComparisonReport compare_results(const ResultSet& a, const ResultSet& b, const CompareOptions& options);

/// read_result_set on both paths, then compare_results.
ComparisonReport compare_result_folders(const std::string& a, const std::string& b, const CompareOptions& options);

/// Table per sequence (optional), per class and in total, then the listed frames.
std::string format_comparison(const ComparisonReport& report, bool per_sequence = true);
/// Everything in the report as JSON text.
std::string comparison_to_json(const ComparisonReport& report);
/// comparison_to_json written atomically.
void write_comparison_json(const std::string& path, const ComparisonReport& report);

}  // namespace mot3d::eval
