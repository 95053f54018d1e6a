#include "nuscenes_numpy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mot3d::eval::nuscenes::detail {

double pairwise_sum(const double* a, std::size_t n) {
  if (n < 8) {
    double res = 0.;
    for (std::size_t i = 0; i < n; ++i) res += a[i];
    return res;
  }
  if (n <= 128) {
    double r[8];
    for (int j = 0; j < 8; ++j) r[j] = a[j];
    std::size_t i = 8;
    for (; i < n - (n % 8); i += 8)
      for (int j = 0; j < 8; ++j) r[j] += a[i + static_cast<std::size_t>(j)];
    double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
    for (; i < n; ++i) res += a[i];
    return res;
  }
  std::size_t n2 = n / 2;
  n2 -= n2 % 8;
  return pairwise_sum(a, n2) + pairwise_sum(a + n2, n - n2);
}

double np_mean(const std::vector<double>& a) {
  if (a.empty()) return std::numeric_limits<double>::quiet_NaN();
  return (0.0 + pairwise_sum(a.data(), a.size())) / static_cast<double>(a.size());
}

double np_interp(double x, const std::vector<double>& xp, const std::vector<double>& fp, double right) {
  const std::size_t n = xp.size();
  if (std::isnan(x)) return x;
  if (n == 1) return x < xp[0] ? fp[0] : (x > xp[0] ? right : fp[0]);
  if (x < xp[0]) return fp[0];
  if (x > xp[n - 1]) return right;
  // j with xp[j] <= x < xp[j + 1] (j = n - 1 when x == xp[n - 1]).
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(xp.begin(), xp.end(), x) - xp.begin()) - 1;
  if (j == n - 1) return fp[j];
  if (xp[j] == x) return fp[j];
  const double slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]);
  double res = slope * (x - xp[j]) + fp[j];
  if (std::isnan(res)) {
    res = slope * (x - xp[j + 1]) + fp[j + 1];
    if (std::isnan(res) && fp[j] == fp[j + 1]) res = fp[j];
  }
  return res;
}

std::vector<double> np_linspace_rounded(double start, double stop, int num, int decimals) {
  std::vector<double> y(static_cast<std::size_t>(num));
  const double step = (stop - start) / static_cast<double>(num - 1);
  for (int i = 0; i < num; ++i) y[static_cast<std::size_t>(i)] = static_cast<double>(i) * step + start;
  if (num > 1) y.back() = stop;
  const double f = std::pow(10.0, decimals);
  for (double& v : y) v = std::nearbyint(v * f) / f;
  return y;
}

}  // namespace mot3d::eval::nuscenes::detail
