// Draws a FrameDrawing with VTK on a headless GL context (OSMesa by default, EGL with
// -DMOT3D_GL=EGL) and reads the pixels back. No X server or DISPLAY is involved.
#pragma once

#include "mot3d/viewer/draw_list.hpp"
#include "mot3d/viewer/image.hpp"

#include <memory>
#include <string>

namespace mot3d::viewer {

class Renderer {
 public:
  /// Creates the GL context; throws std::runtime_error with the reason if none can be made.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders into the off-screen framebuffer (resizing it to the drawing's size).
  void draw(const FrameDrawing& drawing);
  /// Pixels of the last draw(), top row first.
  Image read_back();
  /// draw() then read_back().
  Image render(const FrameDrawing& drawing) {
    draw(drawing);
    return read_back();
  }
  /// Which GL context is in use, e.g. "OSMesa (software, Mesa llvmpipe)".
  std::string context_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mot3d::viewer
