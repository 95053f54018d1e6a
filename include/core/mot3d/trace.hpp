// Optional per-frame record of what the two association stages saw and decided
// (Tracker::step(..., FrameTrace*)). Filling it costs nothing when the pointer is null.
#pragma once

#include "mot3d/types.hpp"

#include <cstdint>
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

/// One gated (feasible) pair of a cost matrix, with its affinity terms.
struct TraceEntry {
  int row = 0, col = 0;
  double position = 0;  ///< position (Mahalanobis) term of the affinity, <= 0
  double size = 0;      ///< size term, <= 0
  double cost = 0;      ///< what the LAP saw
  char block = 'L';     ///< 'L' local; global blocks 'A' (merge), 'B' (terminate), 'C' (extend)
};

/// A cost matrix. Row/column labels are tracklet IDs, or -(1 + detection index) for
/// detections (global rows after the low tracklets are detections).
struct TraceMatrix {
  std::vector<std::int64_t> row_labels, col_labels;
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
