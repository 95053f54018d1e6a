// The "trajectories" figure: a whole sequence accumulated in bird's-eye view, one panel
// each for tracks (coloured by ID), ground truth (by ID) and detections. The renderer
// draws one scene for all views, so the panels are laid side by side in the scene
// itself (shifted along the image's right axis), each with its own camera.
#include "mot3d/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mot3d::viewer {

namespace {

struct Path {
  std::vector<Eigen::Vector2d> xy;
  Box3D last;
};

Rgb category_color(Category c) {
  switch (c) {
    case Category::Car: return {110, 170, 255};
    case Category::Pedestrian: return {255, 170, 60};
    case Category::Cyclist: return {120, 230, 120};
    default: return {180, 180, 180};
  }
}

}  // namespace

FrameDrawing build_trajectories(const std::vector<FrameInput>& frames, double ground_z, const Style& style,
                                int width, int height) {
  std::map<std::int64_t, Path> tracks, gt;
  std::vector<std::pair<Eigen::Vector2d, Category>> dets;
  for (const auto& f : frames) {
    for (const TrackReport* t : shown_tracks(f, style)) {
      if (!t->reported) continue;  // the tracker's output, not every tentative tracklet
      auto& p = tracks[t->id];
      p.xy.emplace_back(t->box.x, t->box.y);
      p.last = t->box;
    }
    for (const auto& g : f.ground_truth) {
      auto& p = gt[g.id];
      p.xy.emplace_back(g.box.x, g.box.y);
      p.last = g.box;
    }
    for (const auto& d : f.detections) dets.emplace_back(Eigen::Vector2d(d.box.x, d.box.y), d.category);
  }

  // Common bounds so that the panels share one scale.
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto* m : {&tracks, &gt})
    for (const auto& [_, p] : *m)
      for (const auto& q : p.xy) grow(q);
  for (const auto& [p, _] : dets) grow(p);
  for (const auto& f : frames) grow({f.ego.x, f.ego.y});
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();

  enum class Kind { Tracks, Gt, Dets };
  std::vector<Kind> panels;
  if (!tracks.empty()) panels.push_back(Kind::Tracks);
  if (!gt.empty()) panels.push_back(Kind::Gt);
  if (!dets.empty()) panels.push_back(Kind::Dets);
  if (panels.empty()) panels.push_back(Kind::Tracks);
  const int n = static_cast<int>(panels.size());

  // BEV with x (forward) up in the image, so the image's right axis is -y.
  const double aspect = (static_cast<double>(width) / n) / height;
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double half_x = 0.5 * (hi.x() - lo.x()) + 3, half_y = 0.5 * (hi.y() - lo.y()) + 3;
  const double scale = std::max({half_x, half_y / aspect, 10.0}) * 1.1;
  const double shift = 2 * scale * aspect * 1.02;  // panel pitch in metres along -y
  const double zf = ground_z + 0.03;

  FrameDrawing d;
  d.width = width;
  d.height = height;
  d.background = style.background;
  const double grid_step = scale > 150 ? 50 : scale > 60 ? 20 : scale > 25 ? 10 : 5;

  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d off(0, -shift * i);
    const Eigen::Vector2d c = centre + off;
    View v;
    v.bird_eye = true;
    v.viewport = {static_cast<double>(i) / n, 0, static_cast<double>(i + 1) / n, 1};
    v.camera.orthographic = true;
    v.camera.focal_point = {c.x(), c.y(), ground_z};
    v.camera.position = {c.x(), c.y(), ground_z + 200};
    v.camera.view_up = {1, 0, 0};
    v.camera.parallel_scale_m = scale;
    v.camera.near_m = 1;
    v.camera.far_m = 400;
    d.views.push_back(v);

    Layer grid;
    grid.kind = Layer::Kind::Lines;
    const double gx0 = std::floor((c.x() - scale) / grid_step) * grid_step, gx1 = c.x() + scale;
    const double half_w = scale * aspect;
    const double gy0 = std::floor((c.y() - half_w) / grid_step) * grid_step, gy1 = c.y() + half_w;
    for (double x = gx0; x <= gx1; x += grid_step) grid.add_segment({x, c.y() - half_w, ground_z}, {x, c.y() + half_w, ground_z}, style.grid.color);
    for (double y = gy0; y <= gy1; y += grid_step) grid.add_segment({c.x() - scale, y, ground_z}, {c.x() + scale, y, ground_z}, style.grid.color);
    d.scene.layers.push_back(std::move(grid));

    Layer lines, marks, boxes;
    lines.kind = Layer::Kind::Lines;
    lines.size_px = 2;
    marks.kind = Layer::Kind::Points;
    marks.size_px = panels[i] == Kind::Dets ? 2.5f : 5;
    boxes.kind = Layer::Kind::Lines;
    boxes.size_px = 1;
    std::string title;
    auto draw_paths = [&](const std::map<std::int64_t, Path>& m) {
      for (const auto& [id, p] : m) {
        const Rgb col = id_color(id);
        for (std::size_t k = 1; k < p.xy.size(); ++k) {
          const auto a = p.xy[k - 1] + off, b = p.xy[k] + off;
          lines.add_segment({a.x(), a.y(), zf}, {b.x(), b.y(), zf}, col);
        }
        const auto s = p.xy.front() + off;
        marks.add_vertex({s.x(), s.y(), zf}, col);
        Box3D last = p.last;
        last.x += off.x();
        last.y += off.y();
        const auto k = box_corners(last);
        for (int e = 0; e < 4; ++e) boxes.add_segment(k[4 + e], k[4 + (e + 1) % 4], col);
      }
    };
    switch (panels[i]) {
      case Kind::Tracks:
        draw_paths(tracks);
        title = "tracks: " + std::to_string(tracks.size()) + " IDs";
        break;
      case Kind::Gt:
        draw_paths(gt);
        title = "ground truth: " + std::to_string(gt.size()) + " IDs";
        break;
      case Kind::Dets:
        for (const auto& [p, cat] : dets) marks.add_vertex({p.x() + off.x(), p.y() + off.y(), zf}, category_color(cat));
        title = "detections: " + std::to_string(dets.size());
        break;
    }
    // The ego path, thin and neutral, for reference in every panel.
    Layer ego;
    ego.kind = Layer::Kind::Lines;
    ego.size_px = 1;
    for (std::size_t k = 1; k < frames.size(); ++k) {
      const Eigen::Vector2d a = Eigen::Vector2d(frames[k - 1].ego.x, frames[k - 1].ego.y) + off;
      const Eigen::Vector2d b = Eigen::Vector2d(frames[k].ego.x, frames[k].ego.y) + off;
      ego.add_segment({a.x(), a.y(), zf}, {b.x(), b.y(), zf}, style.ego.color);
    }
    for (auto* l : {&ego, &lines, &boxes, &marks})
      if (l->vertex_count() > 0) d.scene.layers.push_back(std::move(*l));
    d.hud.push_back({title, 0.02, 0.02, style.hud.color, style.hud.font_px, static_cast<std::size_t>(i), false, true});
  }
  if (!frames.empty())
    d.hud.push_back({"frames " + std::to_string(frames.front().frame) + "-" + std::to_string(frames.back().frame) +
                         ", grid " + std::to_string(static_cast<int>(grid_step)) + " m",
                     0.02, 0.96, style.hud.color, style.hud.font_px - 2, 0, false, false});
  for (int i = 0; i < n; ++i)
    if (panels[i] == Kind::Dets)
      d.hud.push_back({"car blue, pedestrian orange, cyclist green", 0.02, 0.96, style.hud.color,
                       style.hud.font_px - 2, static_cast<std::size_t>(i), false, false});
  scale_to_resolution(d, style.dpi);
  return d;
}

}  // namespace mot3d::viewer
