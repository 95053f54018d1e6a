// Errors raised by readers: one message naming the file and line.
#pragma once

#include <stdexcept>
#include <string>

namespace mot3d::io {

/// Malformed input. what() reads "path:line: message" (line 0 = whole file).
class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& path, std::size_t line, const std::string& message)
      : std::runtime_error(path + ":" + std::to_string(line) + ": " + message),
        path_(path), line_(line) {}
  const std::string& path() const { return path_; }
  std::size_t line() const { return line_; }

 private:
  std::string path_;
  std::size_t line_;
};

}  // namespace mot3d::io
