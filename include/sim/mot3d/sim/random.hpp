// Deterministic random numbers for the simulator.
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but the standard
// distributions (std::normal_distribution, std::uniform_real_distribution, ...) are not:
// libstdc++, libc++ and MSVC may turn the same engine output into different values. So
// the distributions are implemented here from the raw 64-bit words. The normal variate
// uses Box-Muller with std::log/std::sqrt/std::cos: these are deterministic on one
// platform, and may differ in the last bit between C libraries, which is fine for a
// simulator but means bit-identical output is only promised for one libm.
#pragma once

#include <cstdint>
#include <random>

namespace mot3d::sim {

/// Mixes a base seed with stream identifiers (splitmix64), so that e.g. the point cloud
/// of frame 7 does not depend on how many numbers the detector of frame 6 drew.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; the second variate of each pair is kept for the next call).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }
  /// True with probability p (p <= 0: never, p >= 1: always).
  bool bernoulli(double p) { return uniform() < p; }
  /// Poisson count with the given mean (Knuth's product method; mean <= 100 expected).
  int poisson(double mean);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace mot3d::sim
