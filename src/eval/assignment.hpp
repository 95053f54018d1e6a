// Optimal rectangular assignment (Hungarian method, shortest augmenting paths).
#pragma once

#include <vector>

namespace mot3d::eval::detail {

/// Minimises the total cost of a one-to-one assignment of min(rows, cols) pairs.
/// `cost` is row-major rows x cols. Returns, for every row, its column (or -1 when
/// rows > cols and the row is left out). Costs must be finite.
std::vector<int> min_cost_assignment(const std::vector<double>& cost, int rows, int cols);

}  // namespace mot3d::eval::detail
