// The debugging sheet: panels rendered one by one (each its own FrameDrawing, so no view
// can draw into another) and pasted into one image.
//   top:    bird's-eye view before | at | after the frame, framed on the event
//   bottom: local cost matrix | global cost matrix | decisions with affinity terms
#include "mot3d/viewer/debug_sheet.hpp"

#include "mot3d/io/trace_io.hpp"
#include "mot3d/scene/cost_heatmap.hpp"
#include "mot3d/media/encode.hpp"
#include "mot3d/scene/events.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/scene/sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::viewer {
namespace {

const FrameTrace* find_frame(const std::vector<io::TracedFrame>& trace, const std::string& seq, std::int64_t frame) {
  for (const auto& f : trace)
    if (f.sequence == seq && f.trace.frame == frame) return &f.trace;
  return nullptr;
}

void paste(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height && y0 + y < dst.height; ++y) {
    const int w = std::min(src.width, dst.width - x0);
    std::copy_n(src.rgb.data() + static_cast<std::size_t>(y) * src.width * 3, static_cast<std::size_t>(w) * 3,
                dst.rgb.data() + (static_cast<std::size_t>(y0 + y) * dst.width + x0) * 3);
  }
}

// Tracks from the trace alone (no state export): the predicted boxes before association.
std::vector<TrackReport> tracks_from_trace(const FrameTrace& f) {
  std::vector<TrackReport> out;
  for (const auto& t : f.tracklets) {
    TrackReport r;
    r.id = t.id;
    r.category = t.category;
    r.box = t.predicted_box;
    r.confidence = t.confidence;
    r.high_confidence = t.high;
    r.reported = true;
    out.push_back(r);
  }
  return out;
}

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string det_label(int det) { return det >= 0 ? "d" + std::to_string(det) : "-"; }

// The text panel: the frame's decisions for the category, the event's first.
FrameDrawing text_panel(const FrameTrace& f, Category cat, const std::vector<EventMark>& marks,
                        const std::set<std::int64_t>& focus, int width, int height, Rgb bg) {
  FrameDrawing d;
  d.width = width;
  d.height = height;
  d.background = bg;
  View v;
  v.bird_eye = true;
  d.views.push_back(v);
  const double k = std::max(1.0, height / 540.0);
  const int font = static_cast<int>(std::lround(12 * k));
  const double dy = 1.45 * font / height;
  double y = 0.01;
  const Rgb text{225, 225, 225}, dim{150, 150, 160}, hot{255, 215, 0};
  d.hud.push_back({"decisions (" + std::string(to_string(cat)) + ")   affinity terms are log-affinities (<= 0)", 0.01, y,
                   text, static_cast<int>(std::lround(1.15 * font)), 0, false, true});
  y += 1.5 * dy;
  const double cols[] = {0.01, 0.22, 0.34, 0.44, 0.58, 0.72, 0.86};
  const char* head[] = {"event", "track", "det", "position", "size", "conf", "high"};
  for (int i = 0; i < 7; ++i) d.hud.push_back({head[i], cols[i], y, dim, font, 0, false, true});
  y += dy;
  std::map<std::int64_t, const TraceTracklet*> by_id;
  for (const auto& t : f.tracklets) by_id[t.id] = &t;
  std::vector<const TraceDecision*> rows;
  for (const auto& dc : f.decisions)
    if (dc.category == cat && (focus.count(dc.track_id) || focus.count(dc.other_id))) rows.push_back(&dc);
  for (const auto& dc : f.decisions)
    if (dc.category == cat && !(focus.count(dc.track_id) || focus.count(dc.other_id))) rows.push_back(&dc);
  int shown = 0;
  const int max_rows = static_cast<int>((0.78 - y) / dy);
  for (const TraceDecision* dc : rows) {
    if (shown >= max_rows) {
      d.hud.push_back({"... " + std::to_string(rows.size() - static_cast<std::size_t>(shown)) + " more", cols[0], y, dim,
                       font, 0, false, false});
      y += dy;
      break;
    }
    const bool is_hot = focus.count(dc->track_id) || focus.count(dc->other_id);
    const Rgb c = is_hot ? hot : text;
    std::string track = std::to_string(dc->track_id);
    if (dc->event == TraceEvent::Merge) track += "+" + std::to_string(dc->other_id);
    const bool paired = dc->event == TraceEvent::LocalMatch || dc->event == TraceEvent::Extend ||
                        dc->event == TraceEvent::Merge;
    const auto t = by_id.find(dc->track_id);
    const std::string cells[] = {to_string(dc->event), track, det_label(dc->detection),
                                 paired ? fixed(dc->position, 2) : "", paired ? fixed(dc->size, 3) : "",
                                 t != by_id.end() ? fixed(t->second->confidence, 2) : "",
                                 t != by_id.end() ? (t->second->high ? "high" : "low") : "new"};
    for (int i = 0; i < 7; ++i) d.hud.push_back({cells[i], cols[i], y, c, font, 0, false, is_hot});
    y += dy;
    ++shown;
  }
  // Events of this frame (trace and ground truth), at the bottom.
  double ye = std::max(y + 0.5 * dy, 0.80);
  for (const auto& m : marks) {
    if (m.kind == MarkKind::Birth || m.kind == MarkKind::Termination) continue;
    if (ye > 0.98 - dy) break;
    d.hud.push_back({std::string("event: ") + m.text, 0.01, ye, mark_color(m.kind, EventStyle{}), font, 0, false, true});
    ye += dy;
  }
  return d;
}

}  // namespace

std::string render_debug_sheet(const DebugSheetRequest& rq) {
  if (rq.trace.empty()) throw std::invalid_argument("debug sheet: a trace file is required");
  if (rq.output_dir.empty()) throw std::invalid_argument("debug sheet: an output folder is required");
  if (rq.width < 640 || rq.height < 360 || rq.width > 8192 || rq.height > 8192)
    throw std::invalid_argument("debug sheet: size must be between 640x360 and 8192x8192 pixels");
  if (rq.context < 0) throw std::invalid_argument("debug sheet: context must be >= 0 frames");

  const auto trace = io::read_trace(rq.trace);
  if (trace.empty()) throw std::runtime_error(rq.trace + ": no frames");
  const std::string seq_name = rq.sequence.empty() ? trace.front().sequence : rq.sequence;
  const FrameTrace* at = find_frame(trace, seq_name, rq.frame);
  if (!at)
    throw std::runtime_error(rq.trace + ": no frame " + std::to_string(rq.frame) + " of sequence " + seq_name);

  // Panel frames: before / at / after, clipped to what the trace has.
  std::int64_t first = rq.frame, last = rq.frame;
  for (const auto& f : trace)
    if (f.sequence == seq_name) first = std::min(first, f.trace.frame), last = std::max(last, f.trace.frame);
  const std::int64_t panel_frames[3] = {std::max(first, static_cast<std::int64_t>(rq.frame) - rq.context), rq.frame,
                                        std::min(last, static_cast<std::int64_t>(rq.frame) + rq.context)};

  // Frame inputs: the state export (and ground truth) when given, else the trace's boxes.
  std::map<std::int64_t, FrameInput> inputs;
  std::vector<FrameInput> history;  // for trails and the ground height
  bool from_states = false;
  if (!rq.states.empty() || !rq.gt_dir.empty()) {
    io::SequenceSources src;
    src.tracks = rq.states;
    src.ground_truth = rq.gt_dir;
    src.sequence = seq_name;
    const io::Sequence s = io::open_sequence(src);
    from_states = !rq.states.empty();
    for (auto& in : scene_inputs(s))
      if (in.frame <= panel_frames[2]) history.push_back(in);
  }
  for (std::int64_t f = std::max(first, panel_frames[0] - 10); f <= panel_frames[2]; ++f) {
    auto it = std::find_if(history.begin(), history.end(), [&](const FrameInput& x) { return x.frame == f; });
    FrameInput in;
    if (it != history.end()) in = *it;
    in.frame = f;
    if (!from_states) {
      if (const FrameTrace* t = find_frame(trace, seq_name, f)) {
        in.tracks = tracks_from_trace(*t);
        in.time = t->time;
      }
      in.tracks_have_prediction = false;
    }
    inputs[f] = in;
  }

  EventMarks marks = marks_from_trace(trace, seq_name, /*lifecycle=*/true);
  add_failure_marks(marks, rq.failures, seq_name);
  const std::vector<EventMark> no_marks;
  const auto marks_at = [&](std::int64_t f) -> const std::vector<EventMark>& {
    const auto it = marks.find(f);
    return it == marks.end() ? no_marks : it->second;
  };

  // The event: identity errors first, then merges, then terminations / births.
  // Identity errors count within the context too: a fragment is reported when the new
  // track first covers the object, a frame or two after the termination and birth.
  std::set<std::int64_t> focus;
  for (int pass = 0; pass < 3 && focus.empty(); ++pass)
    for (std::int64_t f = panel_frames[0]; f <= panel_frames[2]; ++f) {
      if (pass > 0 && f != rq.frame) continue;
      for (const auto& m : marks_at(f)) {
        const bool take = pass == 0 ? (m.kind == MarkKind::IdSwitch || m.kind == MarkKind::Fragmentation)
                          : pass == 1 ? m.kind == MarkKind::Merge
                                      : true;
        if (take) focus.insert(m.track_ids.begin(), m.track_ids.end());
      }
    }
  // Framing: centred on the event's boxes at the frame (from the trace: they all exist there).
  double cx = 0, cy = 0, span = 0;
  {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& t : at->tracklets)
      if (focus.count(t.id)) pts.emplace_back(t.predicted_box.x, t.predicted_box.y);
    for (const auto& t : inputs[rq.frame].tracks)
      if (focus.count(t.id)) pts.emplace_back(t.box.x, t.box.y);
    if (pts.empty()) {
      const EgoPose& e = inputs[rq.frame].ego;
      pts.emplace_back(e.x + 18 * std::cos(e.yaw), e.y + 18 * std::sin(e.yaw));
      span = 20;
    }
    for (const auto& p : pts) cx += p.x() / pts.size(), cy += p.y() / pts.size();
    for (const auto& p : pts) span = std::max(span, (p - Eigen::Vector2d(cx, cy)).norm());
  }

  Style style;
  style.view = ViewMode::Bev;
  style.points.show = false;
  style.hud.color_bar = false;
  style.hud.legend = false;
  style.bev.ahead_m = 0;
  style.bev.half_height_m = std::clamp(span + 9.0, 12.0, 45.0);
  style.tracks.labels = LabelSelection::All;
  style.tracks.trail_frames = 10;
  const double ground_z = estimate_ground_z(history, nullptr);

  const int W = rq.width, H = rq.height, gap = std::max(2, H / 360);
  const int top_h = H / 2, bev_w = W / 3;
  Image sheet;
  sheet.width = W;
  sheet.height = H;
  sheet.rgb.assign(static_cast<std::size_t>(W) * H * 3, 70);  // the gaps between panels
  Renderer renderer(bev_w - gap, top_h - gap);

  const char* names[3] = {"before", "AT", "after"};
  for (int p = 0; p < 3; ++p) {
    const std::int64_t pf = panel_frames[p];
    TrailBook trails(style.tracks.trail_frames);
    for (const auto& [f, in] : inputs)
      if (f <= pf) trails.update(in, style);
    const FrameInput& in = inputs[pf];
    EgoPose framing = in.ego;
    framing.x = cx;
    framing.y = cy;
    FrameDrawing d = build_frame(in, trails, framing, ground_z, style, bev_w - gap, top_h - gap);
    draw_event_marks(d, in, marks_at(pf), ground_z);
    if (p == 1)  // detection indices, to find the matrices' columns
      for (std::size_t i = 0; i < in.detections.size(); ++i) {
        const Box3D& b = in.detections[i].box;
        d.scene.labels.push_back({{b.x, b.y, b.z}, "d" + std::to_string(i), style.detections.color,
                                  static_cast<int>(std::lround(11 * std::max(1.0, (top_h - gap) / 720.0))), true,
                                  false});
      }
    d.hud.push_back({std::string(names[p]) + ": frame " + std::to_string(pf) +
                         (from_states ? "" : "  (trace: predicted boxes)"),
                     0.015, 0.11, p == 1 ? Rgb{255, 215, 0} : Rgb{235, 235, 235},
                     static_cast<int>(std::lround(15 * std::max(1.0, (top_h - gap) / 720.0))), 0, false, true});
    paste(sheet, renderer.render(d), p * bev_w, 0);
  }

  // Cost matrices of the event's category (else the first one with any tracklet).
  const CategoryTrace* ct = nullptr;
  for (const auto& c : at->categories)
    for (const auto& t : at->tracklets)
      if (!ct && t.category == c.category && focus.count(t.id)) ct = &c;
  for (const auto& c : at->categories)
    if (!ct && (!c.local.row_labels.empty() || !c.global.row_labels.empty())) ct = &c;
  if (!ct && !at->categories.empty()) ct = &at->categories.front();
  std::set<TraceLabel> hot;
  for (const std::int64_t id : focus) hot.insert(TraceLabel::tracklet(id));
  for (const auto& dc : at->decisions)
    if ((focus.count(dc.track_id) || focus.count(dc.other_id)) && dc.detection >= 0)
      hot.insert(TraceLabel::detection(dc.detection));

  const int bottom_h = H - top_h - gap, local_w = W * 28 / 100, global_w = W * 42 / 100;
  const int text_w = W - local_w - global_w - 2 * gap;
  const TraceMatrix empty;
  paste(sheet,
        renderer.render(build_cost_heatmap(ct ? ct->local : empty, false, "local: high tracklets x detections", local_w,
                                           bottom_h, hot)),
        0, top_h);
  paste(sheet,
        renderer.render(build_cost_heatmap(ct ? ct->global : empty, true,
                                           "global: low tracklets + left-over detections x high + low tracklets",
                                           global_w, bottom_h, hot)),
        local_w + gap, top_h);
  paste(sheet,
        renderer.render(text_panel(*at, ct ? ct->category : Category::Car, marks_at(rq.frame), focus, text_w, bottom_h,
                                   style.background)),
        local_w + global_w + 2 * gap, top_h);

  fs::create_directories(rq.output_dir);
  char name[64];
  std::snprintf(name, sizeof name, "sheet_%s_%06d.png", seq_name.c_str(), rq.frame);
  const std::string path = (fs::path(rq.output_dir) / name).string();
  write_png(path, sheet, 6);
  return path;
}

}  // namespace mot3d::viewer
