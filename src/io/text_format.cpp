#include "mot3d/io/text_format.hpp"

#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace mot3d::io {

namespace {

void append_v(std::string& out, const char* format, va_list args) {
  char small[256];
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(small, sizeof small, format, args);
  if (n < 0) {
    va_end(again);
    throw std::runtime_error(std::string("cannot format text with '") + format + "'");
  }
  if (static_cast<std::size_t>(n) < sizeof small) {
    out.append(small, static_cast<std::size_t>(n));
  } else {
    const std::size_t old = out.size();
    out.resize(old + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(out.data() + old, static_cast<std::size_t>(n) + 1, format, again);
    out.resize(old + static_cast<std::size_t>(n));
  }
  va_end(again);
}

}  // namespace

void append_format(std::string& out, const char* format, ...) {
  va_list args;
  va_start(args, format);
  append_v(out, format, args);
  va_end(args);
}

std::string format_text(const char* format, ...) {
  std::string out;
  va_list args;
  va_start(args, format);
  append_v(out, format, args);
  va_end(args);
  return out;
}

}  // namespace mot3d::io
