// Vector figures: the bird's-eye views of a FrameDrawing as SVG, projected exactly like the
// raster renderer's orthographic cameras (same framing, same colours), for papers.
#pragma once

#include "mot3d/viewer/draw_list.hpp"

#include <string>

namespace mot3d::viewer {

/// SVG text of the drawing's bird's-eye views (perspective views are skipped).
/// Points are drawn as small squares; `max_points` caps them (evenly subsampled).
std::string drawing_to_svg(const FrameDrawing& drawing, std::size_t max_points = 30000);
/// Writes it atomically.
void write_svg(const std::string& path, const FrameDrawing& drawing, std::size_t max_points = 30000);

}  // namespace mot3d::viewer
