// Optimal per-frame matching on the sparse IoU pairs, with the shared LAP solver.
#pragma once

#include "prepared.hpp"

#include "mot3d/lap.hpp"

#include <vector>

namespace mot3d::eval::detail {

/// Reusable buffers, so that thousands of frames x 41 passes allocate nothing.
struct MatchWorkspace {
  lap::SparseCost cost;
  lap::Workspace lap;
  lap::Assignment assignment;
};

/// Selects among `candidates` (indices into pairs) a set of disjoint pairs: with
/// max_cardinality, the most pairs and among those the largest total weight (CLEAR MOT,
/// like the reference's gated Munkres: cost 1 - weight, no limit); without, the largest
/// total weight (HOTA, like TrackEval's linear_sum_assignment: cost -weight, limit 0).
/// pair_of_g[g] receives the chosen pair index per GT box; it must be sized and filled
/// with -1. weight(i) must lie in [0, 1].
template <class Weight>
void match_pairs(const std::vector<Pair>& pairs, const std::vector<int>& candidates, int num_gt,
                 int num_trk, bool max_cardinality, Weight&& weight, MatchWorkspace& ws,
                 std::vector<int>& pair_of_g) {
  if (candidates.empty()) return;
  ws.cost.clear(num_gt, num_trk);
  for (int c : candidates) {
    const Pair& p = pairs[static_cast<std::size_t>(c)];
    ws.cost.add(p.g, p.t, max_cardinality ? 1.0 - weight(c) : -weight(c));
  }
  lap::solve_hungarian(ws.cost, max_cardinality ? lap::kNoLimit : 0.0, ws.lap, ws.assignment);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const lap::CostEntry& e = ws.cost.entries[i];
    if (ws.assignment.row_to_col[static_cast<std::size_t>(e.row)] == e.col)
      pair_of_g[static_cast<std::size_t>(e.row)] = candidates[i];
  }
}

}  // namespace mot3d::eval::detail
