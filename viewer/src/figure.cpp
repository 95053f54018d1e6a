// Figure pages: grid layout of panels, frames rendered as `mot3d render` would draw them at
// that frame (trails and camera framing from the frames before it), plots from eval JSON.
#include "mot3d/viewer/figure.hpp"

#include "mot3d/scene/label_layout.hpp"

#include "mot3d/io/errors.hpp"
#include "mot3d/media/encode.hpp"
#include "mot3d/viewer/plots.hpp"
#include "mot3d/scene/sequence.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace mot3d::viewer {

int PageSize::width_px() const { return static_cast<int>(std::lround(width_in * dpi)); }
int PageSize::height_px() const { return static_cast<int>(std::lround(height_in * dpi)); }

namespace {

bool has(const std::vector<std::string>& v, const char* name) { return std::find(v.begin(), v.end(), name) != v.end(); }

Style panel_style(const io::FigureSpec& spec, const io::FigureDataset& ds, const io::FigurePanel& p) {
  Style s = ds.style.empty() ? Style{} : load_style(ds.style);
  s.view = p.view == "chase" ? ViewMode::Chase : ViewMode::Bev;
  // Sizes in points, scaled as a whole so that track labels come out at the page's font
  // size: a style made for a 1280x720 frame keeps its proportions in a 5 cm panel.
  s.dpi = spec.dpi * spec.font_pt / s.tracks.label_font_px;
  s.tracks.label_short = true;  // "12 Ped 0.93": panels at paper size have little room
  const auto& c = p.camera;
  if (c.half_height_m) s.bev.half_height_m = *c.half_height_m;
  if (c.ahead_m) s.bev.ahead_m = *c.ahead_m;
  if (c.behind_m) s.chase.behind_m = *c.behind_m;
  if (c.above_m) s.chase.above_m = *c.above_m;
  if (c.look_ahead_m) s.chase.look_ahead_m = *c.look_ahead_m;
  if (c.view_angle_deg) s.chase.view_angle_deg = *c.view_angle_deg;
  if (p.layers) {
    const auto& l = *p.layers;
    s.points.show = has(l, "points");
    s.tracks.show = has(l, "tracks");
    s.tracks.labels = has(l, "labels") ? LabelSelection::High : LabelSelection::None;
    s.prediction.show = has(l, "ellipses");
    if (!has(l, "trails")) s.tracks.trail_frames = 0;
    s.detections.show = has(l, "detections");
    s.ground_truth.show = has(l, "ground_truth");
    s.grid.show = has(l, "grid");
    s.ego.show = has(l, "ego");
  }
  return s;
}

FrameDrawing render_frame_panel(const io::FigureSpec& spec, const io::FigurePanel& p, const io::Sequence& seq,
                                const io::FigureDataset& ds, int w, int h) {
  const Style style = panel_style(spec, ds, p);
  const std::vector<FrameInput> frames = scene_inputs(seq);
  std::size_t at = frames.size();
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].frame == p.frame) at = i;
  if (at == frames.size())
    throw std::runtime_error(spec.path + ": dataset " + quoted_value(p.dataset) + " has no frame " + std::to_string(p.frame));
  TrailBook trails(style.tracks.trail_frames);
  CameraRig rig;
  for (std::size_t i = 0; i <= at; ++i) {
    trails.update(frames[i], style);
    rig.update(frames[i].ego, frames[i].time, style.camera);
  }
  FrameInput in = frames[at];
  in.points = load_frame_points(seq, in, style.points);
  const double ground_z = style.ground_z_m.value_or(estimate_ground_z(frames, in.points.get()));
  FrameDrawing d = build_frame(in, trails, rig.framing(), ground_z, style, w, h);
  d.hud.clear();  // frame counters and legends: the figure has its own letters and legend
  d.hidden_count_hud.reset();
  // Its tick labels would reach past the panel's edge at paper size; the page legend
  // says what the colours mean.
  d.color_bar.reset();
  LabelLayout().layout(d);  // beside their boxes, inside the panel, never on each other
  return d;
}

// The legend of what frame panels show, in the colours they use, as one row of page text.
void add_legend(Page& page, const Style& s, double y, double font_px) {
  std::vector<std::pair<std::string, Rgb>> items;
  const bool by_confidence = s.tracks.color_by == TrackColoring::Confidence;
  const Rgb mid = by_confidence ? Colormap::get(s.tracks.colormap).at(0.75) : Rgb{90, 90, 100};
  const char* colour = by_confidence ? "confidence" : s.tracks.color_by == TrackColoring::Class ? "class" : "identity";
  if (s.tracks.show) items.push_back({std::string("-- tracklet (colour: ") + colour + "; dashed: low)", mid});
  if (s.prediction.show) items.push_back({"( ) predicted position, 1/2/3 sigma", mid});
  if (s.ground_truth.show) items.push_back({"-- ground truth", s.ground_truth.color});
  if (s.detections.show) items.push_back({"-- detections", s.detections.color});
  const double slot = 1.0 / std::max<std::size_t>(1, items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    HudText t;
    t.text = items[i].first;
    t.x = 0.01 + slot * i;
    t.y = y;
    t.color = items[i].second == Rgb{255, 255, 255} ? Rgb{0, 0, 0} : items[i].second;
    t.font_px = static_cast<int>(std::lround(font_px));
    page.text.push_back(t);
  }
}

}  // namespace

Page build_figure_page(const io::FigureSpec& spec) {
  PageSize size{spec.width_in, spec.height_in, spec.dpi};
  Page page;
  page.width = size.width_px();
  page.height = size.height_px();
  page.px_per_pt = size.px_per_pt();
  const double k = size.px_per_pt();
  const double W = page.width, H = page.height;
  const double gap = 4 * k, title_h = spec.font_pt * k * 1.7;
  const bool any_frame = std::any_of(spec.panels.begin(), spec.panels.end(),
                                     [](const auto& p) { return p.kind == io::FigurePanel::Kind::Frame; });
  const double legend_h = spec.legend && any_frame ? spec.font_pt * k * 2.0 : 0;

  // Grid positions: panels fill rows left to right; a panel that does not fit starts a row.
  struct Cell {
    int row, col;
  };
  std::vector<Cell> cells;
  int row = 0, col = 0;
  for (const auto& p : spec.panels) {
    if (col + p.span > spec.columns) {
      ++row;
      col = 0;
    }
    cells.push_back({row, col});
    col += p.span;
  }
  const int rows = row + 1;
  const double cw = (W - (spec.columns + 1) * gap) / spec.columns;
  const double ch = (H - legend_h - rows * title_h - (rows + 1) * gap) / rows;
  if (cw < 16 || ch < 16) throw std::runtime_error(spec.path + ": the page is too small for its panels");

  std::map<std::string, io::Sequence> sequences;
  std::optional<Style> legend_style;
  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const auto& p = spec.panels[i];
    const double x0 = gap + cells[i].col * (cw + gap);
    const double w = p.span * cw + (p.span - 1) * gap;
    const double top = gap + cells[i].row * (ch + title_h + gap);  // from the page top, pixels
    const Viewport area{x0 / W, 1 - (top + title_h + ch) / H, (x0 + w) / W, 1 - (top + title_h) / H};
    std::string caption = spec.letters ? "(" + std::string(1, static_cast<char>('a' + i % 26)) + ")" : "";
    if (!p.title.empty()) caption += (caption.empty() ? "" : " ") + p.title;
    if (!caption.empty()) {
      HudText t;
      t.text = caption;
      t.x = x0 / W;
      t.y = (top + 0.15 * title_h) / H;
      t.color = {0, 0, 0};
      t.font_px = static_cast<int>(std::lround((spec.font_pt + 1) * k));
      t.bold = true;
      page.text.push_back(t);
    }
    if (p.kind == io::FigurePanel::Kind::Frame) {
      const io::FigureDataset& ds = spec.datasets.at(p.dataset);
      auto it = sequences.find(p.dataset);
      if (it == sequences.end()) {
        io::SequenceSources src;
        src.points = ds.points;
        src.tracks = ds.tracks;
        src.detections = ds.detections;
        src.ground_truth = ds.ground_truth;
        src.calib = ds.calib;
        src.poses = ds.poses;
        src.sequence = ds.sequence;
        it = sequences.emplace(p.dataset, io::open_sequence(src)).first;
      }
      const int pw = static_cast<int>(std::lround(w)), ph = static_cast<int>(std::lround(ch));
      page.frames.push_back({render_frame_panel(spec, p, it->second, ds, pw, ph), area});
      if (!legend_style) legend_style = panel_style(spec, ds, p);
    } else {
      std::vector<ResultSet> sets;
      for (const auto& r : p.results) sets.push_back({r.label, io::read_eval_json(r.file)});
      PlotOptions o;
      o.class_name = p.class_name;
      o.metric = p.metric;
      o.font_pt = spec.font_pt;
      o.serif = spec.serif;
      Plot plot;
      try {
        plot = make_metric_plot(metric_plot_from_string(p.plot), sets, o);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(spec.path + ": panel " + std::to_string(i + 1) + ": " + e.what());
      }
      plot.title.clear();  // the panel caption says it
      page.plots.push_back({plot, area});
    }
  }
  // One colour bar is enough: on the last frame panel only.
  for (std::size_t i = 0; i + 1 < page.frames.size(); ++i) page.frames[i].drawing.color_bar.reset();
  if (legend_h > 0 && legend_style) add_legend(page, *legend_style, 1 - (legend_h - 0.2 * spec.font_pt * k) / H, spec.font_pt * k);
  return page;
}

void write_page(Renderer& renderer, const Page& page, const std::string& stem, const std::vector<VectorFormat>& formats,
                const VectorOptions& options) {
  renderer.draw(page);
  write_png(stem + ".png", renderer.read_back(), 6);
  for (VectorFormat f : formats) renderer.export_vector(stem + extension(f), f, options);
}

Page plot_page(const Plot& plot, const PageSize& size) {
  Page page;
  page.width = size.width_px();
  page.height = size.height_px();
  page.px_per_pt = size.px_per_pt();
  page.plots.push_back({plot, {0, 0, 1, 1}});
  return page;
}

}  // namespace mot3d::viewer
