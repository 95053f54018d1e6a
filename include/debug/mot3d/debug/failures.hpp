// Failure finding: the evaluator's per-frame matching (mot3d/eval.hpp, record_matches)
// classifies events per frame, and the association trace (mot3d/io/trace_io.hpp) says
// which stage of the tracker caused each identity error. Library: mot3d_debug (src/debug).
#pragma once

#include "mot3d/failure_kind.hpp"
#include "mot3d/names.hpp"
#include "mot3d/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mot3d::debug {

using mot3d::FailureKind;  // mot3d/failure_kind.hpp, shared with the viewer
using mot3d::failure_kind_names;
/// Which association decision caused an identity error (IdSwitch / Fragmentation).
enum class FailureStage {
  LocalWrongMatch,    ///< the local stage matched a track to another object's detection
  GlobalWrongMerge,   ///< the global stage merged two tracklets of different objects
  GlobalWrongExtend,  ///< the global stage extended a low tracklet with another object's detection
  TerminationBirth,   ///< the track was terminated and a new one was born on the same object
  Unknown,            ///< no trace, or the trace does not explain it
  None,               ///< not an identity error (FalsePositive, Miss)
  // Added after the first four: causes of IDS/FRAG counts that are not a wrong decision.
  Gap,                ///< FRAG with the same ID: the track resumed after unmatched frames
  LateMerge,          ///< a correct merge restored an older ID after the newer one was reported
};
const char* to_string(FailureKind k);
const char* to_string(FailureStage s);

struct FailureEvent {
  std::string sequence;
  int frame = 0;
  FailureKind kind = FailureKind::Miss;
  FailureStage stage = FailureStage::None;
  int gt_id = -1;                        ///< KITTI GT track id; -1 for a false positive
  std::vector<std::int64_t> track_ids;   ///< tracker IDs involved (e.g. previous, current)
  double severity = 0;                   ///< larger first; documented in the README
  std::string explanation;               ///< one line for people
  /// IdSwitch/Fragmentation: frames the object keeps the new ID from this frame on;
  /// FalsePositive: length of the track's run of FP frames; Miss: length of the run of
  /// missed frames of the object. Drives the severity.
  int run = 1;
  bool also_fragmentation = false;       ///< IdSwitch: the evaluator counts a FRAG here too
  int decision_frame = -1;               ///< frame of the decision blamed (-1: none / unknown)
};

struct InspectRequest {
  /// A SSSS.trace.jsonl file or a folder of them; empty: failures from the results and the
  /// ground truth alone (every identity error's stage is then Unknown).
  std::string trace;
  std::string gt_dir, results_dir;     ///< KITTI label_02 and result folders
  Category category = Category::Car;
  double iou = 0.25;
  std::vector<std::string> sequences;  ///< empty: those of the trace
};

struct FailureReport {
  std::vector<FailureEvent> events;    ///< sorted by severity, then sequence, frame
  Category category = Category::Car;
  double iou = 0.25;
  double score_threshold = -10000;     ///< the evaluator's best-MOTA track-score threshold
  std::vector<std::string> sequences;
  /// Totals; equal to the evaluator's IDS, FRAG, FP and FN of the final pass.
  long id_switches = 0, fragmentations = 0, false_positives = 0, misses = 0;
  std::vector<std::string> warnings;   ///< e.g. results that the trace does not reproduce
};

/// severity = weight(kind) + min(run, 100) / 100, weight IdSwitch 3, Fragmentation 2,
/// FalsePositive and Miss 1 (README: "Severity").
double severity_of(FailureKind kind, int run);
/// Sorts by severity (descending), then sequence, frame, GT id, kind.
void sort_events(std::vector<FailureEvent>& events);

/// Throws mot3d::io::ParseError / std::runtime_error on bad input.
FailureReport find_failures(const InspectRequest& request);
/// A table, at most `max_rows` rows (0: all).
std::string format_failures(const FailureReport& report, std::size_t max_rows = 0);
std::string failures_to_json(const FailureReport& report);
/// failures_to_json written atomically (temporary file, then rename).
void write_failures_json(const std::string& path, const FailureReport& report);

}  // namespace mot3d::debug
