#include "lap/lap.hpp"

#include <cmath>
#include <numeric>

namespace mot3d::lap {

namespace {

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

// Shortest augmenting path Hungarian (Kuhn-Munkres with potentials) on a dense
// n x m matrix, n <= m; returns for each row its column.
std::vector<int> dense_hungarian(const std::vector<double>& a, int n, int m) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0), v(static_cast<std::size_t>(m + 1), 0);
  std::vector<int> p(static_cast<std::size_t>(m + 1), 0), way(static_cast<std::size_t>(m + 1), 0);
  auto A = [&](int i, int j) { return a[static_cast<std::size_t>((i - 1) * m + (j - 1))]; };
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(m + 1), inf);
    std::vector<char> used(static_cast<std::size_t>(m + 1), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = p[static_cast<std::size_t>(j0)];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur = A(i0, j) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(p[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> row_to_col(static_cast<std::size_t>(n), -1);
  for (int j = 1; j <= m; ++j)
    if (p[static_cast<std::size_t>(j)] > 0) row_to_col[static_cast<std::size_t>(p[static_cast<std::size_t>(j)] - 1)] = j - 1;
  return row_to_col;
}

}  // namespace

Assignment solve_hungarian(const SparseCost& m, double max_cost) {
  Assignment out;
  out.row_to_col.assign(static_cast<std::size_t>(m.rows), -1);
  out.col_to_row.assign(static_cast<std::size_t>(m.cols), -1);
  // Connected components over rows [0, rows) and columns [rows, rows + cols).
  DisjointSets sets(m.rows + m.cols);
  std::vector<const CostEntry*> feasible;
  for (const auto& e : m.entries) {
    if (!(e.cost <= max_cost) || !std::isfinite(e.cost)) continue;
    feasible.push_back(&e);
    sets.unite(e.row, m.rows + e.col);
  }
  if (feasible.empty()) return out;
  std::vector<int> comp_of(static_cast<std::size_t>(m.rows + m.cols), -1);
  std::vector<std::vector<int>> comp_rows, comp_cols;
  auto comp_index = [&](int node) {
    const int root = sets.find(node);
    int& c = comp_of[static_cast<std::size_t>(root)];
    if (c < 0) {
      c = static_cast<int>(comp_rows.size());
      comp_rows.emplace_back();
      comp_cols.emplace_back();
    }
    return c;
  };
  std::vector<int> local(static_cast<std::size_t>(m.rows + m.cols), -1);
  for (const CostEntry* e : feasible) {
    const int c = comp_index(e->row);
    if (local[static_cast<std::size_t>(e->row)] < 0) {
      local[static_cast<std::size_t>(e->row)] = static_cast<int>(comp_rows[static_cast<std::size_t>(c)].size());
      comp_rows[static_cast<std::size_t>(c)].push_back(e->row);
    }
    const int cn = m.rows + e->col;
    if (local[static_cast<std::size_t>(cn)] < 0) {
      local[static_cast<std::size_t>(cn)] = static_cast<int>(comp_cols[static_cast<std::size_t>(c)].size());
      comp_cols[static_cast<std::size_t>(c)].push_back(e->col);
    }
  }
  // Entries grouped per component.
  std::vector<std::vector<const CostEntry*>> comp_entries(comp_rows.size());
  for (const CostEntry* e : feasible) comp_entries[static_cast<std::size_t>(comp_index(e->row))].push_back(e);

  for (std::size_t c = 0; c < comp_rows.size(); ++c) {
    const int nr = static_cast<int>(comp_rows[c].size()), nc = static_cast<int>(comp_cols[c].size());
    const bool transpose = nr > nc;  // dense solver needs rows <= cols
    const int n = transpose ? nc : nr, mm = transpose ? nr : nc;
    // With a finite max_cost, leaving a row or a column unassigned costs max_cost / 2
    // each, so a pair is taken only where it lowers the total: dense cells hold
    // cost - max_cost and every row has a private zero-cost "unassigned" column. Without
    // a limit, the most pairs are taken, and among those the cheapest.
    const bool optional = std::isfinite(max_cost);
    const double shift = optional ? max_cost : 0.0;
    const int width = optional ? mm + n : mm;
    double sum = 0;
    for (const CostEntry* e : comp_entries[c]) sum += std::abs(e->cost - shift);
    // Larger than any total of real cells: minimising the total first avoids "big" cells.
    const double big = 2.0 * sum + 1.0;
    std::vector<double> dense(static_cast<std::size_t>(n * width), big);
    for (const CostEntry* e : comp_entries[c]) {
      const int r = local[static_cast<std::size_t>(e->row)];
      const int k = local[static_cast<std::size_t>(m.rows + e->col)];
      const int i = transpose ? k : r, j = transpose ? r : k;
      dense[static_cast<std::size_t>(i * width + j)] = e->cost - shift;
    }
    if (optional)
      for (int i = 0; i < n; ++i) dense[static_cast<std::size_t>(i * width + mm + i)] = 0.0;
    const std::vector<int> assign = dense_hungarian(dense, n, width);
    for (int i = 0; i < n; ++i) {
      const int j = assign[static_cast<std::size_t>(i)];
      if (j < 0 || j >= mm || dense[static_cast<std::size_t>(i * width + j)] >= big) continue;
      const int r = transpose ? comp_rows[c][static_cast<std::size_t>(j)] : comp_rows[c][static_cast<std::size_t>(i)];
      const int k = transpose ? comp_cols[c][static_cast<std::size_t>(i)] : comp_cols[c][static_cast<std::size_t>(j)];
      out.row_to_col[static_cast<std::size_t>(r)] = k;
      out.col_to_row[static_cast<std::size_t>(k)] = r;
      out.total_cost += dense[static_cast<std::size_t>(i * width + j)] + shift;
    }
  }
  return out;
}

}  // namespace mot3d::lap
