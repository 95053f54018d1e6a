#include "assignment.hpp"

#include <algorithm>
#include <limits>

namespace mot3d::eval::detail {

namespace {

// Square-or-wide case (n <= m): the classic O(n^2 m) potentials formulation, 1-based.
std::vector<int> solve_wide(const std::vector<double>& a, int n, int m, bool transposed, int stride) {
  const double inf = std::numeric_limits<double>::infinity();
  auto at = [&](int i, int j) {  // i in 1..n, j in 1..m
    return transposed ? a[static_cast<std::size_t>((j - 1) * stride + (i - 1))]
                      : a[static_cast<std::size_t>((i - 1) * stride + (j - 1))];
  };
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  std::vector<char> used(m + 1);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = at(i0, j) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> row_of_col(m, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j]) row_of_col[j - 1] = p[j] - 1;
  return row_of_col;
}

}  // namespace

std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols) {
  std::vector<int> col_of_row(static_cast<std::size_t>(rows), -1);
  if (rows == 0 || cols == 0) return col_of_row;
  if (rows <= cols) {
    const auto row_of_col = solve_wide(cost, rows, cols, false, cols);
    for (int j = 0; j < cols; ++j)
      if (row_of_col[j] >= 0) col_of_row[row_of_col[j]] = j;
  } else {
    // Solve the transpose (columns as rows); the result maps rows to columns directly.
    const auto col_of_rowT = solve_wide(cost, cols, rows, true, cols);
    for (int r = 0; r < rows; ++r) col_of_row[r] = col_of_rowT[r];
  }
  return col_of_row;
}

}  // namespace mot3d::eval::detail
