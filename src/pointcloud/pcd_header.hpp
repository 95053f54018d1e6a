// Validation of a PCD header before PCL reads the file: PCL trusts FIELDS/SIZE/TYPE/
// COUNT/WIDTH/HEIGHT/POINTS/DATA and the data length, so a malformed header must be
// refused here, with `path: message`. No PCL headers.
#pragma once

#include "mot3d/io/errors.hpp"

#include <cstdint>
#include <string>

namespace mot3d::pointcloud::detail {

using io::ParseError;

struct PcdLayout {
  std::uint64_t points = 0;
  std::uint64_t point_step = 0;  ///< bytes per point (sum of SIZE x COUNT)
  std::uint64_t values_per_point = 0;  ///< sum of COUNT
  std::string data;              ///< ascii, binary or binary_compressed
  std::uint64_t data_offset = 0; ///< first byte after the DATA line
};

/// Checks `bytes` (the start of a file of `file_size` bytes, at least the whole header and,
/// for binary_compressed, the 8 size bytes after it) and returns the layout. Throws
/// ParseError(path, line, ...) for the first problem: unknown or missing keyword, counts
/// that disagree, SIZE not matching TYPE, WIDTH x HEIGHT != POINTS, too many points, or a
/// file shorter than the header declares.
PcdLayout check_pcd_header(const std::string& bytes, std::uint64_t file_size, const std::string& path);

/// Reads the start of `path` (regular file of `file_size` bytes) and runs check_pcd_header.
PcdLayout validate_pcd_header(const std::string& path, std::uint64_t file_size);

}  // namespace mot3d::pointcloud::detail
