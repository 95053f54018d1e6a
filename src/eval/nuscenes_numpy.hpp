// The few numpy operations whose rounding the nuScenes devkit's numbers depend on,
// reproduced operation for operation (the eval library is built without FMA contraction).
#pragma once

#include <cstddef>
#include <vector>

namespace mot3d::eval::nuscenes::detail {

/// numpy's pairwise summation of a contiguous float64 array (np.add.reduce).
double pairwise_sum(const double* a, std::size_t n);
/// np.mean of a float64 array (NaN for an empty one).
double np_mean(const std::vector<double>& a);
/// np.interp(x, xp, fp, left=fp[0], right=right) for increasing xp.
double np_interp(double x, const std::vector<double>& xp, const std::vector<double>& fp, double right);
/// np.linspace(start, stop, num).round(decimals).
std::vector<double> np_linspace_rounded(double start, double stop, int num, int decimals);

}  // namespace mot3d::eval::nuscenes::detail
