// The work of a cross-validation: each (candidate, sequence) item's KITTI result text, tracked
// in memory (tracker candidates) or read from the candidate's folder (result-folder candidates).
#pragma once

#include "mot3d/eval/crossval_parts.hpp"
#include "mot3d/shard.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mot3d::pipeline {

/// The result text of every item of `run` that `shard` owns, by item index (ascending), on
/// `jobs` threads (0: hardware threads). A tracker candidate's configuration is read from its
/// YAML text and resolved for run.frame_rate, as `mot3d track` does; every class is tracked.
/// The text is what `mot3d track` writes to SSSS.txt; a result folder without the sequence's
/// file gives an empty text (an empty sequence, as `mot3d eval` counts it).
std::vector<std::pair<std::size_t, std::string>> run_crossval_items(const eval::CrossvalRun& run, const Shard& shard,
                                                                    int jobs);

}  // namespace mot3d::pipeline
