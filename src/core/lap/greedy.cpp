#include "mot3d/lap.hpp"

#include <algorithm>

namespace mot3d::lap {

int Assignment::size() const {
  return static_cast<int>(std::count_if(row_to_col.begin(), row_to_col.end(), [](int c) { return c >= 0; }));
}

Assignment solve_greedy(const SparseCost& m, double max_cost) {
  Assignment a;
  a.row_to_col.assign(static_cast<std::size_t>(m.rows), -1);
  a.col_to_row.assign(static_cast<std::size_t>(m.cols), -1);
  std::vector<const CostEntry*> order;
  order.reserve(m.entries.size());
  for (const auto& e : m.entries)
    if (e.cost <= max_cost) order.push_back(&e);
  std::sort(order.begin(), order.end(), [](const CostEntry* x, const CostEntry* y) {
    if (x->cost != y->cost) return x->cost < y->cost;
    if (x->row != y->row) return x->row < y->row;
    return x->col < y->col;
  });
  for (const CostEntry* e : order) {
    auto& rc = a.row_to_col[static_cast<std::size_t>(e->row)];
    auto& cr = a.col_to_row[static_cast<std::size_t>(e->col)];
    if (rc >= 0 || cr >= 0) continue;
    rc = e->col;
    cr = e->row;
    a.total_cost += e->cost;
  }
  return a;
}

Assignment solve(LapSolverKind kind, const SparseCost& m, double max_cost) {
  return kind == LapSolverKind::Hungarian ? solve_hungarian(m, max_cost) : solve_greedy(m, max_cost);
}

}  // namespace mot3d::lap
