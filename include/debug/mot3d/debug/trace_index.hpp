// The association trace replayed: which tracklets exist after each frame's decisions,
// which detection each one holds, and how each ID ends (terminated, merged, dropped).
// Used by the failure finder and to check that a trace reproduces the tracker's output.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/trace.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mot3d::debug {

/// One tracklet after a frame's decisions.
struct TrackAfter {
  Category category = Category::Unknown;
  int detection = -1;             ///< index into the frame's detections, -1 if not associated
  /// How it got `detection`: LocalMatch, Extend, Merge, Birth; Missed when it got none
  /// (high tracklets are Missed in the trace, low ones have no decision: also Missed here).
  TraceEvent how = TraceEvent::Missed;
  std::int64_t merged_with = -1;  ///< Merge: the ID that disappeared into this one
};

/// One frame of the trace, replayed.
struct FrameState {
  std::int64_t frame = 0;
  std::map<std::int64_t, bool> before;        ///< ID -> high, as the frame's association saw them
  std::map<std::int64_t, TrackAfter> after;   ///< live tracklets after the frame
  std::vector<std::int64_t> born, terminated;
  std::vector<std::pair<std::int64_t, std::int64_t>> merges;  ///< (surviving ID, disappeared ID)
  /// Alive after the decisions but absent from the next frame's trace: dropped by the
  /// tracker's max-missed cap (no decision is recorded for that).
  std::vector<std::int64_t> dropped;
};

/// How an ID's life ended.
struct TrackEnd {
  enum Kind { Alive, Terminated, Merged, Dropped } kind = Alive;
  std::int64_t frame = -1;   ///< frame of the end
  std::int64_t into = -1;    ///< Merged: the surviving ID
};

class TraceIndex {
 public:
  TraceIndex() = default;
  /// Frames must be in increasing frame order (as `mot3d track --trace` writes them).
  explicit TraceIndex(const std::vector<FrameTrace>& frames);

  bool empty() const { return frames_.empty(); }
  /// nullptr when the frame is not in the trace.
  const FrameState* at(std::int64_t frame) const;
  /// Birth frame of an ID; nullopt if born before the trace starts or unknown.
  std::optional<std::int64_t> birth(std::int64_t id) const;
  /// How the ID ended at or before `frame` (Alive if it still lives after `frame`).
  TrackEnd end(std::int64_t id, std::int64_t frame) const;
  /// Latest frame <= `frame` in which the ID held a detection; nullopt if none.
  std::optional<std::int64_t> last_associated(std::int64_t id, std::int64_t frame) const;
  /// The frames of merges whose surviving ID is `id`, in (from, to].
  std::vector<std::pair<std::int64_t, std::int64_t>> merges_into(std::int64_t id, std::int64_t from,
                                                                 std::int64_t to) const;  // (frame, other)
  const std::map<std::int64_t, FrameState>& frames() const { return frames_; }

 private:
  std::map<std::int64_t, FrameState> frames_;
  std::map<std::int64_t, std::int64_t> birth_;
  std::map<std::int64_t, TrackEnd> end_;
};

/// A (frame, track ID) the tracker reported, rebuilt from the trace.
struct ReportedTrack {
  std::int64_t frame = 0;
  std::int64_t id = 0;
  Category category = Category::Unknown;
  int detection = -1;
  bool operator<(const ReportedTrack& o) const { return frame != o.frame ? frame < o.frame : id < o.id; }
};

/// What the output policy reports, from the trace alone: tracklets holding a detection
/// after the frame (only_associated), less those born in it (skip_newborn). Throws
/// std::invalid_argument for policies the trace cannot decide (only_high, a minimum
/// report confidence: the trace keeps confidences before association only).
std::vector<ReportedTrack> reported_from_trace(const TraceIndex& trace, const OutputPolicy& policy = {});

/// Differences between the rebuilt reports and a result file's (frame, track ID) pairs
/// of the given categories (Unknown: all).
struct TraceCheck {
  std::vector<std::pair<int, int>> missing_in_results;  ///< rebuilt from the trace, not in the results
  std::vector<std::pair<int, int>> missing_in_trace;    ///< in the results, not rebuilt
  long compared = 0;                                    ///< result boxes compared
  bool ok() const { return missing_in_results.empty() && missing_in_trace.empty(); }
  std::string summary(const std::string& sequence) const;
};
TraceCheck check_results_against_trace(const TraceIndex& trace, const std::vector<io::KittiObject>& results,
                                       Category category = Category::Unknown, const OutputPolicy& policy = {});

}  // namespace mot3d::debug
