// Parsing of option values shared by the sub-commands.
#pragma once

#include "mot3d/types.hpp"
#include "mot3d/strings.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mot3d::cli {

/// "0000,0002" -> {"0000", "0002"}; empty items are dropped.
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

/// "all", one class or a comma list of classes; throws std::invalid_argument otherwise.
inline std::vector<Category> categories_of(const std::string& s) {
  if (s == "all") return {Category::Car, Category::Pedestrian, Category::Cyclist};
  std::vector<Category> out;
  for (const auto& part : split_list(s)) {
    const Category c = category_from_string(part);
    if (c == Category::Unknown)
      throw std::invalid_argument("--category: unknown class " + quoted_value(part) + " (Car, Pedestrian, Cyclist or all)");
    out.push_back(c);
  }
  if (out.empty()) throw std::invalid_argument("--category: no class given");
  return out;
}

}  // namespace mot3d::cli
