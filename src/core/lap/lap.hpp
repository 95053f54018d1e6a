// Linear assignment on sparse cost matrices: entries absent from the list are
// infeasible (infinite cost). Both solvers ignore entries with cost > max_cost.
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
  double total_cost = 0;
  int size() const;
};

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// Optimal. With a finite max_cost: minimum of (sum of assigned costs) + max_cost/2 for
/// every unassigned row and column, i.e. a pair is kept only where it pays for itself.
/// Without a limit: among assignments of maximum cardinality, the cheapest. Solved per
/// connected component of the feasibility graph, so a mostly infeasible matrix is cheap.
Assignment solve_hungarian(const SparseCost& m, double max_cost = kNoLimit);
/// Smallest cost first (ties: lower row, then lower column).
Assignment solve_greedy(const SparseCost& m, double max_cost = kNoLimit);
Assignment solve(LapSolverKind kind, const SparseCost& m, double max_cost = kNoLimit);

}  // namespace mot3d::lap
