// Frame building: tracks, predictions, detections, ground truth, points, grid, ego and HUD
// as plain geometry. Paint order is the order layers are added below.
#include "mot3d/scene/scene.hpp"

#include "mot3d/scene/label_layout.hpp"

#include "mot3d/angles.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mot3d::viewer {

void Layer::add_vertex(const Eigen::Vector3d& p, Rgb c) {
  xyz.push_back(static_cast<float>(p.x()));
  xyz.push_back(static_cast<float>(p.y()));
  xyz.push_back(static_cast<float>(p.z()));
  rgb.push_back(c.r);
  rgb.push_back(c.g);
  rgb.push_back(c.b);
}

void Layer::add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb c) {
  add_vertex(a, c);
  add_vertex(b, c);
}

void Layer::add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, Rgb color) {
  add_vertex(a, color);
  add_vertex(b, color);
  add_vertex(c, color);
}

namespace {

constexpr double kLift = 0.03;  // metres above the ground for flat overlays (no z-fighting with the grid)

Layer make_layer(Layer::Kind kind, float size_px, float opacity = 1.0f) {
  Layer l;
  l.kind = kind;
  l.size_px = size_px;
  l.opacity = opacity;
  return l;
}

void add_dashed(Layer& layer, const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb c, double dash_m) {
  const double len = (b - a).norm();
  if (dash_m <= 0 || len <= dash_m) {
    layer.add_segment(a, b, c);
    return;
  }
  const Eigen::Vector3d dir = (b - a) / len;
  for (double t = 0; t < len; t += 2 * dash_m) layer.add_segment(a + dir * t, a + dir * std::min(t + dash_m, len), c);
}

void add_box(Layer& layer, const Box3D& b, Rgb c, double dash_m) {
  const auto k = box_corners(b);
  for (int i = 0; i < 4; ++i) {
    add_dashed(layer, k[i], k[(i + 1) % 4], c, dash_m);
    add_dashed(layer, k[4 + i], k[4 + (i + 1) % 4], c, dash_m);
    add_dashed(layer, k[i], k[4 + i], c, dash_m);
  }
}

void add_polyline(Layer& layer, const std::vector<Eigen::Vector2d>& pts, double z, Rgb c, bool closed) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % n];
    layer.add_segment({p.x(), p.y(), z}, {q.x(), q.y(), z}, c);
  }
}

void add_circle(Layer& layer, const Eigen::Vector2d& centre, double r, double z, Rgb c, int segments = 96) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    pts.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
  }
  add_polyline(layer, pts, z, c, true);
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

Eigen::Vector2d ego_forward(const EgoPose& e) { return {std::cos(e.yaw), std::sin(e.yaw)}; }

// Points coloured by height / intensity / range, tinted inside shown boxes.
struct BoxTint {
  Box3D box;
  Rgb color;
};

void add_points(DrawList& out, const pointcloud::PointCloud& cloud, const std::vector<BoxTint>& tints, double ground_z,
                const Style& style, double intensity_max) {
  const auto& ps = style.points;
  Layer layer = make_layer(Layer::Kind::Points, ps.size_px);
  const std::size_t n = cloud.size();
  layer.xyz.resize(3 * n);
  layer.rgb.resize(3 * n);
  const auto& lut = Colormap::get(ps.colormap);
  const double h_lo = ground_z + ps.height_min_m, h_span = ps.height_max_m - ps.height_min_m;

  // Tint lookup: a dense grid over the boxes' footprint so that each point tests 0-2 boxes.
  struct TintGrid {
    double x0 = 0, y0 = 0, inv_cell = 0;
    int nx = 0, ny = 0;
    std::vector<std::vector<int>> cells;
    const std::vector<int>* at(float x, float y) const {
      const int ix = static_cast<int>(std::floor((x - x0) * inv_cell));
      const int iy = static_cast<int>(std::floor((y - y0) * inv_cell));
      if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) return nullptr;
      const auto& c = cells[static_cast<std::size_t>(iy) * nx + ix];
      return c.empty() ? nullptr : &c;
    }
  } grid;
  if (ps.tint_in_boxes && ps.tint_strength > 0 && !tints.empty()) {
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    for (const auto& t : tints) {
      const double r = 0.5 * std::hypot(t.box.l, t.box.w);
      x0 = std::min(x0, t.box.x - r), x1 = std::max(x1, t.box.x + r);
      y0 = std::min(y0, t.box.y - r), y1 = std::max(y1, t.box.y + r);
    }
    const double cell = std::max({2.0, (x1 - x0) / 256, (y1 - y0) / 256});  // at most 256 x 256 cells
    grid.x0 = x0, grid.y0 = y0, grid.inv_cell = 1.0 / cell;
    grid.nx = static_cast<int>(std::ceil((x1 - x0) / cell)) + 1;
    grid.ny = static_cast<int>(std::ceil((y1 - y0) / cell)) + 1;
    grid.cells.resize(static_cast<std::size_t>(grid.nx) * grid.ny);
    for (int b = 0; b < static_cast<int>(tints.size()); ++b) {
      const auto& bx = tints[b].box;
      const double r = 0.5 * std::hypot(bx.l, bx.w);
      const int ix0 = static_cast<int>((bx.x - r - x0) / cell), ix1 = static_cast<int>((bx.x + r - x0) / cell);
      const int iy0 = static_cast<int>((bx.y - r - y0) / cell), iy1 = static_cast<int>((bx.y + r - y0) / cell);
      for (int iy = iy0; iy <= iy1; ++iy)
        for (int ix = ix0; ix <= ix1; ++ix) grid.cells[static_cast<std::size_t>(iy) * grid.nx + ix].push_back(b);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const float x = cloud.x[i], y = cloud.y[i], z = cloud.z[i];
    layer.xyz[3 * i] = x;
    layer.xyz[3 * i + 1] = y;
    layer.xyz[3 * i + 2] = z;
    Rgb c;
    switch (ps.color_by) {
      case PointColoring::Height: c = lut.at((z - h_lo) / h_span); break;
      case PointColoring::Intensity: c = lut.at(cloud.intensity[i] / intensity_max); break;
      case PointColoring::Range: c = lut.at(std::sqrt(x * x + y * y) / ps.range_max_m); break;
      case PointColoring::Solid: c = ps.solid; break;
    }
    if (const auto* cand = grid.at(x, y)) {
      for (int b : *cand) {
        const auto& bx = tints[b].box;
        const double dx = x - bx.x, dy = y - bx.y;
        const double cs = std::cos(bx.yaw), sn = std::sin(bx.yaw);
        const double u = cs * dx + sn * dy, v = -sn * dx + cs * dy;
        if (std::abs(u) <= 0.5 * bx.l && std::abs(v) <= 0.5 * bx.w && std::abs(z - bx.z) <= 0.5 * bx.h) {
          c = mix(c, tints[b].color, ps.tint_strength);
          break;
        }
      }
    }
    layer.rgb[3 * i] = c.r;
    layer.rgb[3 * i + 1] = c.g;
    layer.rgb[3 * i + 2] = c.b;
  }
  out.layers.push_back(std::move(layer));
}

double guess_intensity_max(const pointcloud::PointCloud& cloud) {
  float m = 0;
  for (float v : cloud.intensity) m = std::max(m, v);
  return m > 1.5f ? 255.0 : 1.0;
}

}  // namespace

void scale_to_resolution(FrameDrawing& d, std::optional<double> dpi) {
  const double k = dpi ? *dpi / 72.0 : std::max(1.0, d.height / 720.0);
  if (k == 1.0) return;
  for (auto& l : d.scene.layers) l.size_px = static_cast<float>(l.size_px * k);
  for (auto& l : d.scene.labels) l.font_px = static_cast<int>(std::lround(l.font_px * k));
  for (auto& h : d.hud) h.font_px = static_cast<int>(std::lround(h.font_px * k));
  if (d.color_bar) d.color_bar->font_px = static_cast<int>(std::lround(d.color_bar->font_px * k));
}

std::array<Eigen::Vector3d, 8> box_corners(const Box3D& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double hl = 0.5 * b.l, hw = 0.5 * b.w, hh = 0.5 * b.h;
  const double u[4] = {hl, hl, -hl, -hl}, v[4] = {hw, -hw, -hw, hw};
  std::array<Eigen::Vector3d, 8> k;
  for (int i = 0; i < 4; ++i) {
    const double x = b.x + c * u[i] - s * v[i], y = b.y + s * u[i] + c * v[i];
    k[i] = {x, y, b.z - hh};
    k[4 + i] = {x, y, b.z + hh};
  }
  return k;
}

std::vector<Eigen::Vector2d> covariance_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov, double k,
                                                int segments) {
  // Symmetrise, then the k-sigma contour is mean + k * V * sqrt(L) * (cos a, sin a).
  const Eigen::Matrix2d sym = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(sym);
  const Eigen::Vector2d sd = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const Eigen::Matrix2d axes = es.eigenvectors() * sd.asDiagonal() * k;
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(segments);
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * kPi * i / segments;
    pts.push_back(mean + axes * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return pts;
}

std::vector<const TrackReport*> shown_tracks(const FrameInput& in, const Style& style) {
  std::vector<const TrackReport*> out;
  if (!style.tracks.show) return out;
  for (const auto& t : in.tracks)
    if (style.tracks.which == TrackSelection::All || t.reported) out.push_back(&t);
  return out;
}

Rgb track_color(const TrackReport& t, bool have_confidence, const Style& style, const IdentityColors& identities) {
  if (style.tracks.color_by == TrackColoring::Confidence && have_confidence)
    return Colormap::get(style.tracks.colormap).at(t.confidence);
  if (style.tracks.color_by == TrackColoring::Class) return class_color(t.category);
  return identities.of(t.id);
}

void TrailBook::update(const FrameInput& in, const Style& style) {
  std::vector<std::int64_t> ids;
  for (const TrackReport* t : shown_tracks(in, style)) ids.push_back(t->id);
  // Identity colours keep clear of the fixed styles and of the background.
  identities_.update(in.frame, ids, {style.ground_truth.color, style.detections.color, style.background});
  for (const TrackReport* t : shown_tracks(in, style)) {
    auto& e = trails_[t->id];
    e.xy.emplace_back(t->box.x, t->box.y);
    while (static_cast<int>(e.xy.size()) > max_frames_ + 1) e.xy.pop_front();
    e.last_frame = in.frame;
  }
  for (auto it = trails_.begin(); it != trails_.end();)
    it = (in.frame - it->second.last_frame > max_frames_) ? trails_.erase(it) : std::next(it);
}

const std::deque<Eigen::Vector2d>& TrailBook::trail(std::int64_t id) const {
  static const std::deque<Eigen::Vector2d> none;
  const auto it = trails_.find(id);
  return it == trails_.end() ? none : it->second.xy;
}

void CameraRig::update(const EgoPose& ego, double time_s, const CameraStyle& style) {
  if (!started_) {
    started_ = true;
    framing_ = ego;
    unwrapped_yaw_ = ego.yaw;
    last_time_ = time_s;
    return;
  }
  if (style.follow == CameraFollow::Fixed) return;
  const double dt = std::max(0.0, time_s - last_time_);
  last_time_ = time_s;
  const double a = style.smoothing_s <= 0 ? 1.0 : 1.0 - std::exp(-dt / style.smoothing_s);
  framing_.x += a * (ego.x - framing_.x);
  framing_.y += a * (ego.y - framing_.y);
  framing_.z += a * (ego.z - framing_.z);
  unwrapped_yaw_ += a * wrap_angle(ego.yaw - unwrapped_yaw_);  // shortest way round, no 2*pi jumps
  framing_.yaw = unwrapped_yaw_;
}

double estimate_ground_z(const std::vector<FrameInput>& frames, const pointcloud::PointCloud* cloud) {
  std::vector<double> bottoms;
  const std::size_t window = std::min(frames.size(), static_cast<std::size_t>(kGroundWindowFrames));
  for (std::size_t i = 0; i < window; ++i) {
    const FrameInput& f = frames[i];
    for (const auto& g : f.ground_truth) bottoms.push_back(g.box.z - 0.5 * g.box.h);
    for (const auto& t : f.tracks) bottoms.push_back(t.box.z - 0.5 * t.box.h);
    for (const auto& d : f.detections) bottoms.push_back(d.box.z - 0.5 * d.box.h);
  }
  if (!bottoms.empty()) {
    std::nth_element(bottoms.begin(), bottoms.begin() + bottoms.size() / 2, bottoms.end());
    return bottoms[bottoms.size() / 2];
  }
  if (cloud && !cloud->empty()) {
    // The road is the densest horizontal layer below the sensor within 30 m.
    std::vector<int> bins(60, 0);  // 10 cm bins from -6 m to 0 m
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const float x = cloud->x[i], y = cloud->y[i], z = cloud->z[i];
      if (z >= 0 || z < -6 || x * x + y * y > 900) continue;
      ++bins[static_cast<std::size_t>((z + 6.0f) * 10.0f)];
    }
    const auto best = std::max_element(bins.begin(), bins.end());
    if (*best > 0) return -6.0 + 0.1 * (best - bins.begin()) + 0.05;
  }
  return -1.65;
}

std::vector<View> make_views(const Style& style, const EgoPose& framing, double ground_z, int width, int height) {
  std::vector<View> views;
  const Eigen::Vector2d pos(framing.x, framing.y);
  const Eigen::Vector2d fwd = ego_forward(framing);
  auto bev = [&](Viewport vp) {
    View v;
    v.bird_eye = true;
    v.viewport = vp;
    const Eigen::Vector2d f = style.bev.rotate_with_ego ? fwd : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d c = pos + f * style.bev.ahead_m;
    v.camera.orthographic = true;
    v.camera.focal_point = {c.x(), c.y(), ground_z};
    v.camera.position = {c.x(), c.y(), ground_z + 200};
    v.camera.view_up = {f.x(), f.y(), 0};
    v.camera.parallel_scale_m = style.bev.half_height_m;
    v.camera.near_m = 1;
    v.camera.far_m = 400;
    views.push_back(v);
  };
  auto chase = [&](Viewport vp) {
    View v;
    v.bird_eye = false;
    v.viewport = vp;
    const Eigen::Vector2d eye = pos - fwd * style.chase.behind_m;
    const Eigen::Vector2d look = pos + fwd * style.chase.look_ahead_m;
    v.camera.orthographic = false;
    v.camera.position = {eye.x(), eye.y(), ground_z + style.chase.above_m};
    v.camera.focal_point = {look.x(), look.y(), ground_z};
    v.camera.view_up = {0, 0, 1};
    v.camera.view_angle_deg = style.chase.view_angle_deg;
    v.camera.near_m = 0.5;
    v.camera.far_m = 300;
    views.push_back(v);
  };
  (void)width;
  (void)height;
  switch (style.view) {
    case ViewMode::Bev: bev({0, 0, 1, 1}); break;
    case ViewMode::Chase: chase({0, 0, 1, 1}); break;
    case ViewMode::Both:
      bev({0, 0, 0.5, 1});
      chase({0.5, 0, 1, 1});
      break;
  }
  return views;
}

namespace {

// The builders of build_frame, one per layer of the picture. Each appends to the drawing;
// `ShownTracks` carries the tracks drawn this frame and their colours to all of them.
// A track's label from style.tracks.label_fields; the short form for small panels
// ("12 Ped 0.93"). A name given by the input (nuScenes tracking_id) replaces id and class.
std::string label_text(const TrackReport& t, const FrameInput& in, const Style& style) {
  const bool brief = style.tracks.label_short;
  std::string out;
  auto part = [&](const std::string& x) { out += (out.empty() ? "" : " ") + x; };
  std::string name;
  if (in.track_names)
    if (const auto n = in.track_names->find(t.id); n != in.track_names->end()) name = n->second;
  for (LabelField f : style.tracks.label_fields) {
    switch (f) {
      case LabelField::Id:
        if (name.empty()) part(std::to_string(t.id));
        break;
      case LabelField::Class:
        if (name.empty()) part(std::string(to_string(t.category)).substr(0, brief ? 3 : std::string::npos));
        break;
      case LabelField::Confidence:
        if (in.tracks_have_confidence) part(fixed(t.confidence, 2));
        break;
      case LabelField::Speed:
        if (in.tracks_have_prediction) part(fixed(t.v(), 1) + (brief ? "" : " m/s"));
        break;
    }
    if (f == LabelField::Id && !name.empty()) part(name);
  }
  return out;
}

struct ShownTracks {
  std::vector<const TrackReport*> tracks;
  std::vector<Rgb> colors;
  int high = 0, low = 0;  ///< counted by add_track_boxes, shown by the HUD
};

// Ground grid, fixed in the scene (snapped to the spacing) so it never slides; range rings
// around the ego.
void add_grid(DrawList& out, const FrameInput& in, const EgoPose& framing, double ground_z, const Style& style) {
  const Eigen::Vector2d ego_xy(in.ego.x, in.ego.y);
  if (style.grid.show && style.grid.spacing_m > 0 && style.grid.extent_m > 0) {
    Layer grid = make_layer(Layer::Kind::Lines, 1.0f);
    const double s = style.grid.spacing_m, e = style.grid.extent_m;
    const double x0 = std::floor((framing.x - e) / s) * s, x1 = std::ceil((framing.x + e) / s) * s;
    const double y0 = std::floor((framing.y - e) / s) * s, y1 = std::ceil((framing.y + e) / s) * s;
    for (double x = x0; x <= x1 + 1e-9; x += s) grid.add_segment({x, y0, ground_z}, {x, y1, ground_z}, style.grid.color);
    for (double y = y0; y <= y1 + 1e-9; y += s) grid.add_segment({x0, y, ground_z}, {x1, y, ground_z}, style.grid.color);
    if (style.grid.ring_spacing_m > 0) {
      const Eigen::Vector2d diag = Eigen::Rotation2Dd(in.ego.yaw + kPi / 4) * Eigen::Vector2d(1, 0);
      for (double r = style.grid.ring_spacing_m; r <= style.grid.ring_max_m + 1e-9; r += style.grid.ring_spacing_m) {
        add_circle(grid, ego_xy, r, ground_z, style.grid.ring_color);
        if (style.grid.ring_labels) {
          const Eigen::Vector2d p = ego_xy + diag * r;
          Label l{{p.x(), p.y(), ground_z}, fixed(r, 0) + " m", style.grid.ring_color, 11, true, false};
          l.priority = -1e6;  // the first to go when tracks need the room
          out.labels.push_back(std::move(l));
        }
      }
    }
    out.layers.push_back(std::move(grid));
  }

}

// Trails: older positions fade towards the background.
void add_trails(DrawList& out, const ShownTracks& shown, const TrailBook& trails, double zf, const Style& style) {
  const auto& tracks = shown.tracks;
  const auto& colors = shown.colors;
  if (style.tracks.trail_frames > 0 && !tracks.empty()) {
    Layer trail = make_layer(Layer::Kind::Lines, style.tracks.trail_width_px);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const auto& xy = trails.trail(tracks[i]->id);
      for (std::size_t j = 1; j < xy.size(); ++j) {
        const double age = static_cast<double>(xy.size() - j) / (style.tracks.trail_frames + 1);
        trail.add_segment({xy[j - 1].x(), xy[j - 1].y(), zf}, {xy[j].x(), xy[j].y(), zf},
                          mix(colors[i], style.background, 0.75 * age));
      }
    }
    out.layers.push_back(std::move(trail));
  }

}

// Detections and ground truth: fixed styles, no confidence.
void add_inputs(DrawList& out, const FrameInput& in, const Style& style) {
  if (style.detections.show && !in.detections.empty()) {
    Layer det = make_layer(Layer::Kind::Lines, style.detections.line_width_px);
    for (const auto& x : in.detections) add_box(det, x.box, style.detections.color, 0);
    out.layers.push_back(std::move(det));
  }
  if (style.ground_truth.show && !in.ground_truth.empty()) {
    Layer gt = make_layer(Layer::Kind::Lines, style.ground_truth.line_width_px);
    for (const auto& g : in.ground_truth) add_box(gt, g.box, style.ground_truth.color, 0);
    out.layers.push_back(std::move(gt));
  }

}

// Predicted position for the next frame with its 1/2/3-sigma ellipses (from the exported
// 2x2 position block of the predicted covariance).
void add_predictions(DrawList& out, const FrameInput& in, const ShownTracks& shown, double zf, const Style& style) {
  const auto& tracks = shown.tracks;
  const auto& colors = shown.colors;
  if (style.prediction.show && in.tracks_have_prediction && !tracks.empty()) {
    Layer ell = make_layer(Layer::Kind::Lines, style.prediction.line_width_px);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const TrackReport& t = *tracks[i];
      if (!t.predicted_cov_xy.allFinite() || !t.predicted_xy.allFinite()) continue;
      for (std::size_t k = 0; k < style.prediction.sigmas.size(); ++k) {
        const Rgb c = mix(colors[i], style.background, std::min(0.9, style.prediction.fade_per_sigma * k));
        add_polyline(ell, covariance_ellipse(t.predicted_xy, t.predicted_cov_xy, style.prediction.sigmas[k]), zf, c,
                     true);
      }
      if (style.prediction.line_to_prediction)
        ell.add_segment({t.box.x, t.box.y, zf}, {t.predicted_xy.x(), t.predicted_xy.y(), zf}, colors[i]);
    }
    out.layers.push_back(std::move(ell));
  }

}

// Boxes: high-confidence solid, low-confidence dashed; heading line on the top face; labels.
void add_track_boxes(DrawList& out, const FrameInput& in, ShownTracks& shown, const Style& style) {
  const auto& tracks = shown.tracks;
  const auto& colors = shown.colors;
  int& high = shown.high;
  int& low = shown.low;
  if (!tracks.empty()) {
    Layer box = make_layer(Layer::Kind::Lines, style.tracks.line_width_px);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const TrackReport& t = *tracks[i];
      const bool is_high = t.high_confidence || !in.tracks_have_confidence;
      (is_high ? high : low)++;
      add_box(box, t.box, colors[i], is_high ? 0 : style.tracks.low_dash_m);
      if (style.tracks.heading) {
        const Eigen::Vector3d top(t.box.x, t.box.y, t.box.z + 0.5 * t.box.h);
        const Eigen::Vector3d f(std::cos(t.box.yaw), std::sin(t.box.yaw), 0);
        box.add_segment(top, top + f * (0.5 * t.box.l + std::min(1.0, 0.25 * t.box.l)), colors[i]);
      }
      if (style.tracks.labels == LabelSelection::All || (style.tracks.labels == LabelSelection::High && is_high)) {
        // Placed beside the box in each view by LabelLayout; what matters most keeps its
        // label when there is no room for all: high confidence, then confidence, nearness.
        Label l{{t.box.x, t.box.y, t.box.z + 0.5 * t.box.h + 0.4}, label_text(t, in, style), colors[i],
                style.tracks.label_font_px};
        l.box = t.box;
        l.key = t.id;
        const double dist = std::hypot(t.box.x - in.ego.x, t.box.y - in.ego.y);
        l.priority = (is_high ? 1000.0 : 0.0) + 100.0 * t.confidence - 0.1 * dist;
        out.labels.push_back(std::move(l));
      }
    }
    out.layers.push_back(std::move(box));
  }

}

// The ego vehicle: a see-through roof and its outline with a forward chevron.
void add_ego(DrawList& out, const FrameInput& in, double ground_z, const Style& style) {
  const Eigen::Vector2d ego_xy(in.ego.x, in.ego.y);
  if (style.ego.show) {
    Box3D e;
    const Eigen::Vector2d c = ego_xy + ego_forward(in.ego) * style.ego.offset_x_m;
    e.x = c.x(), e.y = c.y(), e.z = ground_z + 0.5 * style.ego.height_m;
    e.l = style.ego.length_m, e.w = style.ego.width_m, e.h = style.ego.height_m, e.yaw = in.ego.yaw;
    const auto k = box_corners(e);
    // Opaque by default: the colour is already mixed with the background, and one
    // translucent object sends every view through VTK's translucency pass each frame.
    Layer fill = make_layer(Layer::Kind::Triangles, 1.0f, static_cast<float>(style.ego.opacity));
    const Rgb body = mix(style.ego.color, style.background, 0.55);
    fill.add_triangle(k[4], k[5], k[6], body);
    fill.add_triangle(k[4], k[6], k[7], body);
    out.layers.push_back(std::move(fill));
    Layer outline = make_layer(Layer::Kind::Lines, 1.5f);
    add_box(outline, e, style.ego.color, 0);
    const Eigen::Vector3d nose = 0.5 * (k[4] + k[5]);
    outline.add_segment(nose, 0.5 * (k[4] + k[7]), style.ego.color);  // chevron pointing forward
    outline.add_segment(nose, 0.5 * (k[5] + k[6]), style.ego.color);
    out.layers.push_back(std::move(outline));
  }

}

// Text over the views: frame and counts, view names, legend, colour bar.
void add_hud(FrameDrawing& d, const FrameInput& in, const ShownTracks& shown, const Style& style) {
  const int high = shown.high, low = shown.low;
  if (style.hud.show) {
    const int fs = style.hud.font_px;
    char head[160];
    std::snprintf(head, sizeof head, "frame %06lld   t = %.2f s", static_cast<long long>(in.frame), in.time);
    std::vector<std::string> parts;  // only what the sequence has, so the line does not jump around
    if (in.sequence_has_tracks)
      parts.push_back(in.tracks_have_confidence
                          ? "tracklets: " + std::to_string(high) + " high, " + std::to_string(low) + " low"
                          : "tracks: " + std::to_string(high));
    if (in.sequence_has_detections) parts.push_back("detections: " + std::to_string(in.detections.size()));
    if (in.sequence_has_ground_truth) parts.push_back("ground truth: " + std::to_string(in.ground_truth.size()));
    if (in.points) parts.push_back("points: " + std::to_string(in.points->size()));
    // Wrapped to the first view's width (at the size the fonts will have after
    // scale_to_resolution), so that the HUD never runs over the view's edge.
    const double k = style.dpi ? *style.dpi / 72.0 : std::max(1.0, d.height / 720.0);
    const double room = d.views.empty() ? d.width : 0.97 * d.width * (d.views[0].viewport.x1 - d.views[0].viewport.x0);
    const int scaled = static_cast<int>(std::lround(fs * k));
    std::string counts, line;
    for (const auto& p : parts) {
      const std::string longer = line.empty() ? p : line + "   " + p;
      if (!line.empty() && text_extent_px(longer, scaled, true).first > room) {
        counts += (counts.empty() ? "" : "\n") + line;
        line = p;
      } else {
        line = longer;
      }
    }
    if (!line.empty()) counts += (counts.empty() ? "" : "\n") + line;
    d.hidden_count_hud = d.hud.size();
    d.hud.push_back({std::string(head) + "\n" + counts, 0.015, 0.015, style.hud.color, fs, 0, false, true});
    for (std::size_t v = 0; v < d.views.size(); ++v)
      d.hud.push_back({d.views[v].bird_eye ? "bird's-eye view" : "chase view", 0.985, 0.015, style.hud.color,
                       fs - 2, v, true, false});
    if (style.hud.legend) {
      double y = 0, step = 0.035;
      auto line = [&](const std::string& s, Rgb c) {
        d.hud.push_back({s, 0.015, y, c, fs - 3, 0, false, false});
        y += step;
      };
      const bool by_confidence = style.tracks.color_by == TrackColoring::Confidence && in.tracks_have_confidence;
      const Rgb mid = by_confidence ? Colormap::get(style.tracks.colormap).at(0.75) : style.hud.color;
      std::vector<std::pair<std::string, Rgb>> items;
      if (in.sequence_has_tracks && style.tracks.show && style.tracks.color_by == TrackColoring::Class)
        for (Category c : {Category::Car, Category::Pedestrian, Category::Cyclist})
          items.push_back({std::string("____  ") + to_string(c), class_color(c)});
      if (in.sequence_has_tracks && style.tracks.show && !by_confidence && style.tracks.color_by != TrackColoring::Class)
        items.push_back({"colour = track identity", style.hud.color});
      if (in.sequence_has_tracks && style.tracks.show) {
        items.push_back({"____  high-confidence tracklet (solid)", mid});
        if (in.tracks_have_confidence) items.push_back({"_ _ _  low-confidence tracklet (dashed)", mid});
        if (in.tracks_have_prediction && style.prediction.show) {
          std::string sig;
          for (double k : style.prediction.sigmas) sig += (sig.empty() ? "" : "/") + fixed(k, k == std::floor(k) ? 0 : 1);
          items.push_back({"( )  predicted position, " + sig + " sigma", mid});
        }
      }
      if (in.sequence_has_detections && style.detections.show) items.push_back({"____  detections", style.detections.color});
      if (in.sequence_has_ground_truth && style.ground_truth.show)
        items.push_back({"____  ground truth", style.ground_truth.color});
      // One line apart at the size the fonts will have (never closer than 3.5 % of the view).
      const double view_h = d.views.empty() ? d.height : d.height * (d.views[0].viewport.y1 - d.views[0].viewport.y0);
      step = std::max(0.035, (text_extent_px("Ag", static_cast<int>(std::lround((fs - 3) * k))).second + 1) / view_h);
      y = 0.985 - step * items.size();
      for (const auto& [text, c] : items) line(text, c);
    }
    if (style.hud.color_bar && style.tracks.color_by == TrackColoring::Confidence && in.tracks_have_confidence &&
        style.tracks.show && in.sequence_has_tracks) {
      ColorBar bar;
      bar.colormap = style.tracks.colormap;
      bar.title = "confidence";
      bar.view = d.views.size() - 1;
      bar.font_px = fs - 3;
      // Far enough from the right edge that the title (centred over the 0.09-wide box) fits.
      const View& bv = d.views[bar.view];
      const double bar_vw = d.width * (bv.viewport.x1 - bv.viewport.x0);
      const double title_px = text_extent_px(bar.title, static_cast<int>(std::lround(bar.font_px * k)), true).first;
      bar.x = std::min(0.9, 1.0 - 0.045 - (0.5 * title_px + 4) / bar_vw);
      d.color_bar = bar;
    }
  }
}

}  // namespace

FrameDrawing build_frame(const FrameInput& in, const TrailBook& trails, const EgoPose& framing, double ground_z,
                         const Style& style, int width, int height) {
  FrameDrawing d;
  d.width = width;
  d.height = height;
  d.background = style.background;
  d.views = make_views(style, framing, ground_z, width, height);
  const double zf = ground_z + kLift;

  ShownTracks shown;
  shown.tracks = shown_tracks(in, style);
  std::vector<BoxTint> tints;
  for (const TrackReport* t : shown.tracks) {
    shown.colors.push_back(track_color(*t, in.tracks_have_confidence, style, trails.identities()));
    tints.push_back({t->box, shown.colors.back()});
  }
  add_grid(d.scene, in, framing, ground_z, style);
  if (in.points && style.points.show) {
    const double imax = style.points.intensity_max.value_or(guess_intensity_max(*in.points));
    add_points(d.scene, *in.points, tints, ground_z, style, imax);
  }
  add_trails(d.scene, shown, trails, zf, style);
  add_inputs(d.scene, in, style);
  add_predictions(d.scene, in, shown, zf, style);
  add_track_boxes(d.scene, in, shown, style);
  add_ego(d.scene, in, ground_z, style);
  add_hud(d, in, shown, style);
  scale_to_resolution(d, style.dpi);
  return d;
}

}  // namespace mot3d::viewer
