// Colour lookup tables. The tables themselves live in assets/colormaps/*.csv (256 rows of
// r,g,b) and are compiled in by viewer/CMakeLists.txt, so the binary needs no data files.
#pragma once

#include "mot3d/scene/image.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mot3d::viewer {

class Colormap {
 public:
  /// Throws std::invalid_argument listing the known names for an unknown one.
  static const Colormap& get(const std::string& name);
  static std::vector<std::string> names();

  const std::string& name() const { return name_; }
  /// t in [0, 1] (clamped; NaN gives the lowest colour), nearest of the 256 entries.
  Rgb at(double t) const;
  const std::array<Rgb, 256>& table() const { return lut_; }

  Colormap(std::string name, const std::array<Rgb, 256>& lut) : name_(std::move(name)), lut_(lut) {}

 private:
  std::string name_;
  std::array<Rgb, 256> lut_;
};

/// Stable colour of a track ID, the same in every frame and every run (Glasbey palette,
/// maximally distinct neighbours).
Rgb id_color(std::int64_t id);

}  // namespace mot3d::viewer
