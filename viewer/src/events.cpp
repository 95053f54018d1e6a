// Event marks: which frames have which association events, and their geometry.
#include "mot3d/scene/events.hpp"

#include "mot3d/angles.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::viewer {

const NameTable<MarkKind>& mark_kind_names() {
  const auto& f = failure_kind_names();
  static const NameTable<MarkKind> t{{name_in(f, FailureKind::IdSwitch), MarkKind::IdSwitch},
                                     {name_in(f, FailureKind::Fragmentation), MarkKind::Fragmentation},
                                     {name_in(f, FailureKind::FalsePositive), MarkKind::FalsePositive},
                                     {name_in(f, FailureKind::Miss), MarkKind::Miss},
                                     {"merge", MarkKind::Merge},
                                     {"termination", MarkKind::Termination},
                                     {"birth", MarkKind::Birth}};
  return t;
}

std::string mark_name(MarkKind k) { return display_name(name_in(mark_kind_names(), k)); }

Rgb mark_color(MarkKind k, const EventStyle& s) {
  switch (k) {
    case MarkKind::IdSwitch: return s.id_switch;
    case MarkKind::Fragmentation: return s.fragmentation;
    case MarkKind::FalsePositive: return s.false_positive;
    case MarkKind::Miss: return s.miss;
    case MarkKind::Merge: return s.merge;
    case MarkKind::Termination: return s.termination;
    case MarkKind::Birth: return s.birth;
  }
  return s.birth;
}

namespace {

std::optional<Box3D> traced_box(const FrameTrace& f, std::int64_t id) {
  for (const auto& t : f.tracklets)
    if (t.id == id) return t.predicted_box;
  return std::nullopt;
}

bool traced_high(const FrameTrace& f, std::int64_t id) {
  for (const auto& t : f.tracklets)
    if (t.id == id) return t.high;
  return false;
}

}  // namespace

EventMarks marks_from_trace(const std::vector<io::TracedFrame>& trace, const std::string& sequence, bool lifecycle) {
  EventMarks out;
  for (const auto& tf : trace) {
    if (!sequence.empty() && tf.sequence != sequence) continue;
    const FrameTrace& f = tf.trace;
    for (const auto& d : f.decisions) {
      EventMark m;
      if (d.event == TraceEvent::Merge) {
        // The low tracklet is the one that was lost (old), the high one its re-detection.
        std::int64_t old_id = d.other_id, new_id = d.track_id;
        if (traced_high(f, old_id) && !traced_high(f, new_id)) std::swap(old_id, new_id);
        m.kind = MarkKind::Merge;
        m.track_ids = {old_id, new_id};
        m.trace_boxes = {traced_box(f, old_id), traced_box(f, new_id)};
        m.text = "merge " + std::to_string(old_id) + "+" + std::to_string(new_id) + " -> " +
                 std::to_string(d.track_id);
      } else if (lifecycle && d.event == TraceEvent::Terminate) {
        m.kind = MarkKind::Termination;
        m.track_ids = {d.track_id};
        m.trace_boxes = {traced_box(f, d.track_id)};
        m.text = "end " + std::to_string(d.track_id);
      } else if (lifecycle && d.event == TraceEvent::Birth) {
        m.kind = MarkKind::Birth;
        m.track_ids = {d.track_id};
        m.trace_boxes = {std::nullopt};  // born this frame: only the frame's own tracks have it
        m.text = "new " + std::to_string(d.track_id);
      } else {
        continue;
      }
      out[f.frame].push_back(std::move(m));
    }
  }
  return out;
}

void add_failure_marks(EventMarks& marks, const std::vector<FailureMark>& failures, const std::string& sequence) {
  for (const auto& e : failures) {
    if (!sequence.empty() && e.sequence != sequence) continue;
    EventMark m;
    switch (e.kind) {
      case FailureKind::IdSwitch: m.kind = MarkKind::IdSwitch; break;
      case FailureKind::Fragmentation: m.kind = MarkKind::Fragmentation; break;
      case FailureKind::FalsePositive: m.kind = MarkKind::FalsePositive; break;
      case FailureKind::Miss: m.kind = MarkKind::Miss; break;
    }
    m.track_ids = e.track_ids;
    m.trace_boxes.assign(e.track_ids.size(), std::nullopt);
    m.gt_id = e.gt_id;
    m.text = mark_name(m.kind);
    if (m.kind == MarkKind::Miss) {
      m.text += " gt " + std::to_string(e.gt_id);
    } else {
      std::string ids;
      for (auto id : e.track_ids) ids += (ids.empty() ? "" : "->") + std::to_string(id);
      if (!ids.empty()) m.text += " " + ids;
    }
    marks[e.frame].push_back(std::move(m));
  }
}

std::set<std::int64_t> frames_with_context(const EventMarks& marks, const std::set<MarkKind>& kinds, int context,
                                           std::int64_t first, std::int64_t last) {
  std::set<std::int64_t> out;
  for (const auto& [frame, ms] : marks) {
    const bool hit = std::any_of(ms.begin(), ms.end(), [&](const EventMark& m) { return kinds.count(m.kind) > 0; });
    if (!hit) continue;
    for (std::int64_t f = std::max(first, frame - context); f <= std::min(last, frame + context); ++f) out.insert(f);
  }
  return out;
}

namespace {

Layer lines(float width) {
  Layer l;
  l.kind = Layer::Kind::Lines;
  l.size_px = width;
  return l;
}

// Footprint corners (front-left, front-right, rear-right, rear-left) grown by `grow` metres.
std::array<Eigen::Vector2d, 4> footprint(const Box3D& b, double grow) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double hl = 0.5 * b.l + grow, hw = 0.5 * b.w + grow;
  const double u[4] = {hl, hl, -hl, -hl}, v[4] = {hw, -hw, -hw, hw};
  std::array<Eigen::Vector2d, 4> k;
  for (int i = 0; i < 4; ++i) k[i] = {b.x + c * u[i] - s * v[i], b.y + s * u[i] + c * v[i]};
  return k;
}

void outline(Layer& l, const Box3D& b, double grow, double z, Rgb c, bool dashed) {
  const auto k = footprint(b, grow);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d a(k[i].x(), k[i].y(), z), e(k[(i + 1) % 4].x(), k[(i + 1) % 4].y(), z);
    if (!dashed) {
      l.add_segment(a, e, c);
      continue;
    }
    const double len = (e - a).norm(), dash = 0.4;
    const Eigen::Vector3d dir = (e - a) / std::max(len, 1e-9);
    for (double t = 0; t < len; t += 2 * dash) l.add_segment(a + dir * t, a + dir * std::min(t + dash, len), c);
  }
}

void cross(Layer& l, const Box3D& b, double z, Rgb c) {
  const auto k = footprint(b, 0.0);
  l.add_segment({k[0].x(), k[0].y(), z}, {k[2].x(), k[2].y(), z}, c);
  l.add_segment({k[1].x(), k[1].y(), z}, {k[3].x(), k[3].y(), z}, c);
}

void ring(Layer& l, const Eigen::Vector2d& p, double r, double z, Rgb c) {
  const int n = 32;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n, b = 2 * kPi * (i + 1) / n;
    l.add_segment({p.x() + r * std::cos(a), p.y() + r * std::sin(a), z}, {p.x() + r * std::cos(b), p.y() + r * std::sin(b), z},
                  c);
  }
}

}  // namespace

int draw_event_marks(FrameDrawing& d, const FrameInput& in, const std::vector<EventMark>& marks, double ground_z,
                     const EventStyle& style) {
  const double k = std::max(1.0, d.height / 720.0);
  Layer layer = lines(static_cast<float>(style.line_width_px * k));
  Layer thin = lines(static_cast<float>(0.5 * style.line_width_px * k));  // terminations, births
  auto track_box = [&](const EventMark& m, std::size_t i) -> std::optional<Box3D> {
    for (const auto& t : in.tracks)
      if (t.id == m.track_ids[i]) return t.box;
    return i < m.trace_boxes.size() ? m.trace_boxes[i] : std::nullopt;
  };
  // Placed by LabelLayout beside the marked box; event labels go before track labels.
  auto label = [&](const Box3D& b, const std::string& text, Rgb c) {
    Label l{{b.x, b.y, b.z + 0.5 * b.h + 1.2}, text, c, static_cast<int>(std::lround(style.font_px * k))};
    l.box = b;
    l.priority = 1e6;
    d.scene.labels.push_back(std::move(l));
  };
  int drawn = 0;
  std::vector<std::pair<std::string, Rgb>> summary;  // HUD lines, top right of the first view
  for (const EventMark& m : marks) {
    const Rgb c = mark_color(m.kind, style);
    if (m.kind == MarkKind::Miss) {
      const auto g = std::find_if(in.ground_truth.begin(), in.ground_truth.end(),
                                  [&](const GtObject& o) { return o.id == m.gt_id; });
      if (g == in.ground_truth.end()) continue;
      outline(layer, g->box, style.halo_m, g->box.z + 0.5 * g->box.h, c, true);
      label(g->box, m.text, c);
    } else if (m.kind == MarkKind::Merge && m.track_ids.size() >= 2) {
      const auto a = track_box(m, 0), b = track_box(m, 1);
      if (!a && !b) continue;
      // Merged away: only the trace knows where the old tracklet was predicted.
      const Box3D from = a ? *a : *b, to = b ? *b : *a;
      const double z = ground_z + 0.05;
      const Eigen::Vector2d p(from.x, from.y), q(to.x, to.y);
      outline(layer, from, style.halo_m, from.z + 0.5 * from.h, c, true);
      outline(layer, to, style.halo_m, to.z + 0.5 * to.h, c, false);
      ring(layer, p, 0.5, z, c);
      ring(layer, q, 0.5, z, c);
      layer.add_segment({p.x(), p.y(), z}, {q.x(), q.y(), z}, c);
      label(to, m.text, c);
    } else {
      bool any = false;
      for (std::size_t i = 0; i < m.track_ids.size(); ++i) {
        const auto b = track_box(m, i);
        if (!b) continue;
        const double top = b->z + 0.5 * b->h;
        switch (m.kind) {
          case MarkKind::FalsePositive:
            outline(layer, *b, style.halo_m, top, c, false);
            cross(layer, *b, top, c);
            break;
          case MarkKind::Termination: outline(thin, *b, 0.25, top, c, true); break;
          case MarkKind::Birth: ring(thin, {b->x, b->y}, 0.5 * std::max(b->l, b->w) + 0.3, top, c); break;
          default:  // identity errors: a double outline on every box involved
            outline(layer, *b, style.halo_m, top, c, false);
            outline(layer, *b, style.halo_m + 0.35, top, c, false);
        }
        if (!any) label(*b, m.text, c);
        any = true;
      }
      if (!any) continue;
    }
    ++drawn;
    if (m.kind != MarkKind::Birth && m.kind != MarkKind::Termination) summary.emplace_back(m.text, c);
  }
  if (thin.vertex_count() > 0) d.scene.layers.push_back(std::move(thin));
  if (layer.vertex_count() > 0) d.scene.layers.push_back(std::move(layer));
  if (!d.views.empty())
    for (std::size_t i = 0; i < summary.size() && i < 12; ++i)
      d.hud.push_back({summary[i].first, 0.985, 0.06 + 0.032 * static_cast<double>(i), summary[i].second,
                       static_cast<int>(std::lround(style.font_px * k)), 0, true, true});
  return drawn;
}

}  // namespace mot3d::viewer
