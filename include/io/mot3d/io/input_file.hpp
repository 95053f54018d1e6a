// Opening untrusted input files: only regular files are read (a directory, FIFO or
// device is refused at once instead of reading as empty or blocking), and their size is
// checked before anything is allocated.
#pragma once

#include <cstdint>
#include <string>

namespace mot3d::io {

/// Throws ParseError(path, 0, ...) unless `path` names a readable regular file (symlinks
/// followed). Never blocks, whatever the file is. Returns its size in bytes.
std::uintmax_t require_regular_file(const std::string& path);

/// Whole contents of a regular file of at most `max_bytes` bytes; throws ParseError
/// (path: message) otherwise.
std::string read_input_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace mot3d::io
