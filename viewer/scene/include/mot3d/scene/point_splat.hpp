// A software rasteriser for opaque point layers. A 120k-point cloud drawn in two views cost
// about half of a frame in a software GL (llvmpipe sets up every point on the main thread,
// then rasterises it); drawing the same squares here, into a colour and a depth buffer that
// the renderer then hands to GL before the rest of the scene, costs a few milliseconds.
// It follows OpenGL's rule for points without smoothing or multisampling: a point of size s
// at window position (x, y), snapped to 1/256 pixel as rasterisers do, covers the pixels
// whose centres lie in [x - s/2, x + s/2) x [y - s/2, y + s/2); a point whose centre lies
// outside the clip volume draws nothing; the
// depth test keeps the nearer fragment, the later one on a tie (VTK's GL_LEQUAL).
#pragma once

#include "mot3d/scene/draw_list.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mot3d::viewer {

class PointSplat {
 public:
  /// Starts a frame of `width` x `height` pixels: every pixel `background`, every depth 1
  /// (the far plane). The buffers are kept from frame to frame (no allocation per frame).
  void clear(int width, int height, Rgb background);

  /// Draws the points of `layer` (a Points layer; its size_px, at least one pixel) seen
  /// through `world_to_clip` (world metres to OpenGL clip coordinates, applied as M * p)
  /// into the pixel rectangle at (`x0`, `y0`) of `w` x `h` pixels, GL window coordinates
  /// (origin at the bottom left). Pixels outside the rectangle are never written.
  void draw(const Layer& layer, const Eigen::Matrix4d& world_to_clip, int x0, int y0, int w, int h);

  /// After the frame's last draw(): fills rgba(), depth() and at(), and leaves the drawing
  /// buffer cleared for the next frame of the same size and background.
  void finish();

  int width() const { return width_; }
  int height() const { return height_; }
  /// width * height pixels of R, G, B, A (255) bytes in memory order, rows bottom to top
  /// (GL's order), as of the last finish().
  const std::vector<std::uint32_t>& rgba() const { return rgba_; }
  /// width * height window depths in [0, 1], rows bottom to top, as of the last finish().
  const std::vector<float>& depth() const { return depth_; }
  /// The colour at column x, row y (from the bottom), as of the last finish().
  Rgb at(int x, int y) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint64_t> pixels_;  // depth bits << 32 | RGBA word
  std::uint64_t empty_ = 0;            // a cleared pixel
  bool cleared_ = false;               // pixels_ holds only empty_
  std::vector<std::uint32_t> rgba_;
  std::vector<float> depth_;
};

}  // namespace mot3d::viewer
