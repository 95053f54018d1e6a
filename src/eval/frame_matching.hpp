// Optimal per-frame matching on the sparse IoU pairs, split into connected components.
#pragma once

#include "prepared.hpp"

#include <vector>

namespace mot3d::eval::detail {

/// Reusable buffers, so that thousands of frames x 41 passes allocate nothing.
struct MatchWorkspace {
  std::vector<int> parent, edges, comp_of_edge, rows, cols, row_pos, col_pos;
  std::vector<double> cost;
};

/// Selects among `candidates` (indices into pairs) a set of disjoint pairs: with
/// max_cardinality, the most pairs and among those the largest total weight (CLEAR MOT,
/// like the reference's gated Munkres); without, the largest total weight (HOTA, like
/// TrackEval's linear_sum_assignment). pair_of_g[g] receives the chosen pair index per
/// GT box; it must be sized and filled with -1. weight(i) must lie in [0, 1].
template <class Weight>
void match_pairs(const std::vector<Pair>& pairs, const std::vector<int>& candidates, int num_gt,
                 int num_trk, bool max_cardinality, Weight&& weight, MatchWorkspace& ws,
                 std::vector<int>& pair_of_g);

}  // namespace mot3d::eval::detail

#include "frame_matching_impl.hpp"
