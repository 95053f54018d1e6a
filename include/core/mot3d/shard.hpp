// A deterministic split of a job into N independent parts ("--shard I/N"): N processes, each
// given the same ordered list of work items (sequences, scenes, candidate x fold pairs), together
// do exactly the items of one process, each item once.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mot3d {

struct Shard {
  std::size_t index = 0;  ///< 0-based part number, < count.
  std::size_t count = 1;  ///< number of parts; 1 = the whole job.

  bool whole() const { return count == 1; }
  /// Item k of the ordered list belongs to this part (round robin: k mod count == index, so
  /// that parts stay balanced when item sizes drift along the list).
  bool owns(std::size_t k) const { return k % count == index; }
  /// "I/N" as given on the command line.
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Largest number of parts accepted (a cluster array rarely exceeds a few thousand tasks).
inline constexpr std::size_t kMaxShardCount = 100000;

/// Parses "I/N" with 0 <= I < N <= kMaxShardCount; throws std::invalid_argument naming
/// `argument` (e.g. "--shard") and the problem otherwise.
Shard parse_shard(std::string_view text, std::string_view argument = "--shard");

/// The items of `ordered` that belong to `shard`, in their original order.
template <class T>
std::vector<T> items_of_shard(const std::vector<T>& ordered, const Shard& shard) {
  std::vector<T> out;
  for (std::size_t k = 0; k < ordered.size(); ++k)
    if (shard.owns(k)) out.push_back(ordered[k]);
  return out;
}

}  // namespace mot3d
