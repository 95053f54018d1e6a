// Association events drawn on rendered frames (`mot3d render --trace FILE [--gt DIR]`):
// ID switches and fragments highlighted on the boxes involved, misses and false positives
// in their own styles, merges (re-identification) as a link between the old and the new
// tracklet, and optionally terminations and births. Pure C++ (no VTK): the marks are
// extra layers and labels appended to a FrameDrawing.
#pragma once

#include "mot3d/failure_kind.hpp"
#include "mot3d/io/trace_io.hpp"
#include "mot3d/scene/draw_list.hpp"
#include "mot3d/scene/scene.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace mot3d::viewer {

enum class MarkKind { IdSwitch, Fragmentation, FalsePositive, Miss, Merge, Termination, Birth };
/// The failure kinds' names (mot3d/failure_kind.hpp), then merge, termination, birth.
const NameTable<MarkKind>& mark_kind_names();
/// Label drawn on images: display_name of the table's name ("id switch").
std::string mark_name(MarkKind k);

struct EventMark {
  MarkKind kind = MarkKind::Merge;
  /// Tracker IDs involved. Merge: {old (lost, low) tracklet, new (high) tracklet}.
  std::vector<std::int64_t> track_ids;
  std::int64_t gt_id = -1;      ///< Miss (and identity errors): the ground-truth object
  /// Boxes from the trace (scene frame: the trace's tracking frame), used where the frame's
  /// own tracks lack the ID (a merged-away or terminated tracklet). Same order as track_ids.
  std::vector<std::optional<Box3D>> trace_boxes;
  std::string text;             ///< label drawn next to the mark
};

/// frame -> marks of that frame.
using EventMarks = std::map<std::int64_t, std::vector<EventMark>>;

/// Merges (always) and, with `lifecycle`, terminations and births, of one sequence's trace.
EventMarks marks_from_trace(const std::vector<io::TracedFrame>& trace, const std::string& sequence,
                            bool lifecycle);
/// A failure found against the ground truth (debug::FailureEvent as plain data: the viewer
/// draws failures, it does not find them).
struct FailureMark {
  std::string sequence;
  std::int64_t frame = 0;
  FailureKind kind = FailureKind::Miss;
  std::vector<std::int64_t> track_ids;  ///< tracker IDs involved (e.g. previous, current)
  std::int64_t gt_id = -1;              ///< ground-truth ID; -1 for a false positive
};

/// Adds the failures that belong to `sequence` (all of them if it is empty).
void add_failure_marks(EventMarks& marks, const std::vector<FailureMark>& failures, const std::string& sequence);

/// Frames to show for "only failures": every frame with a mark of the given kinds, with
/// `context` frames before and after each, clipped to [first, last].
std::set<std::int64_t> frames_with_context(const EventMarks& marks, const std::set<MarkKind>& kinds, int context,
                                           std::int64_t first, std::int64_t last);

struct EventStyle {
  float line_width_px = 4.0f;
  double halo_m = 0.6;          ///< highlight outline this much outside the box footprint
  int font_px = 13;
  Rgb id_switch{255, 40, 40};
  Rgb fragmentation{255, 0, 210};
  Rgb false_positive{255, 215, 0};
  Rgb miss{0, 220, 255};
  Rgb merge{60, 255, 120};
  Rgb termination{190, 190, 190};
  Rgb birth{235, 235, 235};
};

Rgb mark_color(MarkKind k, const EventStyle& s);

/// Appends the marks' layers and labels to `d` (then scales them like build_frame does).
/// Boxes are looked up by ID in in.tracks (or, for a miss, in.ground_truth), else taken
/// from the mark's trace boxes; a mark whose boxes are all unknown is skipped. Returns the
/// number of marks drawn.
int draw_event_marks(FrameDrawing& d, const FrameInput& in, const std::vector<EventMark>& marks,
                     double ground_z, const EventStyle& style = {});

}  // namespace mot3d::viewer
