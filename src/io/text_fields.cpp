#include "text_fields.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <charconv>
#include <cstdio>

namespace mot3d::io::detail {

namespace {

std::string number_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);  // %g of a double fits 64 bytes
  return buf;
}

}  // namespace

std::vector<std::string_view> split_fields(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  if (sep == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
      out.push_back(line.substr(i, j - i));
      i = j;
    }
  } else {
    std::size_t i = 0;
    while (true) {
      std::size_t j = line.find(sep, i);
      std::string_view f = line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i);
      while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
      out.push_back(f);
      if (j == std::string_view::npos) break;
      i = j + 1;
    }
  }
  return out;
}

double to_double(std::string_view f, const std::string& path, std::size_t line, const char* what) {
  std::string s(f);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw ParseError(path, line, std::string("field '") + what + "' is not a number: " + quoted_value(s));
  if (!std::isfinite(v))
    throw ParseError(path, line, std::string("field '") + what + "' is not finite: " + quoted_value(s));
  return v;
}

long to_long(std::string_view f, const std::string& path, std::size_t line, const char* what) {
  std::string s(f);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw ParseError(path, line, std::string("field '") + what + "' is not an integer: " + quoted_value(s));
  return v;
}


double to_double_in(std::string_view f, const std::string& path, std::size_t line, const char* what, double lo,
                    double hi) {
  const double v = to_double(f, path, line, what);
  if (v < lo || v > hi)
    throw ParseError(path, line, std::string("field '") + what + "' = " + bounded_message(f, kQuotedValueMax) + " is outside [" +
                                     number_text(lo) + ", " + number_text(hi) + "]");
  return v;
}

std::int64_t to_int_in(std::string_view f, const std::string& path, std::size_t line, const char* what,
                       std::int64_t lo, std::int64_t hi) {
  std::int64_t v = 0;
  const char* b = f.data();
  const char* e = f.data() + f.size();
  if (b != e && *b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  if (f.empty() || r.ptr != e || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
    throw ParseError(path, line, std::string("field '") + what + "' is not an integer: " + quoted_value(f));
  if (r.ec == std::errc::result_out_of_range || v < lo || v > hi)
    throw ParseError(path, line, std::string("field '") + what + "' = " + bounded_message(f, kQuotedValueMax) + " is outside [" +
                                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

int to_frame(std::string_view f, const std::string& path, std::size_t line) {
  return static_cast<int>(to_int_in(f, path, line, "frame", 0, limits::kMaxFrame));
}

std::string read_text_file(const std::string& path) {
  return read_input_file(path, limits::kMaxTextFileBytes);
}

}  // namespace mot3d::io::detail
