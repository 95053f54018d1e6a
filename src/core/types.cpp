#include "mot3d/types.hpp"

#include <algorithm>
#include <cctype>

namespace mot3d {

const char* to_string(Category c) {
  switch (c) {
    case Category::Car: return "Car";
    case Category::Pedestrian: return "Pedestrian";
    case Category::Cyclist: return "Cyclist";
    default: return "Unknown";
  }
}

Category category_from_string(const std::string& s) {
  std::string l(s);
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (l == "car") return Category::Car;
  if (l == "pedestrian") return Category::Pedestrian;
  if (l == "cyclist") return Category::Cyclist;
  return Category::Unknown;
}

}  // namespace mot3d
