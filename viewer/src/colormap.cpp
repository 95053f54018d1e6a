#include "mot3d/scene/colormap.hpp"

#include "colormap_data.hpp"
#include "mot3d/strings.hpp"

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
    throw std::invalid_argument("unknown colormap " + quoted_value(name) + " (known: " + known + ")");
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
  // Dark entries are lifted towards white until their luma reaches 110 of 255, so that boxes
  // and labels of every identity read on the dark default background.
  const double luma = (299.0 * c.r + 587.0 * c.g + 114.0 * c.b) / 1000.0;
  constexpr double kMinLuma = 110;
  if (luma < kMinLuma) c = mix(c, Rgb{255, 255, 255}, (kMinLuma - luma) / (255.0 - luma));
  return c;
}

namespace {

// sRGB (0..255) -> CIELAB, D65 white.
std::array<double, 3> to_lab(Rgb c) {
  auto lin = [](int v) {
    const double x = v / 255.0;
    return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
  };
  const double r = lin(c.r), g = lin(c.g), b = lin(c.b);
  const double X = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double Y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double Z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389 ? std::cbrt(t) : (24389.0 / 27 * t + 16) / 116; };
  return {116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))};
}

}  // namespace

double delta_e(Rgb a, Rgb b) {
  const auto p = to_lab(a), q = to_lab(b);
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

void IdentityColors::update(std::int64_t frame, const std::vector<std::int64_t>& ids, const std::vector<Rgb>& reserved) {
  // The palette in CIELAB, once; the colours in use this frame (alive IDs, reserved ones).
  static const std::vector<std::array<double, 3>> palette = [] {
    std::vector<std::array<double, 3>> p;
    for (int k = 0; k < 256; ++k) p.push_back(to_lab(id_color(k)));
    return p;
  }();
  std::vector<std::array<double, 3>> taken;
  for (const Rgb& c : reserved) taken.push_back(to_lab(c));
  for (auto it = ids_.begin(); it != ids_.end();) {
    // Memory bounded by the IDs of the last forget_frames(): a track unseen that long is gone.
    if (frame - it->second.last_frame > forget_frames()) {
      it = ids_.erase(it);
      continue;
    }
    if (frame - it->second.last_frame < alive_frames_) taken.push_back(palette[it->second.index]);
    ++it;
  }
  auto nearest = [&](const std::array<double, 3>& c) {
    double d = 1e18;
    for (const auto& t : taken)
      d = std::min(d, (c[0] - t[0]) * (c[0] - t[0]) + (c[1] - t[1]) * (c[1] - t[1]) + (c[2] - t[2]) * (c[2] - t[2]));
    return std::sqrt(d);
  };
  for (std::int64_t id : ids) {
    auto it = ids_.find(id);
    if (it == ids_.end()) {
      int index = static_cast<int>(((id % 256) + 256) % 256);
      if (nearest(palette[static_cast<std::size_t>(index)]) < kMinDeltaE) {
        double best = -1;
        for (int k = 0; k < 256; ++k) {  // the farthest entry; ties: the lowest index
          const double d = nearest(palette[static_cast<std::size_t>(k)]);
          if (d > best) best = d, index = k;
        }
      }
      it = ids_.emplace(id, Entry{static_cast<std::size_t>(index), frame}).first;
      taken.push_back(palette[static_cast<std::size_t>(index)]);
    }
    it->second.last_frame = frame;
  }
}

Rgb IdentityColors::of(std::int64_t id) const {
  const auto it = ids_.find(id);
  return id_color(it == ids_.end() ? id : static_cast<std::int64_t>(it->second.index));
}

Rgb class_color(Category c) {
  switch (c) {
    case Category::Car: return {86, 180, 233};
    case Category::Pedestrian: return {213, 94, 0};
    case Category::Cyclist: return {0, 158, 115};
    default: return {204, 121, 167};
  }
}

}  // namespace mot3d::viewer
