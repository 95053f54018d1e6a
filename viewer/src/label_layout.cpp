#include "mot3d/scene/label_layout.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace mot3d::viewer {

namespace {

// Helvetica's advance widths (Arial has the same), per 1000 units of the em, for ' '..'~'.
constexpr std::array<int, 95> kAdvance = {
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278,   // ' ' .. '/'
    556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556,   // '0' .. '?'
    1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722, 778,  // '@' .. 'O'
    667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469, 556,   // 'P' .. '_'
    333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556, 556,   // '`' .. 'o'
    556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584};       // 'p' .. '~'

constexpr double kLineSpacing = 1.25;  // HUD lines are this many font sizes apart (renderer.cpp)
constexpr double kPadPx = 2;           // around every label: the backdrop and FreeType's rounding
constexpr double kGapPx = 3;           // between a label and its box
// Between two texts on the same line, in font sizes: less, and "0.63" and "2 Car" beside it
// read as "0.632 Car" (seen in a paper-size figure).
constexpr double kWordGap = 0.3;
// Between a label and the HUD, the legend or the colour bar, in font sizes: a label beside a
// legend line read as part of it ("... tracklet (dashed)17 Car 0.52", seen on a real frame).
constexpr double kHudGapAcross = 1.0, kHudGapAbove = 0.5;

}  // namespace

std::pair<double, double> text_extent_px(const std::string& text, int font_px, bool bold) {
  double widest = 0, line = 0;
  int lines = 1;
  for (unsigned char c : text) {
    if (c == '\n') {
      widest = std::max(widest, line);
      line = 0;
      ++lines;
      continue;
    }
    // Other bytes (UTF-8) count as the widest glyph: never narrower than drawn.
    line += (c >= 32 && c < 127) ? kAdvance[c - 32] : 1015;
  }
  widest = std::max(widest, line);
  const double w = std::ceil(widest * font_px / 1000.0 * (bold ? 1.08 : 1.0)) + 2 * kPadPx;
  const double h = std::ceil(lines * kLineSpacing * font_px) + kPadPx;
  return {w, h};
}

std::optional<Eigen::Vector2d> project_to_view(const Camera& c, const Eigen::Vector3d& p, double width,
                                               double height) {
  // VTK's camera: a right-handed view frame looking from `position` at `focal_point`, with
  // `view_up` made orthogonal to the direction of view.
  const Eigen::Vector3d forward = (c.focal_point - c.position).normalized();
  const Eigen::Vector3d right = forward.cross(c.view_up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const Eigen::Vector3d q = p - c.position;
  const double x = q.dot(right), y = q.dot(up), depth = q.dot(forward);
  const double aspect = width / height;
  double nx, ny;
  if (c.orthographic) {
    nx = x / (c.parallel_scale_m * aspect);
    ny = y / c.parallel_scale_m;
  } else {
    if (depth < c.near_m) return std::nullopt;
    const double t = std::tan(0.5 * c.view_angle_deg * M_PI / 180.0);
    nx = x / (depth * t * aspect);
    ny = y / (depth * t);
  }
  return Eigen::Vector2d(0.5 * (nx + 1) * width, 0.5 * (1 - ny) * height);
}

std::vector<PixelRect> hud_rects(const FrameDrawing& d, std::size_t view, double width, double height) {
  std::vector<PixelRect> out;
  for (std::size_t i = 0; i < d.hud.size(); ++i) {
    const HudText& h = d.hud[i];
    if (h.view != view) continue;
    std::string text = h.text;
    if (d.hidden_count_hud == i) text += "\n0000 labels hidden";  // room for the count
    const auto [w, hh] = text_extent_px(text, h.font_px, h.bold);
    // The padding of text_extent_px lies around the glyphs: before the origin and after the end.
    const double x = h.x * width, y = h.y * height - 0.5 * kPadPx;
    if (h.align_right) out.push_back({x - w + kPadPx, y, x + kPadPx, y + hh});
    else out.push_back({x - kPadPx, y, x - kPadPx + w, y + hh});
  }
  if (d.color_bar && d.color_bar->view == view) {
    // renderer.cpp: the bar at (x, 0.25) of the view, 0.09 wide and 0.5 high, its tick
    // labels beside it and its title above.
    out.push_back({(d.color_bar->x - 0.04) * width, 0.18 * height, width, 0.80 * height});
  }
  return out;
}

namespace {

// Does the segment a-b pass through the inside of r? (Liang-Barsky clipping.)
bool segment_crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const PixelRect& r) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - r.x0, r.x1 - a.x(), a.y() - r.y0, r.y1 - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;  // parallel to this edge and outside (or on) it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

Eigen::Vector2d clamp_to(const Eigen::Vector2d& p, const PixelRect& r) {
  return {std::clamp(p.x(), r.x0, r.x1), std::clamp(p.y(), r.y0, r.y1)};
}

// The pixel rectangle around what `l` labels: its box's 8 corners projected, or its anchor.
std::optional<PixelRect> outline_in_view(const Label& l, const Camera& camera, double vw, double vh) {
  std::optional<PixelRect> around;
  auto add = [&](const Eigen::Vector3d& p) {
    const auto s = project_to_view(camera, p, vw, vh);
    if (!s) return;
    if (!around) around = PixelRect{s->x(), s->y(), s->x(), s->y()};
    around->x0 = std::min(around->x0, s->x()), around->x1 = std::max(around->x1, s->x());
    around->y0 = std::min(around->y0, s->y()), around->y1 = std::max(around->y1, s->y());
  };
  if (!l.box) {
    add(l.position);
    return around;
  }
  const double c = std::cos(l.box->yaw), s = std::sin(l.box->yaw);
  for (int k = 0; k < 8; ++k) {
    const double u = (k & 1 ? 0.5 : -0.5) * l.box->l, w = (k & 2 ? 0.5 : -0.5) * l.box->w;
    const double z = (k & 4 ? 0.5 : -0.5) * l.box->h;
    add({l.box->x + c * u - s * w, l.box->y + s * u + c * w, l.box->z + z});
  }
  return around;
}

constexpr int kDirections = 8;  // above, below, right, left, then the four corners
constexpr int kRings = 4;       // ring 0 touches the box; rings 1.. are moved out, with a leader
constexpr double kMinLeaderPx = 4;  // a shorter line would only be noise beside its box

}  // namespace

Eigen::Vector3d unproject_from_view(const Camera& c, const Eigen::Vector2d& pixel, double depth_m, double width,
                                    double height) {
  const Eigen::Vector3d forward = (c.focal_point - c.position).normalized();
  const Eigen::Vector3d right = forward.cross(c.view_up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double aspect = width / height;
  const double nx = 2 * pixel.x() / width - 1, ny = 1 - 2 * pixel.y() / height;
  double x, y;
  if (c.orthographic) {
    x = nx * c.parallel_scale_m * aspect;
    y = ny * c.parallel_scale_m;
  } else {
    const double t = std::tan(0.5 * c.view_angle_deg * M_PI / 180.0);
    x = nx * depth_m * t * aspect;
    y = ny * depth_m * t;
  }
  return c.position + x * right + y * up + depth_m * forward;
}

LayoutStats LabelLayout::layout(FrameDrawing& d) {
  LayoutStats stats;
  std::vector<HudText> placed_text;
  for (std::size_t v = 0; v < d.views.size(); ++v) {
    View& view = d.views[v];
    view.leader_lines = Layer{};
    view.leader_lines.kind = Layer::Kind::Lines;
    view.leader_lines.size_px = 1.0f;
    const double vw = d.width * (view.viewport.x1 - view.viewport.x0);
    const double vh = d.height * (view.viewport.y1 - view.viewport.y0);
    if (vw < 1 || vh < 1) continue;
    // A margin at the edges: FreeType's glyphs may reach a pixel beyond the text's box.
    const PixelRect frame{kPadPx, kPadPx, vw - kPadPx, vh - kPadPx};
    std::vector<PixelRect> taken = hud_rects(d, v, vw, vh);
    const std::size_t hud_count = taken.size();  // taken[0, hud_count): the HUD; then labels
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> leaders;  // pixels, for the labels after
    const Eigen::Vector3d look = (view.camera.focal_point - view.camera.position).normalized();

    // Highest priority first; ties in the order the scene gave them.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < d.scene.labels.size(); ++i) {
      const Label& l = d.scene.labels[i];
      if ((l.bev_only && !view.bird_eye) || (l.perspective_only && view.bird_eye)) continue;
      order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return d.scene.labels[a].priority > d.scene.labels[b].priority; });

    // What each label of this view labels, projected once: a label goes first where it covers
    // no other labelled box, so that it is not read as that box's.
    std::vector<std::optional<PixelRect>> outline(d.scene.labels.size());
    std::vector<std::pair<std::size_t, PixelRect>> outlines;  // those of boxes
    for (std::size_t i : order) {
      outline[i] = outline_in_view(d.scene.labels[i], view.camera, vw, vh);
      if (d.scene.labels[i].box && outline[i]) outlines.emplace_back(i, *outline[i]);
    }

    for (std::size_t i : order) {
      const Label& l = d.scene.labels[i];
      const Eigen::Vector3d centre = l.box ? Eigen::Vector3d(l.box->x, l.box->y, l.box->z) : l.position;
      const std::optional<PixelRect>& around = outline[i];
      // What lies outside the view gets no label in it.
      if (!around || !(around->x1 >= 0 && around->x0 <= vw && around->y1 >= 0 && around->y0 <= vh)) continue;
      const auto [w, h] = text_extent_px(l.text, l.font_px);
      const PixelRect& r = *around;
      const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
      // Ring 0: above, below, right, left, then the four corners; ring k: the same places
      // moved out by k label sizes.
      const std::array<Eigen::Vector2d, kDirections> at = {
          Eigen::Vector2d(cx - 0.5 * w, r.y0 - kGapPx - h), Eigen::Vector2d(cx - 0.5 * w, r.y1 + kGapPx),
          Eigen::Vector2d(r.x1 + kGapPx, cy - 0.5 * h),      Eigen::Vector2d(r.x0 - kGapPx - w, cy - 0.5 * h),
          Eigen::Vector2d(r.x1 + kGapPx, r.y0 - kGapPx - h), Eigen::Vector2d(r.x0 - kGapPx - w, r.y0 - kGapPx - h),
          Eigen::Vector2d(r.x1 + kGapPx, r.y1 + kGapPx),     Eigen::Vector2d(r.x0 - kGapPx - w, r.y1 + kGapPx)};
      const std::array<Eigen::Vector2d, kDirections> out = {
          Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 0),  Eigen::Vector2d(-1, 0),
          Eigen::Vector2d(1, -1), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1)};
      std::array<int, kDirections * kRings> tries;
      std::iota(tries.begin(), tries.end(), 0);
      const auto memory = l.key >= 0 ? last_.find({v, l.key}) : last_.end();
      if (memory != last_.end() && memory->second < static_cast<int>(tries.size()))
        std::rotate(tries.begin(), tries.begin() + memory->second, tries.begin() + memory->second + 1);
      struct Place {
        int k;
        PixelRect rect;
        std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> leader;
      };
      // The first free place in `tries`; with `avoid_outlines`, only beside the box (ring 0) and
      // where it covers no other labelled box either, so that it is not read as that box's
      // label. Moving out for that would be worse: in a chase view the leader then ends far
      // off, beside another box.
      auto find_place = [&](bool avoid_outlines) -> std::optional<Place> {
        for (int k : tries) {
          const int ring = k / kDirections, dir = k % kDirections;
          if (avoid_outlines && ring > 0) continue;
          const Eigen::Vector2d corner =
              at[dir] + ring * Eigen::Vector2d(out[dir].x() * (0.5 * w + kGapPx), out[dir].y() * (h + kGapPx));
          const PixelRect cand{corner.x(), corner.y(), corner.x() + w, corner.y() + h};
          if (!cand.inside(frame)) continue;
          const double sep = kWordGap * l.font_px;
          const PixelRect spaced{cand.x0 - sep, cand.y0, cand.x1 + sep, cand.y1};
          const double hx = kHudGapAcross * l.font_px, hy = kHudGapAbove * l.font_px;
          const PixelRect clear_of_hud{cand.x0 - hx, cand.y0 - hy, cand.x1 + hx, cand.y1 + hy};
          bool blocked = false;
          for (std::size_t j = 0; j < taken.size() && !blocked; ++j)
            blocked = taken[j].intersects(j < hud_count ? clear_of_hud : spaced);
          if (blocked) continue;
          if (avoid_outlines && std::any_of(outlines.begin(), outlines.end(), [&](const auto& o) {
                return o.first != i && o.second.intersects(cand);
              }))
            continue;
          if (std::any_of(leaders.begin(), leaders.end(),
                          [&](const auto& s) { return segment_crosses(s.first, s.second, cand); }))
            continue;
          // Moved out: a leader from the label's nearest point to the box's outline, crossing
          // no other text.
          Place p{k, cand, std::nullopt};
          if (ring > 0) {
            const Eigen::Vector2d from = clamp_to({cx, cy}, cand), to = clamp_to(from, r);
            if ((to - from).norm() >= kMinLeaderPx) {
              if (std::any_of(taken.begin(), taken.end(), [&](const PixelRect& t) { return segment_crosses(from, to, t); }))
                continue;
              p.leader.emplace(from, to);
            }
          }
          return p;
        }
        return std::nullopt;
      };
      std::optional<Place> place = find_place(true);
      if (!place) place = find_place(false);
      if (!place) {
        ++stats.hidden;
        continue;
      }
      taken.push_back(place->rect);
      if (l.key >= 0) last_[{v, l.key}] = place->k;
      if (place->leader) {
        leaders.push_back(*place->leader);
        const double depth = std::max((centre - view.camera.position).dot(look), view.camera.near_m);
        view.leader_lines.add_segment(unproject_from_view(view.camera, place->leader->first, depth, vw, vh),
                                      unproject_from_view(view.camera, place->leader->second, depth, vw, vh), l.color);
        ++stats.led;
      }
      // Drawn as HUD text, top-left at the rectangle's corner inside the padding.
      HudText t;
      t.text = l.text;
      t.x = (place->rect.x0 + kPadPx) / vw;
      t.y = (place->rect.y0 + 0.5 * kPadPx) / vh;
      t.color = l.color;
      t.font_px = l.font_px;
      t.view = v;
      placed_text.push_back(t);
      ++stats.placed;
    }
  }
  d.scene.labels.clear();
  if (d.hidden_count_hud && *d.hidden_count_hud < d.hud.size() && stats.hidden > 0)
    d.hud[*d.hidden_count_hud].text +=
        "\n" + std::to_string(stats.hidden) + (stats.hidden == 1 ? " label hidden" : " labels hidden");
  d.hidden_count_hud.reset();  // written: no more room to keep for it
  d.hud.insert(d.hud.end(), placed_text.begin(), placed_text.end());
  return stats;
}

}  // namespace mot3d::viewer
