// Draws a FrameDrawing with VTK on a headless GL context (OSMesa by default, EGL with
// -DMOT3D_GL=EGL) and reads the pixels back. No X server or DISPLAY is involved.
#pragma once

#include "mot3d/scene/draw_list.hpp"
#include "mot3d/scene/image.hpp"
#include "mot3d/viewer/page.hpp"
#include "mot3d/media/pdf_finish.hpp"

#include <memory>
#include <string>

namespace mot3d::viewer {

enum class VectorFormat { Pdf, Svg, Eps };
/// "pdf", "svg", "eps"; throws std::invalid_argument otherwise.
VectorFormat vector_format_from_string(const std::string& s);
const char* extension(VectorFormat f);  ///< ".pdf", ".svg", ".eps"

/// How export_vector() writes a page with VTK's GL2PS exporter. Lines, polygons and text
/// are always vectors; 2D overlays (HUD, legend, colour bar, plots) too.
struct VectorOptions {
  /// false: the point layers are rasterised into one image inside the page (small files);
  /// true: every point is a vector primitive, evenly subsampled to `point_budget`.
  /// SVG is always true: GL2PS (as Debian builds it) writes no raster image into SVG.
  bool points_as_vectors = false;
  std::size_t point_budget = 30000;
  /// EPS only: text as outlines (looks the same everywhere, not searchable). Otherwise
  /// text is text in the base-14 Helvetica/Times fonts (metric-compatible with the
  /// Arial/Times of the raster output), embedded in PDF as URW's Nimbus Sans/Roman. Not for PDF:
  /// VTK 9.1 then writes references to undefined ExtGState objects (an invalid file).
  bool text_as_paths = false;
  std::string title = "mot3d";
  /// PDF only: the page's physical size and the fonts embedded (pdf_finish.hpp).
  PdfFinish pdf;
};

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
  /// The same into `into`, reusing its buffer (a video's frames: no allocation per frame).
  void read_back(Image& into);
  /// draw() then read_back().
  Image render(const FrameDrawing& drawing) {
    draw(drawing);
    return read_back();
  }
  /// Renders a page of panels (frames, plots, page text).
  void draw(const Page& page);
  /// Writes the last draw() as a vector file, atomically (temporary name, then rename).
  /// It renders again, with point layers subsampled when they become vectors: call
  /// read_back() before it when the pixels are wanted too.
  void export_vector(const std::string& path, VectorFormat format, const VectorOptions& options);

  /// Opaque point layers of a single frame (draw(FrameDrawing)) are drawn by PointSplat,
  /// on the CPU, and handed to GL as colour and depth before the rest of the scene: the same
  /// pixels as GL's points up to rounding at pixel edges, at a fraction of a software GL's
  /// cost. Off: GL draws them. Pages (figures) and vector exports always draw through GL.
  void set_point_splatting(bool on);

  /// Which GL context is in use, e.g. "OSMesa (software, Mesa llvmpipe)".
  std::string context_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mot3d::viewer
