// LAP solvers: Hungarian against brute force on random sparse matrices, greedy order.
#include "mot3d/lap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

using namespace mot3d::lap;

namespace {

// Best by enumerating every partial injective row->col map: without a limit the most
// pairs then the lowest cost; with one, the lowest sum of (cost - limit) over pairs.
std::pair<int, double> brute_force(const SparseCost& m, double max_cost) {
  const bool optional = std::isfinite(max_cost);
  std::vector<std::vector<double>> c(static_cast<std::size_t>(m.rows),
                                     std::vector<double>(static_cast<std::size_t>(m.cols), INFINITY));
  for (const auto& e : m.entries)
    if (e.cost <= max_cost) c[static_cast<std::size_t>(e.row)][static_cast<std::size_t>(e.col)] = e.cost;
  int best_n = 0;
  double best_cost = 0;
  std::vector<char> used(static_cast<std::size_t>(m.cols), 0);
  std::function<void(int, int, double)> rec = [&](int r, int n, double cost) {
    if (r == m.rows) {
      if (optional) {
        const double objective = cost - n * max_cost, best_objective = best_cost - best_n * max_cost;
        if (objective < best_objective - 1e-12) {
          best_n = n;
          best_cost = cost;
        }
        return;
      }
      if (n > best_n || (n == best_n && cost < best_cost - 1e-12)) {
        best_n = n;
        best_cost = cost;
      }
      return;
    }
    rec(r + 1, n, cost);  // row unassigned
    for (int k = 0; k < m.cols; ++k)
      if (!used[static_cast<std::size_t>(k)] && std::isfinite(c[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)])) {
        used[static_cast<std::size_t>(k)] = 1;
        rec(r + 1, n + 1, cost + c[static_cast<std::size_t>(r)][static_cast<std::size_t>(k)]);
        used[static_cast<std::size_t>(k)] = 0;
      }
  };
  rec(0, 0, 0.0);
  return {best_n, best_cost};
}

void check_consistent(const Assignment& a, const SparseCost& m) {
  for (int r = 0; r < m.rows; ++r) {
    const int c = a.row_to_col[static_cast<std::size_t>(r)];
    if (c >= 0) {
      ASSERT_EQ(a.col_to_row[static_cast<std::size_t>(c)], r);
    }
  }
}

}  // namespace

TEST(Hungarian, MatchesBruteForceOnRandomSparseMatrices) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> cost(0.0, 10.0), u(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    SparseCost m;
    m.clear(1 + static_cast<int>(rng() % 8), 1 + static_cast<int>(rng() % 8));
    const double density = 0.2 + 0.8 * u(rng);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c)
        if (u(rng) < density) m.add(r, c, std::round(cost(rng) * 4) / 4);  // ties on purpose
    const double limit = (trial % 3 == 0) ? 6.0 : kNoLimit;
    const Assignment a = solve_hungarian(m, limit);
    check_consistent(a, m);
    const auto [n, best] = brute_force(m, limit);
    if (std::isfinite(limit)) {  // the objective is what must be optimal (ties may differ)
      ASSERT_NEAR(a.total_cost - a.size() * limit, best - n * limit, 1e-9) << "trial " << trial;
    } else {
      ASSERT_EQ(a.size(), n) << "trial " << trial;
      ASSERT_NEAR(a.total_cost, best, 1e-9) << "trial " << trial;
    }
  }
}

TEST(Hungarian, WithALimitAPairMustPayForItself) {
  // rows a, b; cols x, y: a-x 1, a-y 6, b-x 6, limit 6.5. Most pairs would be a-y + b-x
  // (12); with unassigned rows/columns costing 3.25 each, a-x alone (1 + 2 * 3.25) wins.
  SparseCost m;
  m.clear(2, 2);
  m.add(0, 0, 1);
  m.add(0, 1, 6);
  m.add(1, 0, 6);
  const Assignment limited = solve_hungarian(m, 6.5);
  EXPECT_EQ(limited.size(), 1);
  EXPECT_EQ(limited.row_to_col[0], 0);
  const Assignment most = solve_hungarian(m);
  EXPECT_EQ(most.size(), 2);
  EXPECT_DOUBLE_EQ(most.total_cost, 12.0);
}

TEST(Hungarian, PrefersGlobalOptimumOverGreedy) {
  // Greedy takes (0,0)=1 then must take (1,1)=10; optimum is (0,1)+(1,0) = 2+2.
  SparseCost m;
  m.clear(2, 2);
  m.add(0, 0, 1);
  m.add(0, 1, 2);
  m.add(1, 0, 2);
  m.add(1, 1, 10);
  EXPECT_DOUBLE_EQ(solve_hungarian(m).total_cost, 4.0);
  const Assignment g = solve_greedy(m);
  EXPECT_EQ(g.row_to_col[0], 0);
  EXPECT_EQ(g.row_to_col[1], 1);
  EXPECT_DOUBLE_EQ(g.total_cost, 11.0);
}

TEST(Greedy, RespectsThresholdAndTies) {
  SparseCost m;
  m.clear(2, 3);
  m.add(1, 0, 1.0);
  m.add(0, 0, 1.0);  // tie: lower row wins
  m.add(0, 2, 7.0);  // above threshold
  m.add(1, 1, 3.0);
  const Assignment g = solve_greedy(m, 5.0);
  EXPECT_EQ(g.row_to_col[0], 0);
  EXPECT_EQ(g.row_to_col[1], 1);
  EXPECT_EQ(g.col_to_row[2], -1);
}

TEST(Hungarian, LargeSparseMatrixIsCheap) {
  // 2000 x 2000 with ~3 entries per row: per-component solving keeps this fast.
  SparseCost m;
  m.clear(2000, 2000);
  for (int r = 0; r < 2000; ++r)
    for (int k = 0; k < 3; ++k) m.add(r, (r / 4) * 4 + (r + k) % 4, 1.0 + k);
  const Assignment a = solve_hungarian(m);
  check_consistent(a, m);
  EXPECT_EQ(a.size(), 2000);
}

TEST(Hungarian, EvaluatorStyleTiesMatchBruteForce) {
  // The evaluator's two uses: cost 1 - IoU without a limit (CLEAR MOT) and -weight with
  // limit 0 (HOTA), IoUs in quarter steps so that ties and zero weights are common.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    SparseCost m;
    m.clear(1 + static_cast<int>(rng() % 6), 1 + static_cast<int>(rng() % 6));
    const bool clear_mot = trial % 2 == 0;
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c)
        if (u(rng) < 0.6) {
          const double w = std::round(u(rng) * 4) / 4;
          m.add(r, c, clear_mot ? 1.0 - w : -w);
        }
    const double limit = clear_mot ? kNoLimit : 0.0;
    const Assignment a = solve_hungarian(m, limit);
    check_consistent(a, m);
    const auto [n, best] = brute_force(m, limit);
    if (clear_mot) {
      ASSERT_EQ(a.size(), n) << "trial " << trial;
    }
    ASSERT_NEAR(a.total_cost, best, 1e-12) << "trial " << trial;
  }
}

TEST(Hungarian, TiesDoNotDependOnEntryOrder) {
  std::mt19937 rng(5);
  Workspace ws;
  for (int trial = 0; trial < 200; ++trial) {
    SparseCost m;
    m.clear(6, 6);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        if (rng() % 2) m.add(r, c, static_cast<double>(rng() % 3));
    SparseCost shuffled = m;
    std::shuffle(shuffled.entries.begin(), shuffled.entries.end(), rng);
    for (double limit : {kNoLimit, 1.5}) {
      Assignment a, b;
      solve_hungarian(m, limit, ws, a);
      solve_hungarian(shuffled, limit, ws, b);
      ASSERT_EQ(a.row_to_col, b.row_to_col) << "trial " << trial;
    }
  }
}

TEST(Hungarian, AllEqualSquareGivesTheDiagonal) {
  SparseCost m;
  m.clear(4, 4);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.add(r, c, 0.5);
  EXPECT_EQ(solve_hungarian(m).row_to_col, (std::vector<int>{0, 1, 2, 3}));
}

TEST(Components, SplitsByUnionFindWithSortedRowsAndColumns) {
  // Two components: {r2, r0; c3, c1} through r2-c3, r0-c3, r0-c1 and {r1; c0}.
  SparseCost m;
  m.clear(3, 4);
  m.add(2, 3, 1);
  m.add(1, 0, 1);
  m.add(0, 3, 1);
  m.add(0, 1, 1);
  Components cc;
  std::vector<int> scratch;
  split_components(m, cc, scratch);
  ASSERT_EQ(cc.count(), 2);
  EXPECT_EQ(cc.entries, (std::vector<int>{0, 2, 3, 1}));
  EXPECT_EQ(cc.entry_begin, (std::vector<int>{0, 3, 4}));
  EXPECT_EQ(cc.rows, (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(cc.row_begin, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(cc.cols, (std::vector<int>{1, 3, 0}));
  EXPECT_EQ(cc.col_begin, (std::vector<int>{0, 2, 3}));
}
