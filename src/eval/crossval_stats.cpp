#include "mot3d/eval/crossval_stats.hpp"

#include "mot3d/io/text_format.hpp"

#include <algorithm>
#include <stdexcept>

namespace mot3d::eval {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::size_t SplitMix64::index(std::size_t n) {
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;
  return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
}

Interval percentile_interval(std::vector<double> resampled) {
  if (resampled.empty()) return {};
  std::sort(resampled.begin(), resampled.end());
  const std::size_t b = resampled.size();
  const auto lo = static_cast<std::size_t>(0.025 * static_cast<double>(b));
  const auto hi = static_cast<std::size_t>(0.975 * static_cast<double>(b));
  return {resampled[std::min(lo, b - 1)], resampled[hi == 0 ? 0 : std::min(hi - 1, b - 1)]};
}

std::vector<double> bootstrap_means(const std::vector<double>& values, const BootstrapOptions& options) {
  std::vector<double> out;
  if (values.empty() || options.resamples <= 0) return out;
  SplitMix64 rng(options.seed);
  out.reserve(static_cast<std::size_t>(options.resamples));
  const std::size_t n = values.size();
  for (int b = 0; b < options.resamples; ++b) {
    double sum = 0;
    for (std::size_t j = 0; j < n; ++j) sum += values[rng.index(n)];
    out.push_back(sum / static_cast<double>(n));
  }
  return out;
}

PairedStats paired_stats(const std::vector<double>& candidate, const std::vector<double>& base,
                         const BootstrapOptions& options) {
  if (candidate.size() != base.size())
    throw std::invalid_argument("paired_stats: " + std::to_string(candidate.size()) + " candidate folds against " +
                                std::to_string(base.size()) + " base folds");
  if (candidate.empty()) throw std::invalid_argument("paired_stats: no fold");
  PairedStats s;
  s.folds = static_cast<int>(candidate.size());
  std::vector<double> d(candidate.size());
  double sum = 0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    d[k] = candidate[k] - base[k];
    if (d[k] > kCrossvalTieTolerance) ++s.won;
    else if (d[k] < -kCrossvalTieTolerance) ++s.lost;
    else ++s.tied;
    sum += d[k];
  }
  s.mean_difference = sum / static_cast<double>(d.size());
  s.interval = percentile_interval(bootstrap_means(d, options));
  return s;
}

AveragedDifference averaged_difference(const std::vector<std::vector<std::optional<double>>>& differences,
                                       const BootstrapOptions& options) {
  AveragedDifference out;
  std::vector<const std::vector<std::optional<double>>*> cells;
  std::size_t folds = 0;
  for (const auto& c : differences) {
    if (std::none_of(c.begin(), c.end(), [](const auto& v) { return v.has_value(); })) continue;
    if (!cells.empty() && c.size() != folds) throw std::invalid_argument("averaged_difference: cells of different fold counts");
    folds = c.size();
    cells.push_back(&c);
  }
  out.cells = static_cast<int>(cells.size());
  if (cells.empty()) return out;
  // Each cell's mean over the folds drawn (indices with repetition); nullopt if it drew none.
  auto cell_mean = [](const std::vector<std::optional<double>>& c, const std::vector<std::size_t>& draw) {
    double sum = 0;
    int n = 0;
    for (std::size_t k : draw)
      if (c[k]) {
        sum += *c[k];
        ++n;
      }
    return n > 0 ? std::optional<double>(sum / n) : std::nullopt;
  };
  std::vector<std::size_t> all(folds);
  for (std::size_t k = 0; k < folds; ++k) all[k] = k;
  std::vector<double> full(cells.size());
  double total = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) total += (full[c] = *cell_mean(*cells[c], all));
  out.mean_difference = total / static_cast<double>(cells.size());

  SplitMix64 rng(options.seed);
  std::vector<double> means;
  std::vector<std::size_t> draw(folds);
  for (int b = 0; b < options.resamples; ++b) {
    std::vector<std::optional<double>> m(cells.size());
    for (int attempt = 0; attempt < 1000; ++attempt) {
      for (auto& k : draw) k = rng.index(folds);
      bool every = true;
      for (std::size_t c = 0; c < cells.size(); ++c) every = (m[c] = cell_mean(*cells[c], draw)).has_value() && every;
      if (every) break;
    }
    double t = 0;
    for (std::size_t c = 0; c < cells.size(); ++c) t += m[c] ? *m[c] : full[c];
    means.push_back(t / static_cast<double>(cells.size()));
  }
  out.interval = percentile_interval(std::move(means));
  return out;
}

Decision decide(const AveragedDifference& averaged, const std::vector<std::string>& cell_names,
                const std::vector<PairedStats>& cells) {
  if (cell_names.size() != cells.size()) throw std::invalid_argument("decide: one name per cell");
  Decision d;
  std::vector<std::string> below;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c].interval.upper < 0) below.push_back(cell_names[c]);
  const std::string mean = io::format_text("mean difference over %d cell%s %+.2f [%+.2f, %+.2f]", averaged.cells, averaged.cells == 1 ? "" : "s",
                                           averaged.mean_difference, averaged.interval.lower, averaged.interval.upper);
  if (averaged.cells == 0) {
    d.reason = "no cell has a fold";
  } else if (!(averaged.mean_difference > 0 && averaged.interval.lower > 0)) {
    d.reason = mean + (averaged.mean_difference > 0 ? ": the interval reaches 0" : ": not positive");
  } else if (!below.empty()) {
    std::string list;
    for (const auto& n : below) list += (list.empty() ? "" : ", ") + n;
    d.reason = mean + ", but the interval of " + list + " lies below 0";
  } else {
    d.admitted = true;
    d.reason = mean + " and no cell's interval below 0";
  }
  return d;
}

}  // namespace mot3d::eval
