// Small helpers shared by the line-oriented readers: split a line into fields and
// convert them with file:line errors.
#pragma once

#include "mot3d/io/errors.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mot3d::io::detail {

/// Splits on `sep` (any whitespace when sep == ' '); empty fields are kept for ','.
std::vector<std::string_view> split_fields(std::string_view line, char sep);
/// Strict conversions: the whole field must parse and be finite.
double to_double(std::string_view f, const std::string& path, std::size_t line, const char* what);
long to_long(std::string_view f, const std::string& path, std::size_t line, const char* what);
/// to_double, also rejecting values outside [lo, hi] (units in `what` where useful).
double to_double_in(std::string_view f, const std::string& path, std::size_t line, const char* what, double lo,
                    double hi);
/// A 64-bit integer in [lo, hi]; the value is checked before any narrowing.
std::int64_t to_int_in(std::string_view f, const std::string& path, std::size_t line, const char* what,
                       std::int64_t lo, std::int64_t hi);
/// A frame index in [0, limits::kMaxFrame].
int to_frame(std::string_view f, const std::string& path, std::size_t line);
/// Reads a whole regular file (at most limits::kMaxTextFileBytes); ParseError(path, 0, ...)
/// if it is missing, not a regular file or too large.
std::string read_text_file(const std::string& path);
/// Calls fn(line_number, line) for every non-empty line (CR stripped).
template <class Fn>
void for_each_line(const std::string& text, Fn&& fn) {
  std::size_t pos = 0, number = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string_view line(text.data() + pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") != std::string_view::npos) fn(number, line);
    if (end == text.size()) break;
    pos = end + 1;
  }
}

}  // namespace mot3d::io::detail
