#include "mot3d/shard.hpp"

#include "mot3d/strings.hpp"

#include <stdexcept>

namespace mot3d {

namespace {

std::size_t parse_count(std::string_view digits, std::string_view argument, std::string_view text) {
  const std::string shown = quoted_value(text, 32);
  if (!all_digits(digits) || digits.size() > 6)
    throw std::invalid_argument(std::string(argument) + ": expected I/N with whole numbers 0 <= I < N, got " + shown);
  return std::stoul(std::string(digits));
}

}  // namespace

Shard parse_shard(std::string_view text, std::string_view argument) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument(std::string(argument) + ": expected I/N (part I of N, counted from 0), got " + quoted_value(text, 32));
  Shard s;
  s.index = parse_count(text.substr(0, slash), argument, text);
  s.count = parse_count(text.substr(slash + 1), argument, text);
  if (s.count == 0 || s.count > kMaxShardCount)
    throw std::invalid_argument(std::string(argument) + ": the number of parts N must be 1.." +
                                std::to_string(kMaxShardCount) + ", got " + std::to_string(s.count));
  if (s.index >= s.count)
    throw std::invalid_argument(std::string(argument) + ": part " + std::to_string(s.index) +
                                " does not exist in " + std::to_string(s.count) + " parts (I counts from 0 to N-1)");
  return s;
}

}  // namespace mot3d
