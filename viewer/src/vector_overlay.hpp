// What VTK's GL2PS exporter turns into vectors on the OpenGL2 backend: 2D items only
// (Context2D drawing, text). 3D actors always end up in its raster background. So for a
// vector export the scene's lines and triangles (and points with --points-vector) are
// projected here with the view's own camera, clipped to the view, and drawn as a
// Context2D item in that view; the 3D actors they replace are hidden meanwhile.
#pragma once

#include "mot3d/scene/draw_list.hpp"

#include <vtkContextItem.h>

#include <optional>
#include <vector>

class vtkCamera;
class vtkMatrix4x4;

namespace mot3d::viewer::detail {

class VectorOverlay : public vtkContextItem {
 public:
  static VectorOverlay* New();
  vtkTypeMacro(VectorOverlay, vtkContextItem);

  /// Projects a layer's vertices (xyz metres, rgb per vertex) with `camera_to_clip` (VTK's composite projection, row-major) into
  /// a view of `width` x `height` pixels. Opacity is mixed with `background` beforehand
  /// (transparency breaks GL2PS's PDF output). Points: every `step`-th vertex only.
  void add_layer(Layer::Kind kind, const float* xyz, const std::uint8_t* rgb, std::size_t vertices, float size_px,
                 float opacity, vtkMatrix4x4* camera_to_clip, int width, int height, Rgb background,
                 std::size_t step);
  /// A vertical colour bar with ticks every 0.2 of the range (replaces vtkScalarBarActor,
  /// whose bar is a texture, hence raster, in GL2PS output).
  /// `origin_x/y`: the view's lower-left pixel in the window, added to text positions
  /// because GL2PS places Context2D text relative to the window, not the view (VTK 9.1).
  void set_color_bar(const ColorBar& bar, Rgb text_color, int width, int height, int origin_x, int origin_y);
  /// Fills the view with its background first (SVG: GL2PS writes no raster image there).
  void set_background(Rgb color, int width, int height) { background_ = Bg{color, width, height}; }
  std::size_t primitives() const;

  bool Paint(vtkContext2D* painter) override;

 private:
  VectorOverlay() = default;
  struct Batch {  // one colour and size of one layer: drawn in order, layer by layer
    Layer::Kind kind;
    float size_px;
    Rgb color;
    std::vector<float> xy;         ///< points, segment pairs, or polygon vertices
    std::vector<int> polygon_size; ///< Triangles: vertices per clipped polygon
  };
  std::vector<Batch> batches_;
  struct Bar {
    ColorBar bar;
    Rgb text;
    int width = 0, height = 0, origin_x = 0, origin_y = 0;
  };
  std::vector<Bar> bars_;
  struct Bg {
    Rgb color;
    int width, height;
  };
  std::optional<Bg> background_;
};

}  // namespace mot3d::viewer::detail
