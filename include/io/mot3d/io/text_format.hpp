// printf-style formatting into a std::string that grows to fit: a value of any
// magnitude (1e308 with "%.6f" is 316 characters) is written whole, never truncated
// and never read past a fixed buffer.
#pragma once

#include <string>

namespace mot3d::io {

/// Appends the formatted text to `out`.
void append_format(std::string& out, const char* format, ...) __attribute__((format(printf, 2, 3)));
/// The formatted text.
std::string format_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace mot3d::io
