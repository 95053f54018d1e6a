// The failure finder on data already in memory: one evaluated sequence (evaluator run
// with EvalOptions::record_matches) and its replayed trace. find_failures() is this
// plus reading the folders.
#pragma once

#include "mot3d/debug/failures.hpp"
#include "mot3d/debug/trace_index.hpp"
#include "mot3d/eval.hpp"

#include <vector>

namespace mot3d::debug {

/// Every IDS, FRAG, FP and miss of `result` (final pass) as events, with the stage of
/// each identity error taken from `trace` (an empty index gives Unknown). Unsorted.
/// Throws std::invalid_argument when `result` holds no per-frame matches.
std::vector<FailureEvent> analyse_sequence(const eval::SequenceData& data, const eval::SequenceResult& result,
                                           const TraceIndex& trace, double iou_threshold);

}  // namespace mot3d::debug
