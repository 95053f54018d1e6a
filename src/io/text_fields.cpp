#include "text_fields.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mot3d::io::detail {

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
    throw ParseError(path, line, std::string("field '") + what + "' is not a number: '" + s + "'");
  if (!std::isfinite(v))
    throw ParseError(path, line, std::string("field '") + what + "' is not finite: '" + s + "'");
  return v;
}

long to_long(std::string_view f, const std::string& path, std::size_t line, const char* what) {
  std::string s(f);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw ParseError(path, line, std::string("field '") + what + "' is not an integer: '" + s + "'");
  return v;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace mot3d::io::detail
