#include "mot3d/scene/colormap.hpp"

#include "colormap_data.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace mot3d::viewer {

Rgb mix(Rgb a, Rgb b, double t) {
  auto m = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(x + (y - x) * t), 0L, 255L));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

const Colormap& Colormap::get(const std::string& name) {
  static const std::map<std::string, Colormap> maps = [] {
    std::map<std::string, Colormap> m;
    for (const auto& d : detail::colormap_data()) m.emplace(d.name, Colormap(d.name, d.lut));
    return m;
  }();
  const auto it = maps.find(name);
  if (it == maps.end()) {
    std::string known;
    for (const auto& [n, _] : maps) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown colormap '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

std::vector<std::string> Colormap::names() {
  std::vector<std::string> out;
  for (const auto& d : detail::colormap_data()) out.push_back(d.name);
  return out;
}

Rgb Colormap::at(double t) const {
  if (!(t > 0)) return lut_[0];  // also NaN
  if (t >= 1) return lut_[255];
  return lut_[static_cast<std::size_t>(std::lround(t * 255.0))];
}

Rgb id_color(std::int64_t id) {
  const auto& lut = Colormap::get("glasbey").table();
  std::int64_t i = id % 256;
  if (i < 0) i += 256;
  Rgb c = lut[static_cast<std::size_t>(i)];
  const int luma = (299 * c.r + 587 * c.g + 114 * c.b) / 1000;
  if (luma < 60) c = mix(c, Rgb{255, 255, 255}, 0.45);  // keep dark entries visible on dark backgrounds
  return c;
}

}  // namespace mot3d::viewer
