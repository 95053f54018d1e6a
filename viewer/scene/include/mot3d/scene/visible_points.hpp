// The points of a cloud that a depth-tested raster of one view can show. A 120k-point cloud
// drawn in two views costs most of a frame in a software GL (llvmpipe sets up every point);
// most of them fall outside the view or behind a nearer point that covers exactly the same
// pixels. Dropping those beforehand changes no pixel: a point of size s covers the pixels
// whose centres lie in its s x s square (OpenGL's rule for non-smooth points), so two points
// whose squares start and end in the same pixel rows and columns cover the same pixels, and
// the depth test shows the nearer of them (the later on a tie: VTK's GL_LEQUAL).
#pragma once

#include "mot3d/scene/draw_list.hpp"

#include <cstdint>
#include <vector>

namespace mot3d::viewer {

class VisiblePoints {
 public:
  /// Writes into `out` (a Points layer of `points`' size and opacity) the vertices of
  /// `points` that a `width` x `height` view through `camera` can show, in their order.
  /// Points whose square lies within 1/64 pixel of deciding another pixel, points whose
  /// centre lies outside the view and layers that are not opaque are kept as they are:
  /// float rounding in the GL and its clipping rule must not change what is drawn.
  void select(const Layer& points, const Camera& camera, int width, int height, Layer& out);

 private:
  // Per cell (first covered column and row, and how many): generation stamp and winner;
  // reused from frame to frame so that nothing is cleared or allocated per frame.
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> winner_;
  std::vector<float> depth_;
  std::vector<std::uint8_t> keep_;
  std::uint32_t generation_ = 0;
};

}  // namespace mot3d::viewer
