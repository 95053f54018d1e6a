// The compiled-in colormap tables (generated colormaps_data.cpp).
#pragma once

#include "mot3d/scene/image.hpp"

#include <array>
#include <string>
#include <vector>

namespace mot3d::viewer::detail {

struct ColormapData {
  std::string name;
  std::array<Rgb, 256> lut;
};
const std::vector<ColormapData>& colormap_data();

}  // namespace mot3d::viewer::detail
