// Template body of match_pairs (see frame_matching.hpp).
#pragma once

#include "assignment.hpp"

#include <algorithm>

namespace mot3d::eval::detail {

namespace fm {
inline int find(std::vector<int>& p, int x) {
  while (p[x] != x) {
    p[x] = p[p[x]];
    x = p[x];
  }
  return x;
}
}  // namespace fm

template <class Weight>
void match_pairs(const std::vector<Pair>& pairs, const std::vector<int>& candidates, int num_gt,
                 int num_trk, bool max_cardinality, Weight&& weight, MatchWorkspace& ws,
                 std::vector<int>& pair_of_g) {
  if (candidates.empty()) return;
  if (candidates.size() == 1) {
    if (max_cardinality || weight(candidates[0]) > 0) pair_of_g[pairs[candidates[0]].g] = candidates[0];
    return;
  }
  // Components of the bipartite graph: nodes 0..G-1 are GT, G..G+T-1 results.
  ws.parent.resize(static_cast<std::size_t>(num_gt + num_trk));
  for (int i = 0; i < num_gt + num_trk; ++i) ws.parent[i] = i;
  for (int c : candidates) {
    const int a = fm::find(ws.parent, pairs[c].g), b = fm::find(ws.parent, num_gt + pairs[c].t);
    if (a != b) ws.parent[a] = b;
  }
  // Edges grouped by component (stable: candidates keep their (g, t) order).
  ws.edges = candidates;
  std::stable_sort(ws.edges.begin(), ws.edges.end(), [&](int x, int y) {
    return fm::find(ws.parent, pairs[x].g) < fm::find(ws.parent, pairs[y].g);
  });
  ws.row_pos.assign(static_cast<std::size_t>(num_gt), -1);
  ws.col_pos.assign(static_cast<std::size_t>(num_trk), -1);
  std::size_t begin = 0;
  while (begin < ws.edges.size()) {
    const int root = fm::find(ws.parent, pairs[ws.edges[begin]].g);
    std::size_t end = begin + 1;
    while (end < ws.edges.size() && fm::find(ws.parent, pairs[ws.edges[end]].g) == root) ++end;
    if (end - begin == 1) {
      if (max_cardinality || weight(ws.edges[begin]) > 0)
        pair_of_g[pairs[ws.edges[begin]].g] = ws.edges[begin];
      begin = end;
      continue;
    }
    ws.rows.clear();
    ws.cols.clear();
    for (std::size_t e = begin; e < end; ++e) {
      ws.rows.push_back(pairs[ws.edges[e]].g);
      ws.cols.push_back(pairs[ws.edges[e]].t);
    }
    std::sort(ws.rows.begin(), ws.rows.end());
    ws.rows.erase(std::unique(ws.rows.begin(), ws.rows.end()), ws.rows.end());
    std::sort(ws.cols.begin(), ws.cols.end());
    ws.cols.erase(std::unique(ws.cols.begin(), ws.cols.end()), ws.cols.end());
    const int nr = static_cast<int>(ws.rows.size()), nc = static_cast<int>(ws.cols.size());
    for (int i = 0; i < nr; ++i) ws.row_pos[ws.rows[i]] = i;
    for (int j = 0; j < nc; ++j) ws.col_pos[ws.cols[j]] = j;
    // Max cardinality: cost 1 - weight on edges and `missing` > min(nr, nc) + 1
    // elsewhere, so one more pair outweighs any weight difference. Otherwise -weight
    // on edges and 0 elsewhere (a zero-cost non-edge is simply no match).
    const double missing = max_cardinality ? 2.0 + std::min(nr, nc) : 0.0;
    ws.cost.assign(static_cast<std::size_t>(nr * nc), missing);
    ws.comp_of_edge.assign(static_cast<std::size_t>(nr * nc), -1);
    for (std::size_t e = begin; e < end; ++e) {
      const Pair& p = pairs[ws.edges[e]];
      const std::size_t k = static_cast<std::size_t>(ws.row_pos[p.g] * nc + ws.col_pos[p.t]);
      ws.cost[k] = max_cardinality ? 1.0 - weight(ws.edges[e]) : -weight(ws.edges[e]);
      ws.comp_of_edge[k] = ws.edges[e];
    }
    const auto col_of_row = min_cost_assignment(ws.cost, nr, nc);
    for (int i = 0; i < nr; ++i) {
      if (col_of_row[i] < 0) continue;
      const int e = ws.comp_of_edge[static_cast<std::size_t>(i * nc + col_of_row[i])];
      if (e >= 0) pair_of_g[pairs[e].g] = e;
    }
    begin = end;
  }
}

}  // namespace mot3d::eval::detail
