// An 8-bit RGB image, rows top to bottom (as PNG and video encoders want them).
#pragma once

#include <cstdint>
#include <vector>

namespace mot3d::viewer {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
  friend bool operator!=(Rgb a, Rgb b) { return !(a == b); }
};

/// Linear mix in 8-bit sRGB: t = 0 gives a, t = 1 gives b.
Rgb mix(Rgb a, Rgb b, double t);

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, row 0 at the top

  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

}  // namespace mot3d::viewer
