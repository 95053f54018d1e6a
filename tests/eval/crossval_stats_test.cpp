// The cross-validation statistics on hand-made folds whose answers are known: the paired
// record, the percentile bootstrap interval (against binomial quantiles and an enumeration of
// the resamples), the averaged difference over cells and the admission rule.
#include "mot3d/eval/crossval_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace mot3d::eval;

// The published first outputs of SplitMix64 seeded with 0 (Vigna's reference splitmix64.c).
TEST(CrossvalStats, SplitMix64MatchesTheReferenceSequence) {
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(g.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(g.next(), 0x06C45D188009454FULL);
  SplitMix64 h(7);
  for (int i = 0; i < 10000; ++i) ASSERT_LT(h.index(3), 3u);
}

// Sorted 0..1999: the 2.5 % point is the 51st value (index 50) and the 97.5 % point the
// 1950th (index 1949), whatever order they come in.
TEST(CrossvalStats, PercentileIntervalReadsTheSortedPositions) {
  std::vector<double> v;
  for (int i = 1999; i >= 0; --i) v.push_back(i);
  const Interval i = percentile_interval(v);
  EXPECT_EQ(i.lower, 50);
  EXPECT_EQ(i.upper, 1949);
  const Interval one = percentile_interval({4.0});
  EXPECT_EQ(one.lower, 4);
  EXPECT_EQ(one.upper, 4);
}

TEST(CrossvalStats, PairedRecordCountsWinsLossesAndTies) {
  // Differences 2, 0, -2, 0, and 5e-7 (inside the tie tolerance).
  const PairedStats s = paired_stats({3, 5, 2, 7, 1 + 5e-7}, {1, 5, 4, 7, 1}, {});
  EXPECT_EQ(s.folds, 5);
  EXPECT_EQ(s.won, 1);
  EXPECT_EQ(s.lost, 1);
  EXPECT_EQ(s.tied, 3);
  EXPECT_NEAR(s.mean_difference, 1e-7, 1e-12);
  EXPECT_THROW(paired_stats({1}, {1, 2}, {}), std::invalid_argument);
  EXPECT_THROW(paired_stats({}, {}, {}), std::invalid_argument);
}

TEST(CrossvalStats, ConstantDifferencesGiveAPointInterval) {
  const PairedStats s = paired_stats({2.5, 3.5, 4.5}, {1, 2, 3}, {});
  EXPECT_EQ(s.won, 3);
  EXPECT_DOUBLE_EQ(s.mean_difference, 1.5);
  EXPECT_DOUBLE_EQ(s.interval.lower, 1.5);
  EXPECT_DOUBLE_EQ(s.interval.upper, 1.5);
}

// Five folds at 0 and five at 1: a resample's mean is K / 10 with K ~ Binomial(10, 1/2).
// P(K <= 1) = 11/1024 (about 21 of 2000 resamples) and P(K <= 2) = 56/1024 (about 109), so
// the 51st smallest mean is 0.2; symmetrically the 1950th is 0.8. The margins are many
// standard deviations wide, so any fair generator and seed gives these.
TEST(CrossvalStats, BootstrapIntervalMatchesBinomialQuantiles) {
  const std::vector<double> d{0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  for (std::uint64_t seed : {1ULL, 2ULL, 12345ULL}) {
    const Interval i = percentile_interval(bootstrap_means(d, {2000, seed}));
    EXPECT_DOUBLE_EQ(i.lower, 0.2) << "seed " << seed;
    EXPECT_DOUBLE_EQ(i.upper, 0.8) << "seed " << seed;
  }
  // The mean of the resampled means is close to the sample mean (0.5; sd of it ~0.0035).
  double sum = 0;
  const auto m = bootstrap_means(d, {2000, 1});
  for (double x : m) sum += x;
  EXPECT_NEAR(sum / 2000, 0.5, 0.02);
}

// Differences 0, -P, +P over three folds: each of the 27 resamples is equally likely; the all
// -P one (1 in 27, 3.7 % > 2.5 %) and the all +P one bound the interval.
TEST(CrossvalStats, ThreeFoldIntervalFromTheEnumeratedResamples) {
  const double p = 40;
  const PairedStats s = paired_stats({10, 10 - p, 10 + p}, {10, 10, 10}, {});
  EXPECT_EQ(s.won, 1);
  EXPECT_EQ(s.lost, 1);
  EXPECT_DOUBLE_EQ(s.mean_difference, 0);
  EXPECT_DOUBLE_EQ(s.interval.lower, -p);
  EXPECT_DOUBLE_EQ(s.interval.upper, p);
  // 0, 0, +P: the all-zero resample has 8 in 27 and the all +P one 1 in 27.
  const PairedStats t = paired_stats({10, 10, 10 + p}, {10, 10, 10}, {});
  EXPECT_DOUBLE_EQ(t.mean_difference, p / 3);
  EXPECT_DOUBLE_EQ(t.interval.lower, 0);
  EXPECT_DOUBLE_EQ(t.interval.upper, p);
}

TEST(CrossvalStats, SameSeedSameInterval) {
  const std::vector<double> d{0.3, -1.2, 2.5, 0.7, -0.1, 1.9};
  const Interval a = percentile_interval(bootstrap_means(d, {2000, 9}));
  const Interval b = percentile_interval(bootstrap_means(d, {2000, 9}));
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
}

TEST(CrossvalStats, AveragedDifferenceOverCells) {
  using Cell = std::vector<std::optional<double>>;
  // Two cells with constant differences 1 and 3 on their folds: the average is 2 in every
  // resample that draws a fold of each cell.
  const AveragedDifference a = averaged_difference({Cell{1, 1, std::nullopt, 1}, Cell{std::nullopt, 3, 3, 3}}, {});
  EXPECT_EQ(a.cells, 2);
  EXPECT_DOUBLE_EQ(a.mean_difference, 2);
  EXPECT_DOUBLE_EQ(a.interval.lower, 2);
  EXPECT_DOUBLE_EQ(a.interval.upper, 2);
  // A cell without any fold is left out.
  const AveragedDifference b = averaged_difference({Cell{1, 1}, Cell{std::nullopt, std::nullopt}}, {});
  EXPECT_EQ(b.cells, 1);
  EXPECT_DOUBLE_EQ(b.mean_difference, 1);
  // One cell: the same numbers as that cell's paired interval (the same draws).
  const std::vector<double> d{0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  const AveragedDifference c = averaged_difference({Cell(d.begin(), d.end())}, {2000, 1});
  const Interval i = percentile_interval(bootstrap_means(d, {2000, 1}));
  EXPECT_DOUBLE_EQ(c.mean_difference, 0.5);
  EXPECT_DOUBLE_EQ(c.interval.lower, i.lower);
  EXPECT_DOUBLE_EQ(c.interval.upper, i.upper);
}

PairedStats stats(double mean, double lower, double upper) {
  PairedStats s;
  s.mean_difference = mean;
  s.interval = {lower, upper};
  return s;
}

AveragedDifference averaged(double mean, double lower, double upper) {
  AveragedDifference a;
  a.cells = 2;
  a.mean_difference = mean;
  a.interval = {lower, upper};
  return a;
}

TEST(CrossvalStats, DecisionRule) {
  const std::vector<std::string> names{"Car@0.25", "Car@0.7"};
  // Positive, interval above 0, no cell wholly below: admitted.
  Decision d = decide(averaged(1, 0.2, 2), names, {stats(0.5, -0.5, 1), stats(1.5, 0.1, 3)});
  EXPECT_TRUE(d.admitted) << d.reason;
  // The interval reaches 0.
  d = decide(averaged(1, -0.1, 2), names, {stats(0.5, -0.5, 1), stats(1.5, 0.1, 3)});
  EXPECT_FALSE(d.admitted);
  EXPECT_NE(d.reason.find("reaches 0"), std::string::npos) << d.reason;
  // Not positive.
  d = decide(averaged(-1, -2, -0.5), names, {stats(0, -1, 1), stats(0, -1, 1)});
  EXPECT_FALSE(d.admitted);
  EXPECT_NE(d.reason.find("not positive"), std::string::npos) << d.reason;
  // One cell's interval wholly below 0: refused, naming it.
  d = decide(averaged(1, 0.2, 2), names, {stats(3, 1, 5), stats(-1, -2, -0.01)});
  EXPECT_FALSE(d.admitted);
  EXPECT_NE(d.reason.find("Car@0.7"), std::string::npos) << d.reason;
  EXPECT_EQ(d.reason.find("Car@0.25"), std::string::npos) << d.reason;
  // An interval ending exactly at 0 is not wholly below it.
  d = decide(averaged(1, 0.2, 2), names, {stats(3, 1, 5), stats(-1, -2, 0)});
  EXPECT_TRUE(d.admitted) << d.reason;
}

}  // namespace
