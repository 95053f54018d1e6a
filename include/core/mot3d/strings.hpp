// Small string helpers shared by every layer (file suffixes, case-insensitive names, values
// quoted in error messages).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mot3d {

inline bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

inline bool starts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// Non-empty and only ASCII digits (frame numbers, sequence names).
inline bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

/// ASCII lower case (names, file suffixes; not locale-dependent).
inline std::string to_lower(std::string_view s) {
  std::string r(s);
  for (char& c : r)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return r;
}

/// Longest part of a value that an error message quotes.
inline constexpr std::size_t kQuotedValueMax = 80;

/// A value read from input, quoted for an error message so that the message stays one short
/// line whatever the input: `'abc'`; past `max` bytes it is cut, `'abc...' (16777216
/// characters)`; control bytes are shown escaped (`\n`, `\x01`), so a value cannot break the
/// message into lines.
inline std::string quoted_value(std::string_view value, std::size_t max = kQuotedValueMax) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  const std::size_t shown = value.size() > max ? max : value.size();
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(value[i]);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (shown < value.size()) return out + "...' (" + std::to_string(value.size()) + " characters)";
  return out + "'";
}

/// A whole message cut at `max` bytes the same way (the last guard before one is printed).
inline std::string bounded_message(std::string_view message, std::size_t max = 8 * kQuotedValueMax) {
  if (message.size() <= max) return std::string(message);
  return std::string(message.substr(0, max)) + "... (" + std::to_string(message.size()) + " characters)";
}

}  // namespace mot3d
