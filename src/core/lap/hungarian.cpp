#include "mot3d/lap.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::lap {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Shortest augmenting path Hungarian (Kuhn-Munkres with potentials) on the dense n x m
// matrix cell(i, j), n <= m. Leaves in ws.p[j] (j = 1..m) the 1-based row of column j, or 0.
template <class Cell>
void dense_hungarian(int n, int m, Cell&& cell, Workspace& ws) {
  const double inf = std::numeric_limits<double>::infinity();
  ws.u.assign(at(n + 1), 0.0);
  ws.v.assign(at(m + 1), 0.0);
  ws.minv.resize(at(m + 1));
  ws.used.resize(at(m + 1));
  ws.p.assign(at(m + 1), 0);
  ws.way.assign(at(m + 1), 0);
  for (int i = 1; i <= n; ++i) {
    ws.p[0] = i;
    int j0 = 0;
    std::fill(ws.minv.begin(), ws.minv.end(), inf);
    std::fill(ws.used.begin(), ws.used.end(), 0);
    do {
      ws.used[at(j0)] = 1;
      const int i0 = ws.p[at(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (ws.used[at(j)]) continue;
        const double cur = cell(i0 - 1, j - 1) - ws.u[at(i0)] - ws.v[at(j)];
        if (cur < ws.minv[at(j)]) {
          ws.minv[at(j)] = cur;
          ws.way[at(j)] = j0;
        }
        if (ws.minv[at(j)] < delta) {
          delta = ws.minv[at(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (ws.used[at(j)]) {
          ws.u[at(ws.p[at(j)])] += delta;
          ws.v[at(j)] -= delta;
        } else {
          ws.minv[at(j)] -= delta;
        }
      }
      j0 = j1;
    } while (ws.p[at(j0)] != 0);
    do {
      const int j1 = ws.way[at(j0)];
      ws.p[at(j0)] = ws.p[at(j1)];
      j0 = j1;
    } while (j0);
  }
}

void take(const CostEntry& e, Assignment& out) {
  out.row_to_col[at(e.row)] = e.col;
  out.col_to_row[at(e.col)] = e.row;
  out.total_cost += e.cost;
}

}  // namespace

void solve_hungarian(const SparseCost& m, double max_cost, Workspace& ws, Assignment& out) {
  out.row_to_col.assign(at(m.rows), -1);
  out.col_to_row.assign(at(m.cols), -1);
  out.total_cost = 0;
  ws.feasible.clear(m.rows, m.cols);
  for (const CostEntry& e : m.entries)
    if (e.cost <= max_cost && std::isfinite(e.cost)) ws.feasible.entries.push_back(e);
  const std::vector<CostEntry>& edges = ws.feasible.entries;
  if (edges.empty()) return;
  split_components(ws.feasible, ws.components, ws.scratch);
  const Components& cc = ws.components;
  const bool optional = std::isfinite(max_cost);
  // Position of each row / column inside its component (rows first, then columns).
  ws.local.resize(at(m.rows + m.cols));
  for (int k = 0; k < cc.count(); ++k) {
    for (int i = cc.row_begin[at(k)]; i < cc.row_begin[at(k + 1)]; ++i)
      ws.local[at(cc.rows[at(i)])] = i - cc.row_begin[at(k)];
    for (int j = cc.col_begin[at(k)]; j < cc.col_begin[at(k + 1)]; ++j)
      ws.local[at(m.rows + cc.cols[at(j)])] = j - cc.col_begin[at(k)];
  }
  for (int k = 0; k < cc.count(); ++k) {
    const int e0 = cc.entry_begin[at(k)], e1 = cc.entry_begin[at(k + 1)];
    if (e1 - e0 == 1) {  // a lone pair: always taken for the most pairs, else if it pays
      const CostEntry& e = edges[at(cc.entries[at(e0)])];
      if (!optional || e.cost - max_cost < 0) take(e, out);
      continue;
    }
    const int nr = cc.row_begin[at(k + 1)] - cc.row_begin[at(k)];
    const int nc = cc.col_begin[at(k + 1)] - cc.col_begin[at(k)];
    const int n = std::min(nr, nc);
    // Cells without an entry: "unassigned" (0) with a limit, entries shifted by -max_cost
    // so that only a pair that pays for itself is negative; without one, a cost above
    // any difference one pair more can make, so the most pairs are taken.
    double missing = 0.0;
    if (!optional) {
      double lo = 0.0, hi = 0.0;
      for (int i = e0; i < e1; ++i) {
        lo = std::min(lo, edges[at(cc.entries[at(i)])].cost);
        hi = std::max(hi, edges[at(cc.entries[at(i)])].cost);
      }
      missing = 2.0 + n * std::max(1.0, hi - lo);
    }
    ws.dense.assign(at(nr * nc), missing);
    ws.cell_entry.assign(at(nr * nc), -1);
    for (int i = e0; i < e1; ++i) {
      const int id = cc.entries[at(i)];
      const CostEntry& e = edges[at(id)];
      const std::size_t cell = at(ws.local[at(e.row)] * nc + ws.local[at(m.rows + e.col)]);
      ws.dense[cell] = optional ? e.cost - max_cost : e.cost;
      ws.cell_entry[cell] = id;
    }
    // The dense solver needs rows <= columns: a tall component is solved transposed.
    const bool tall = nr > nc;
    const double* a = ws.dense.data();
    if (tall) dense_hungarian(nc, nr, [&](int i, int j) { return a[j * nc + i]; }, ws);
    else dense_hungarian(nr, nc, [&](int i, int j) { return a[i * nc + j]; }, ws);
    const int width = tall ? nr : nc;
    for (int j = 1; j <= width; ++j) {
      if (ws.p[at(j)] == 0) continue;
      const int r = tall ? j - 1 : ws.p[at(j)] - 1, c = tall ? ws.p[at(j)] - 1 : j - 1;
      const int id = ws.cell_entry[at(r * nc + c)];
      if (id >= 0) take(edges[at(id)], out);
    }
  }
}

Assignment solve_hungarian(const SparseCost& m, double max_cost) {
  Workspace ws;
  Assignment out;
  solve_hungarian(m, max_cost, ws, out);
  return out;
}

}  // namespace mot3d::lap
