// Optional per-frame record of what the two association stages saw and decided
// (Tracker::step(..., FrameTrace*)). Filling it costs nothing when the pointer is null.
#pragma once

#include "mot3d/types.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mot3d {

/// A tracklet as it entered this frame's association (after prediction to t).
struct TraceTracklet {
  std::int64_t id = 0;
  Category category = Category::Unknown;
  bool high = false;
  double confidence = 0;
  Box3D predicted_box;          ///< tracking frame (world frame when poses are given)
  Eigen::VectorXd state;        ///< predicted filter state
  Eigen::MatrixXd covariance;   ///< predicted covariance
};

/// Which block of a cost matrix an entry lies in. The local matrix is one block; the
/// global matrix (rows: low tracklets, then left-over detections; columns: high
/// tracklets, then low tracklets) has three: Merge (low x high, the paper's A),
/// Terminate (a low tracklet's own column, B) and Extend (detection x low tracklet, C).
enum class TraceBlock : std::uint8_t { Local, Merge, Terminate, Extend };

/// One gated (feasible) pair of a cost matrix, with its affinity terms.
struct TraceEntry {
  int row = 0, col = 0;
  double position = 0;  ///< position term of the affinity, <= 0: -d^2/2 (Mahalanobis), or for a
                        ///< tracklet-detection pair with ClassConfig::position_affinity giou
                        ///< position_giou_scale * (GIoU - 1); Mahalanobis in every preset
  double size = 0;      ///< size term, <= 0
  double cost = 0;      ///< what the LAP saw: -(position + size + overlap), where the overlap
                        ///< term (ClassConfig::giou_weight) is 0 in every preset
  TraceBlock block = TraceBlock::Local;
};

/// A row or column of a traced cost matrix: a tracklet, or one of the frame's detections.
struct TraceLabel {
  enum class Kind : std::uint8_t { Tracklet, Detection };
  Kind kind = Kind::Tracklet;
  std::int64_t value = 0;  ///< the tracklet's ID, or the index into the frame's detections

  static TraceLabel tracklet(std::int64_t id) { return {Kind::Tracklet, id}; }
  static TraceLabel detection(std::int64_t index) { return {Kind::Detection, index}; }
  bool is_tracklet() const { return kind == Kind::Tracklet; }
  bool is_detection() const { return kind == Kind::Detection; }
  friend bool operator==(const TraceLabel& a, const TraceLabel& b) { return a.kind == b.kind && a.value == b.value; }
  friend bool operator!=(const TraceLabel& a, const TraceLabel& b) { return !(a == b); }
  friend bool operator<(const TraceLabel& a, const TraceLabel& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.value < b.value;
  }
};

/// "t12" (tracklet 12) or "d3" (detection 3): the spelling of trace files and drawings.
std::string to_string(const TraceLabel& label);
/// Inverse of to_string; nullopt for anything else (negative numbers included).
std::optional<TraceLabel> trace_label_from_string(const std::string& s);

/// A cost matrix with its row and column labels.
struct TraceMatrix {
  std::vector<TraceLabel> row_labels, col_labels;
  std::vector<TraceEntry> entries;
  std::vector<std::pair<int, int>> assignment;  ///< (row, col) chosen
  int gated_out = 0;                            ///< pairs rejected by the gate (not in entries)
};

enum class TraceEvent : std::uint8_t { LocalMatch, Extend, Merge, Terminate, Birth, Missed };
const char* to_string(TraceEvent e);

struct TraceDecision {
  TraceEvent event = TraceEvent::Missed;
  Category category = Category::Unknown;
  std::int64_t track_id = 0;   ///< the surviving ID (merge: the older ID kept)
  std::int64_t other_id = -1;  ///< merge: the ID that disappeared
  int detection = -1;          ///< index into this frame's detections
  double position = 0, size = 0;  ///< affinity terms of the chosen pair (0 if none)
};

struct CategoryTrace {
  Category category = Category::Unknown;
  TraceMatrix local;   ///< rows: high tracklets, cols: detections of this class
  TraceMatrix global;  ///< rows: low tracklets + left-over detections; cols: high + low tracklets
};

struct FrameTrace {
  std::int64_t frame = 0;
  double time = 0;
  std::vector<TraceTracklet> tracklets;  ///< every tracklet before association
  std::vector<CategoryTrace> categories;
  std::vector<TraceDecision> decisions;
  void clear() { *this = FrameTrace{}; }
};

}  // namespace mot3d
