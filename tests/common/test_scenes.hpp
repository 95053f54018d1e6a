// Small hand-built scenes with known geometry and covariances for the viewer tests.
#pragma once

#include "mot3d/scene/scene.hpp"
#include "mot3d/scene/style.hpp"

namespace mot3d::test {

/// A style that draws only what a test switches on: bird's-eye view, 10 px per metre on a
/// 200x200 image (half height 10 m), centred on the origin, x up and y to the left.
inline viewer::Style bare_style() {
  viewer::Style s;
  s.view = viewer::ViewMode::Bev;
  s.background = {10, 20, 30};
  s.ground_z_m = 0.0;
  s.points.show = false;
  s.grid.show = false;
  s.ego.show = false;
  s.hud.show = false;
  s.detections.show = false;
  s.ground_truth.show = false;
  s.tracks.labels = viewer::LabelSelection::None;
  s.tracks.heading = false;
  s.tracks.trail_frames = 0;
  s.tracks.line_width_px = 3;
  s.prediction.show = false;
  s.bev.half_height_m = 10;
  s.bev.ahead_m = 0;
  return s;
}

inline TrackReport make_track(std::int64_t id, double x, double y, double l, double w, double confidence,
                              bool high) {
  TrackReport t;
  t.id = id;
  t.category = Category::Car;
  t.box = {x, y, 0.75, l, w, 1.5, 0.0};
  t.confidence = confidence;
  t.high_confidence = high;
  t.reported = true;
  t.predicted_xy = {x, y};
  return t;
}

/// Pixel (column, row from the top) of a ground point in bare_style()'s 200x200 view.
inline double col_of(double y_m) { return 100.0 - 10.0 * y_m; }
inline double row_of(double x_m) { return 100.0 - 10.0 * x_m; }

}  // namespace mot3d::test
