// Label layout: every scene label of a frame is placed in screen space, per view, so that no
// two labels overlap and none covers the HUD, the legend, the colour bar or the edge of its
// view. Plain C++ (the cameras are projected here, as VTK projects them), so the result is
// tested without rendering. Placed labels become HudText in their view. A label with no
// room beside its box is moved farther out along the same directions and tied to the box
// by a thin leader line (View::leader_lines) that crosses no other text; labels with no
// free place at all are dropped, lowest priority first, and counted.
#pragma once

#include "mot3d/scene/draw_list.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::viewer {

/// A rectangle in pixels of one view, (0, 0) at its top left.
struct PixelRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool intersects(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const PixelRect& o) const { return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1; }
};

/// Width and height in pixels that `text` takes at `font_px` (Arial/Helvetica advance
/// widths, the renderer's font, rounded up; bold 8 % wider), one line per '\n'. Never
/// smaller than what the renderer draws, so rectangles that do not meet hold text that
/// does not meet.
std::pair<double, double> text_extent_px(const std::string& text, int font_px, bool bold = false);

/// Where `p` (scene frame, metres) lands in a view of `width` x `height` pixels, (0, 0)
/// at the top left; nullopt behind a perspective camera's near plane.
std::optional<Eigen::Vector2d> project_to_view(const Camera& camera, const Eigen::Vector3d& p, double width,
                                               double height);

/// The scene point at `depth_m` along the camera's direction of view that lands on `pixel`
/// of a `width` x `height` view: the inverse of project_to_view at that depth.
Eigen::Vector3d unproject_from_view(const Camera& camera, const Eigen::Vector2d& pixel, double depth_m, double width,
                                    double height);

/// The pixel rectangles a HUD text, or the colour bar, covers in its view: what the
/// renderer draws there (renderer.cpp places HUD lines 1.25 font sizes apart).
std::vector<PixelRect> hud_rects(const FrameDrawing& d, std::size_t view, double width, double height);

struct LayoutStats {
  int placed = 0;
  int led = 0;     ///< of the placed, those moved off their box, with a leader line
  int hidden = 0;  ///< labels with no free place in a view where they apply
};

/// Places the labels of `d` (d.scene.labels, then cleared) as HudText of their views. Keeps
/// what the previous frames chose, so that a video does not flicker: a label of the same
/// key tries last frame's place first.
class LabelLayout {
 public:
  LayoutStats layout(FrameDrawing& d);

 private:
  std::map<std::pair<std::size_t, std::int64_t>, int> last_;  ///< (view, key) -> candidate
};

}  // namespace mot3d::viewer
