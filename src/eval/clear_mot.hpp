// One pass of the reference evaluator over all sequences at one track-score threshold.
#pragma once

#include "prepared.hpp"

#include <vector>

namespace mot3d::eval::detail {

struct PassResult {
  ClearMot total;
  std::vector<ClearMot> per_sequence;
  std::vector<double> matched_scores;  ///< track score of every matched pair (pass 0 uses them)
};

/// Runs one pass: re-averages track scores (mutating the tracks, as the reference
/// does), removes tracks below `threshold`, matches every frame, sets the sticky valid
/// flags, and counts. `first` marks pass 0 (its matched scores are collected);
/// hota_set >= 0 fills TrkBox::hota_excluded[hota_set] from this pass's matching. With
/// `record`, per-frame matches are written to (*record)[sequence].
PassResult run_pass(std::vector<PreparedSequence>& seqs, double threshold, double recall_point,
                    const EvalOptions& options, bool first, int hota_set,
                    std::vector<std::vector<FrameMatches>>* record);

/// The reference's recall-point selection from pass 0's matched scores and TP + FN:
/// pairs (threshold, recall point), the one at recall 0 dropped.
std::vector<std::pair<double, double>> recall_thresholds(std::vector<double> scores, long num_gt);

}  // namespace mot3d::eval::detail
