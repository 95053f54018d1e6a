// What one rendered frame consists of, as plain data: geometry in the scene frame
// (metres), cameras, viewports and overlay text. Built by scene.cpp (pure C++, testable),
// drawn by renderer.cpp (VTK; vector figures through its GL2PS export).
#pragma once

#include "mot3d/scene/colormap.hpp"
#include "mot3d/scene/image.hpp"
#include "mot3d/types.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::viewer {

/// A batch of primitives drawn with one size and opacity. Paint order = layer order.
struct Layer {
  enum class Kind { Points, Lines, Triangles };
  Kind kind = Kind::Lines;
  float size_px = 1.0f;       ///< point size or line width, pixels
  float opacity = 1.0f;
  std::vector<float> xyz;     ///< 1, 2 or 3 vertices per primitive, metres
  std::vector<std::uint8_t> rgb;  ///< one colour per vertex

  std::size_t vertex_count() const { return xyz.size() / 3; }
  void add_vertex(const Eigen::Vector3d& p, Rgb c);
  void add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb c);
  void add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, Rgb color);
};

/// Text about a point or a box of the scene (track labels, ring distances, event marks).
/// LabelLayout places it beside its box in each view; without a layout the renderer draws
/// it centred above `position`.
struct Label {
  Label() = default;
  Label(const Eigen::Vector3d& at, std::string t, Rgb c, int font, bool bev = false, bool perspective = false)
      : position(at), text(std::move(t)), color(c), font_px(font), bev_only(bev), perspective_only(perspective) {}

  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string text;
  Rgb color;
  int font_px = 12;
  bool bev_only = false;          ///< hidden in perspective views
  bool perspective_only = false;  ///< hidden in bird's-eye views
  std::optional<Box3D> box;       ///< what it labels: placed around the box's outline
  double priority = 0;            ///< higher first when there is not room for all
  std::int64_t key = -1;          ///< the same thing in every frame (track ID), for stable places; -1: none
};

struct DrawList {
  std::vector<Layer> layers;
  std::vector<Label> labels;
};

struct Camera {
  bool orthographic = true;
  Eigen::Vector3d position{0, 0, 100};
  Eigen::Vector3d focal_point{0, 0, 0};
  Eigen::Vector3d view_up{1, 0, 0};
  double parallel_scale_m = 40;  ///< orthographic: half the viewport height in metres
  double view_angle_deg = 50;    ///< perspective: vertical field of view
  double near_m = 0.5, far_m = 500;
};

/// Part of the window, in [0, 1] window coordinates with (0, 0) at the bottom left.
struct Viewport {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;
};

struct View {
  Camera camera;
  Viewport viewport;
  bool bird_eye = true;
  /// Drawn in this view only: the thin leader lines from labels that LabelLayout moved
  /// away from their boxes back to the box (metres, scene frame, at the box's depth).
  Layer leader_lines;
};

/// Overlay text in a view, position in [0, 1] of that view, (0, 0) at the top left.
struct HudText {
  std::string text;
  double x = 0.01, y = 0.01;
  Rgb color{255, 255, 255};
  int font_px = 14;
  std::size_t view = 0;
  bool align_right = false;
  bool bold = false;
};

/// Colour legend for the track colouring.
struct ColorBar {
  std::string colormap = "viridis";
  std::string title;
  double min = 0, max = 1;
  std::size_t view = 0;
  int font_px = 12;
  double x = 0.9;  ///< left edge of the bar's box, fraction of the view's width (moved left in narrow views)
};

struct FrameDrawing {
  int width = 1280, height = 720;  ///< pixels
  Rgb background{18, 18, 24};
  DrawList scene;
  std::vector<View> views;
  std::vector<HudText> hud;
  std::optional<ColorBar> color_bar;
  /// The HUD text to which LabelLayout adds a line saying how many labels it left out
  /// (room for it is kept until then; reset once written).
  std::optional<std::size_t> hidden_count_hud;
};

}  // namespace mot3d::viewer
