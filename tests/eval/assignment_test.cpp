// The Hungarian solver against brute force over all assignments.
#include "eval/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using mot3d::eval::detail::min_cost_assignment;

namespace {

// Minimum total cost over all injective maps of the smaller side (independent oracle).
double brute_force(const std::vector<double>& c, int rows, int cols) {
  const int k = std::min(rows, cols);
  std::vector<int> idx(static_cast<std::size_t>(std::max(rows, cols)));
  std::iota(idx.begin(), idx.end(), 0);
  double best = 1e300;
  do {
    double s = 0;
    for (int i = 0; i < k; ++i) s += rows <= cols ? c[i * cols + idx[i]] : c[idx[i] * cols + i];
    best = std::min(best, s);
  } while (std::next_permutation(idx.begin(), idx.end()));
  return best;
}

}  // namespace

TEST(Assignment, MatchesBruteForceOnRandomRectangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + trial % 5, cols = 1 + (trial / 5) % 5;
    std::vector<double> c(static_cast<std::size_t>(rows * cols));
    for (auto& v : c) v = (trial % 3 == 0 && u(rng) < 0.5) ? 7.0 : u(rng);  // some "gated out" entries
    const auto a = min_cost_assignment(c, rows, cols);
    ASSERT_EQ(a.size(), static_cast<std::size_t>(rows));
    std::vector<int> used(static_cast<std::size_t>(cols), 0);
    double total = 0;
    int assigned = 0;
    for (int r = 0; r < rows; ++r) {
      if (a[r] < 0) continue;
      ASSERT_LT(a[r], cols);
      ASSERT_EQ(used[a[r]]++, 0) << "column used twice";
      total += c[r * cols + a[r]];
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(rows, cols));
    EXPECT_NEAR(total, brute_force(c, rows, cols), 1e-12) << rows << "x" << cols;
  }
}

TEST(Assignment, EmptyAndHandExample) {
  EXPECT_TRUE(min_cost_assignment({}, 0, 3).empty());
  EXPECT_EQ(min_cost_assignment({}, 2, 0), (std::vector<int>{-1, -1}));
  // Greedy would take (0,0)=0.1 and then (1,1)=0.9; optimum is 0.2 + 0.3.
  const std::vector<int> a = min_cost_assignment({0.1, 0.2, 0.3, 0.9}, 2, 2);
  EXPECT_EQ(a, (std::vector<int>{1, 0}));
}
