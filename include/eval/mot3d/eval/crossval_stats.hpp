// Statistics of a cross-validation: paired comparison of a candidate with a base over the same
// folds (won / lost / tied, mean difference, its percentile bootstrap interval) and the
// admission rule over several class x IoU cells. Plain numbers in, plain numbers out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::eval {

/// Two fold values closer than this (in the values' unit, percentage points in the reports)
/// are a tie.
inline constexpr double kCrossvalTieTolerance = 1e-6;

struct BootstrapOptions {
  int resamples = 2000;     ///< B
  std::uint64_t seed = 1;   ///< the generator's seed: a fixed seed makes a report reproducible
};

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny generator whose output is the same on every
/// platform, unlike std::uniform_int_distribution's.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in 0 .. n-1 for n >= 1: floor(u * n) with u the top 53 bits as a double in [0, 1).
  std::size_t index(std::size_t n);

 private:
  std::uint64_t state_;
};

/// The percentile interval of B resampled statistics: the sorted values at positions
/// floor(0.025 B) and floor(0.975 B) - 1 (0-based), as the earlier protocol read them.
struct Interval {
  double lower = 0, upper = 0;
};
Interval percentile_interval(std::vector<double> resampled);

/// Means of `options.resamples` resamples (with replacement, same size) of `values`, drawn
/// index by index from SplitMix64(seed). Empty `values`: no resamples.
std::vector<double> bootstrap_means(const std::vector<double>& values, const BootstrapOptions& options);

struct PairedStats {
  int folds = 0, won = 0, lost = 0, tied = 0;
  double mean_difference = 0;  ///< mean of candidate - base over the folds
  Interval interval;           ///< 95 % percentile bootstrap interval of that mean
};

/// Candidate and base values of the same folds (same order and size; throws
/// std::invalid_argument otherwise or when there is no fold).
PairedStats paired_stats(const std::vector<double>& candidate, const std::vector<double>& base,
                         const BootstrapOptions& options);

/// The mean over cells of each cell's mean paired difference, with a bootstrap interval that
/// resamples the folds jointly (one draw of fold indices serves every cell, so that cells of the
/// same fold stay together). `differences[c][k]`: cell c's difference on fold k, or nullopt where
/// fold k is no fold of cell c; a cell without any fold is left out. A resample in which some
/// cell drew none of its folds is drawn again (at most 1000 times, then that cell's mean over the
/// whole sample is used for it).
struct AveragedDifference {
  int cells = 0;
  double mean_difference = 0;
  Interval interval;
};
AveragedDifference averaged_difference(const std::vector<std::vector<std::optional<double>>>& differences,
                                       const BootstrapOptions& options);

/// The admission rule: admit when the averaged difference is positive with its interval above
/// 0 (lower > 0) and no cell's interval lies wholly below 0 (upper < 0).
struct Decision {
  bool admitted = false;
  std::string reason;  ///< one sentence naming what decided it
};
Decision decide(const AveragedDifference& averaged, const std::vector<std::string>& cell_names,
                const std::vector<PairedStats>& cells);

}  // namespace mot3d::eval
