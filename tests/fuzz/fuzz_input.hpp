// Shared by the fuzz targets: the input as text, or as a file for readers that take a
// path, and the rule that a reader may only fail with ParseError (any other exception,
// crash, hang or sanitizer report is a finding).
#pragma once

#include "mot3d/io/errors.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mot3d::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Writes the input to one file per process (named with `extension`) and returns its path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    return std::string(t ? t : "/tmp");
  }();
  const std::string path = dir + "/mot3d_fuzz_" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                               static_cast<std::streamsize>(size));
  return path;
}

/// Runs fn; a ParseError (bad input, reported properly) is the expected failure.
template <class Fn>
void expect_parse_error_only(Fn&& fn) {
  try {
    fn();
  } catch (const io::ParseError&) {
  }
}

}  // namespace mot3d::fuzz
