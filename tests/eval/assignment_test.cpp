// The evaluator's per-frame matching (shared LAP solver) against brute force over all
// matchings, on small frames with many tied and zero weights.
#include "eval/frame_matching.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

using mot3d::eval::detail::MatchWorkspace;
using mot3d::eval::detail::Pair;
using mot3d::eval::detail::match_pairs;

namespace {

struct Best {
  int pairs = 0;
  double weight = 0;
};

// Every matching of the candidate pairs: the most pairs then the largest weight, or the
// largest weight alone (independent oracle).
Best brute_force(const std::vector<Pair>& pairs, int num_gt, int num_trk, bool max_cardinality) {
  Best best;
  std::vector<char> used_g(static_cast<std::size_t>(num_gt), 0), used_t(static_cast<std::size_t>(num_trk), 0);
  std::function<void(std::size_t, int, double)> rec = [&](std::size_t i, int n, double w) {
    if (i == pairs.size()) {
      const bool better = max_cardinality ? (n > best.pairs || (n == best.pairs && w > best.weight + 1e-12))
                                          : w > best.weight + 1e-12;
      if (better) best = {n, w};
      return;
    }
    rec(i + 1, n, w);
    const Pair& p = pairs[i];
    if (used_g[static_cast<std::size_t>(p.g)] || used_t[static_cast<std::size_t>(p.t)]) return;
    used_g[static_cast<std::size_t>(p.g)] = used_t[static_cast<std::size_t>(p.t)] = 1;
    rec(i + 1, n + 1, w + p.iou);
    used_g[static_cast<std::size_t>(p.g)] = used_t[static_cast<std::size_t>(p.t)] = 0;
  };
  rec(0, 0, 0.0);
  return best;
}

}  // namespace

TEST(FrameMatching, MatchesBruteForceWithTiesAndZeroWeights) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  MatchWorkspace ws;
  for (int trial = 0; trial < 600; ++trial) {
    const int G = 1 + trial % 5, T = 1 + (trial / 5) % 5;
    std::vector<Pair> pairs;
    for (int g = 0; g < G; ++g)
      for (int t = 0; t < T; ++t) {
        if (u(rng) < 0.35) continue;  // not a candidate ("gated out")
        Pair p;
        p.g = g;
        p.t = t;
        p.iou = trial % 2 ? std::round(u(rng) * 4) / 4 : u(rng);  // quarter steps: ties, zeros
        pairs.push_back(p);
      }
    std::vector<int> candidates(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) candidates[i] = static_cast<int>(i);
    for (bool max_cardinality : {true, false}) {
      std::vector<int> pair_of_g(static_cast<std::size_t>(G), -1);
      match_pairs(pairs, candidates, G, T, max_cardinality, [&](int p) { return pairs[static_cast<std::size_t>(p)].iou; },
                  ws, pair_of_g);
      std::vector<int> used_t(static_cast<std::size_t>(T), 0);
      Best got;
      for (int g = 0; g < G; ++g) {
        const int p = pair_of_g[static_cast<std::size_t>(g)];
        if (p < 0) continue;
        ASSERT_EQ(pairs[static_cast<std::size_t>(p)].g, g);
        ASSERT_EQ(used_t[static_cast<std::size_t>(pairs[static_cast<std::size_t>(p)].t)]++, 0) << "track used twice";
        ++got.pairs;
        got.weight += pairs[static_cast<std::size_t>(p)].iou;
      }
      const Best want = brute_force(pairs, G, T, max_cardinality);
      if (max_cardinality) {
        EXPECT_EQ(got.pairs, want.pairs) << "trial " << trial;
      }
      EXPECT_NEAR(got.weight, want.weight, 1e-12) << "trial " << trial << " max_cardinality " << max_cardinality;
    }
  }
}

TEST(FrameMatching, HandExample) {
  // Greedy would take g0-t0 (0.9) and then g1-t1 (0.1); the most pairs with the largest
  // IoU is g0-t1 + g1-t0 (0.8 + 0.7). A lone zero-IoU pair counts only for CLEAR MOT.
  std::vector<Pair> pairs(5);
  pairs[0] = {0, 0, 0.9};
  pairs[1] = {0, 1, 0.8};
  pairs[2] = {1, 0, 0.7};
  pairs[3] = {1, 1, 0.1};
  pairs[4] = {2, 2, 0.0};
  const std::vector<int> candidates = {0, 1, 2, 3, 4};
  MatchWorkspace ws;
  auto iou = [&](int p) { return pairs[static_cast<std::size_t>(p)].iou; };
  std::vector<int> clear(3, -1), hota(3, -1);
  match_pairs(pairs, candidates, 3, 3, true, iou, ws, clear);
  EXPECT_EQ(clear, (std::vector<int>{1, 2, 4}));
  match_pairs(pairs, candidates, 3, 3, false, iou, ws, hota);
  EXPECT_EQ(hota, (std::vector<int>{1, 2, -1}));
}
