// Errors raised by readers: one message naming the file and line.
#pragma once

#include "mot3d/strings.hpp"

#include <stdexcept>
#include <string>

namespace mot3d::io {

/// Malformed input. what() reads "path:line: message" (line 0 = whole file). The message is
/// bounded (bounded_message): values in it are quoted cut short already (mot3d::quoted_value), this
/// keeps any message a few lines long whatever the input.
class ParseError : public std::runtime_error {
 public:
  static constexpr std::size_t kMaxMessage = 1024;  ///< bytes after "path:line: "
  ParseError(const std::string& path, std::size_t line, const std::string& message)
      : std::runtime_error(path + ":" + std::to_string(line) + ": " + bounded_message(message, kMaxMessage)),
        path_(path), line_(line) {}
  const std::string& path() const { return path_; }
  std::size_t line() const { return line_; }

 private:
  std::string path_;
  std::size_t line_;
};

}  // namespace mot3d::io
