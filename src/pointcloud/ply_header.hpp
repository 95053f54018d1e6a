// Validation of a PLY header before PCL reads the file: PCL sizes its buffers from the
// element counts, so a count the file cannot hold must be refused here. No PCL headers.
#pragma once

#include "mot3d/io/errors.hpp"

#include <cstdint>
#include <string>

namespace mot3d::pointcloud::detail {

using io::ParseError;

/// Checks the header at the start of `bytes` (of a file of `file_size` bytes): known
/// format, element and property types, counts within the point cap, and a file long
/// enough for the declared elements. Throws ParseError(path, line, ...).
void check_ply_header(const std::string& bytes, std::uint64_t file_size, const std::string& path);

/// Reads the start of `path` and runs check_ply_header.
void validate_ply_header(const std::string& path, std::uint64_t file_size);

}  // namespace mot3d::pointcloud::detail
