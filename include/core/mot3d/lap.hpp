// Linear assignment on sparse cost matrices, shared by the tracker's two association
// stages and the evaluator's per-frame matching. Entries absent from the list are
// infeasible (infinite cost); entries with cost > max_cost or a non-finite cost are ignored.
#pragma once

#include "mot3d/config.hpp"

#include <limits>
#include <vector>

namespace mot3d::lap {

struct CostEntry {
  int row = 0, col = 0;
  double cost = 0;
};

struct SparseCost {
  int rows = 0, cols = 0;
  std::vector<CostEntry> entries;  ///< at most one entry per (row, col)
  void clear(int r, int c) {
    rows = r;
    cols = c;
    entries.clear();
  }
  void add(int r, int c, double cost) { entries.push_back({r, c, cost}); }
};

struct Assignment {
  std::vector<int> row_to_col;  ///< -1: unassigned
  std::vector<int> col_to_row;  ///< -1: unassigned
  double total_cost = 0;        ///< sum of the assigned entries' costs
  int size() const;
};

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// Connected components of the bipartite graph whose edges are a matrix's entries (row
/// nodes and column nodes), found with a union-find. Component k owns
/// entries[entry_begin[k] .. entry_begin[k+1]) (indices into the input, in input order),
/// rows[row_begin[k] .. row_begin[k+1]) and cols[col_begin[k] .. col_begin[k+1]), both
/// ascending. Components are numbered in the order of their first entry.
struct Components {
  std::vector<int> entries, entry_begin, rows, row_begin, cols, col_begin;
  int count() const { return entry_begin.empty() ? 0 : static_cast<int>(entry_begin.size()) - 1; }
};
/// `scratch` is reused between calls (union-find parents and counters).
void split_components(const SparseCost& m, Components& out, std::vector<int>& scratch);

/// Buffers of the Hungarian solver, reusable across calls so that a caller solving
/// thousands of small problems allocates nothing after the first.
struct Workspace {
  SparseCost feasible;
  Components components;
  std::vector<int> scratch, local, cell_entry, p, way;
  std::vector<double> dense, u, v, minv;
  std::vector<char> used;
};

/// Optimal assignment, solved per connected component (a mostly infeasible matrix is cheap).
/// - finite max_cost: minimum of (sum of assigned costs) + max_cost/2 for every unassigned
///   row and column, i.e. a pair is kept only where it pays for itself. A pair whose cost
///   is exactly max_cost changes nothing; it is dropped when alone in its component.
/// - kNoLimit: among the assignments with the most pairs, the cheapest.
/// Ties are broken deterministically, independently of the entries' order: the dense
/// shortest-augmenting-path solver (Kuhn-Munkres with potentials) runs on each component
/// with its rows and columns in ascending order (transposed when it has more rows than
/// columns); cells without an entry cost 0 with a limit (cost - max_cost on entries) and,
/// without, 2 + min(rows, cols) * max(1, span of the costs), so that one more pair always
/// outweighs any cost difference. The evaluator relies on exactly this order.
void solve_hungarian(const SparseCost& m, double max_cost, Workspace& ws, Assignment& out);
Assignment solve_hungarian(const SparseCost& m, double max_cost = kNoLimit);
/// Smallest cost first (ties: lower row, then lower column).
Assignment solve_greedy(const SparseCost& m, double max_cost = kNoLimit);
Assignment solve(LapSolverKind kind, const SparseCost& m, double max_cost = kNoLimit);

}  // namespace mot3d::lap
