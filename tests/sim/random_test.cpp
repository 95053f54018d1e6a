// The simulator's own distributions: built on std::mt19937_64, whose sequence the C++
// standard fixes, and moments within tolerance.
#include "mot3d/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::sim {
namespace {

TEST(Random, EngineIsTheStandardMt19937_64) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 (seed 5489).
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
  // uniform() uses the top 53 bits of one engine word.
  Rng r(5489);
  std::mt19937_64 f(5489);
  EXPECT_EQ(r.uniform(), static_cast<double>(f() >> 11) / 9007199254740992.0);
}

TEST(Random, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    differs |= x != c.normal();
  }
  EXPECT_TRUE(differs);
  EXPECT_NE(derive_seed(1, 2, 3), derive_seed(1, 3, 2));
  EXPECT_NE(derive_seed(1, 2), derive_seed(2, 2));
}

TEST(Random, Moments) {
  Rng r(123);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, sp = 0;
  double umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  for (int i = 0; i < 20000; ++i) sp += r.poisson(2.5);
  EXPECT_GE(umin, 0.0);
  EXPECT_LT(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 0.003);          // std of the mean: 0.00065
  EXPECT_NEAR(sn / n, 0.0, 0.01);           // 0.0022
  EXPECT_NEAR(sn2 / n, 1.0, 0.015);         // 0.0032
  EXPECT_NEAR(sp / 20000, 2.5, 0.05);       // 0.011
  EXPECT_EQ(r.poisson(0), 0);
}

}  // namespace
}  // namespace mot3d::sim
