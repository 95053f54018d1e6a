// Cost-matrix heatmaps. Drawing space: one unit per cell, cell (r, c) covers
// x in [c, c + 1], y in [-(r + 1), -r]; an orthographic camera looks down on it.
#include "mot3d/scene/cost_heatmap.hpp"

#include "mot3d/scene/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace mot3d::viewer {

std::pair<double, double> HeatmapLayout::centre(int row, int col) const {
  const auto r = std::find(rows.begin(), rows.end(), row), c = std::find(cols.begin(), cols.end(), col);
  if (r == rows.end() || c == cols.end()) return {-1, -1};
  return {x0_px + (static_cast<double>(c - cols.begin()) + 0.5) * cell_px,
          y0_px + (static_cast<double>(r - rows.begin()) + 0.5) * cell_px};
}

Rgb cost_color(double cost, double scale, const HeatmapStyle& style) {
  return Colormap::get(style.colormap).at(1.0 - cost / std::max(scale, 1e-12));
}

namespace {

// Indices 0..n-1 to show: all if n <= cap, else the `first` ones (event related) then the
// rest in order, at most cap, returned sorted so the matrix keeps its layout.
std::vector<int> pick(int n, int cap, const std::set<int>& first) {
  std::vector<int> out;
  for (int i : first)
    if (i >= 0 && i < n && static_cast<int>(out.size()) < cap) out.push_back(i);
  for (int i = 0; i < n && static_cast<int>(out.size()) < cap; ++i)
    if (!first.count(i)) out.push_back(i);
  std::sort(out.begin(), out.end());
  return out;
}

// z: paint order between layers (the camera looks down from z = 10).
void quad(Layer& l, double x0, double y0, double x1, double y1, Rgb c, double z = 0) {
  l.add_triangle({x0, y0, z}, {x1, y0, z}, {x1, y1, z}, c);
  l.add_triangle({x0, y0, z}, {x1, y1, z}, {x0, y1, z}, c);
}

}  // namespace

FrameDrawing build_cost_heatmap(const TraceMatrix& m, bool global, const std::string& title, int width, int height,
                                const std::set<TraceLabel>& highlight, const HeatmapStyle& style,
                                HeatmapLayout* layout_out) {
  FrameDrawing d;
  d.width = width;
  d.height = height;
  d.background = style.background;
  const double k = std::max(1.0, height / 540.0);  // fonts are for a 540-pixel-high panel
  const int font = static_cast<int>(std::lround(style.font_px * k));
  const int n_rows = static_cast<int>(m.row_labels.size()), n_cols = static_cast<int>(m.col_labels.size());
  // Global layout: l low tracklets (rows first, columns last), h high tracklets.
  int l = 0;
  if (global)
    for (const TraceLabel& r : m.row_labels) l += r.is_tracklet() ? 1 : 0;
  const int h = global ? n_cols - l : n_cols;

  // Event rows / columns first when the matrix is too big, then those linked to them.
  std::set<int> hot_rows, hot_cols;
  for (int r = 0; r < n_rows; ++r)
    if (highlight.count(m.row_labels[static_cast<std::size_t>(r)])) hot_rows.insert(r);
  for (int c = 0; c < n_cols; ++c)
    if (highlight.count(m.col_labels[static_cast<std::size_t>(c)])) hot_cols.insert(c);
  std::set<int> linked_rows = hot_rows, linked_cols = hot_cols;
  for (const auto& e : m.entries) {
    if (hot_rows.count(e.row)) linked_cols.insert(e.col);
    if (hot_cols.count(e.col)) linked_rows.insert(e.row);
  }
  HeatmapLayout lay;
  lay.rows = pick(n_rows, style.max_rows, linked_rows);
  lay.cols = pick(n_cols, style.max_cols, linked_cols);
  const int R = static_cast<int>(lay.rows.size()), C = static_cast<int>(lay.cols.size());
  std::map<int, int> row_at, col_at;  // matrix index -> shown position
  for (int i = 0; i < R; ++i) row_at[lay.rows[static_cast<std::size_t>(i)]] = i;
  for (int i = 0; i < C; ++i) col_at[lay.cols[static_cast<std::size_t>(i)]] = i;

  lay.scale = 0;
  for (const auto& e : m.entries) lay.scale = std::max(lay.scale, e.cost);
  if (lay.scale <= 0) lay.scale = 1;

  // Pixel layout: title and column labels on top, row labels on the left.
  const double left = 4.2 * font, top = 5.2 * font, right = 1.2 * font, bottom = 3.0 * font;
  const double s = std::min({(width - left - right) / std::max(C, 1), (height - top - bottom) / std::max(R, 1), 70.0 * k});
  lay.cell_px = s;
  lay.x0_px = left;
  lay.y0_px = top;
  View v;
  v.bird_eye = true;
  v.camera.orthographic = true;
  v.camera.parallel_scale_m = 0.5 * height / s;
  const double fx = (0.5 * width - left) / s, fy = (top - 0.5 * height) / s;
  v.camera.focal_point = {fx, fy, 0};
  v.camera.position = {fx, fy, 10};
  v.camera.view_up = {0, 1, 0};
  v.camera.near_m = 1;
  v.camera.far_m = 20;
  d.views.push_back(v);

  Layer cells;
  cells.kind = Layer::Kind::Triangles;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) {
      const bool unused = global && lay.rows[static_cast<std::size_t>(r)] >= l && lay.cols[static_cast<std::size_t>(c)] < h;
      const double g = 0.04;  // gap between cells, in cells
      quad(cells, c + g, -(r + 1) + g, c + 1 - g, -r - g, unused ? style.unused_block : style.empty_cell);
    }
  Layer values = cells;
  values.xyz.clear();
  values.rgb.clear();
  std::map<std::pair<int, int>, double> cost_at;
  for (const auto& e : m.entries) {
    const auto r = row_at.find(e.row), c = col_at.find(e.col);
    if (r == row_at.end() || c == col_at.end()) continue;
    const double g = 0.04;
    quad(values, c->second + g, -(r->second + 1) + g, c->second + 1 - g, -r->second - g,
         cost_color(e.cost, lay.scale, style), 0.2);
    cost_at[{r->second, c->second}] = e.cost;
  }
  d.scene.layers.push_back(std::move(cells));
  if (values.vertex_count() > 0) d.scene.layers.push_back(std::move(values));

  if (style.numbers && s >= 30) {
    char buf[32];
    for (const auto& [rc, cost] : cost_at) {
      std::snprintf(buf, sizeof buf, "%.1f", cost);
      const double t = 1.0 - cost / lay.scale;  // dark text on the bright end of the colormap
      d.scene.labels.push_back({{rc.second + 0.5, -rc.first - 0.62, 1}, buf, t > 0.6 ? Rgb{20, 20, 20} : Rgb{240, 240, 240},
                                std::max(9, static_cast<int>(std::lround(std::min(s / 3.2, 1.0 * font)))), false, false});
    }
  }

  // Chosen pairs: an outline inside the cell, so the cell's own colour stays visible.
  Layer mark;
  mark.kind = Layer::Kind::Lines;
  mark.size_px = static_cast<float>(std::max(2.0, s / 12));
  for (const auto& [row, col] : m.assignment) {
    const auto r = row_at.find(row), c = col_at.find(col);
    if (r == row_at.end() || c == col_at.end()) continue;
    const double a = 0.14, x0 = c->second + a, x1 = c->second + 1 - a, y0 = -(r->second + 1) + a, y1 = -r->second - a;
    mark.add_segment({x0, y0, 0.5}, {x1, y0, 0.5}, style.assignment);
    mark.add_segment({x1, y0, 0.5}, {x1, y1, 0.5}, style.assignment);
    mark.add_segment({x1, y1, 0.5}, {x0, y1, 0.5}, style.assignment);
    mark.add_segment({x0, y1, 0.5}, {x0, y0, 0.5}, style.assignment);
  }
  if (mark.vertex_count() > 0) d.scene.layers.push_back(std::move(mark));

  // Global blocks: separators after the last low row and the last high column.
  const auto split_row = std::count_if(lay.rows.begin(), lay.rows.end(), [&](int r) { return r < l; });
  const auto split_col = std::count_if(lay.cols.begin(), lay.cols.end(), [&](int c) { return c < h; });
  if (global) {
    Layer sep;
    sep.kind = Layer::Kind::Lines;
    sep.size_px = static_cast<float>(std::max(3.0, 2.5 * k));
    const double sr = -static_cast<double>(split_row), sc = static_cast<double>(split_col);
    sep.add_segment({-0.15, sr, 0.6}, {C + 0.15, sr, 0.6}, style.separator);
    sep.add_segment({sc, 0.15, 0.6}, {sc, -R - 0.15, 0.6}, style.separator);
    d.scene.layers.push_back(std::move(sep));
    const int big = static_cast<int>(std::lround(1.25 * font));
    auto block = [&](double x, double y, const char* name) {
      d.scene.labels.push_back({{x, y, 1}, name, style.separator, big, false, false});
    };
    const double above = 2.2 * font / s;  // above the column labels
    if (split_col > 0) block(0.5 * sc, above, split_row > 0 ? "A: merge (low x high)" : "A");
    if (split_col < C) block(0.5 * (sc + C), above, "B: terminate | C: extend");
  }

  // Labels: rows on the left, columns on top (staggered when cells are narrow).
  const double row_dx = -1.8 * font / s;
  for (int r = 0; r < R; ++r) {
    const auto lab = m.row_labels[static_cast<std::size_t>(lay.rows[static_cast<std::size_t>(r)])];
    d.scene.labels.push_back({{row_dx, -r - 0.5 - 0.4 * font / s, 1}, to_string(lab),
                              highlight.count(lab) ? style.highlight : style.text, font, false, false});
  }
  const bool stagger = s < 2.6 * font;
  for (int c = 0; c < C; ++c) {
    const auto lab = m.col_labels[static_cast<std::size_t>(lay.cols[static_cast<std::size_t>(c)])];
    const double y = (0.3 * font + (stagger && c % 2 ? 1.1 * font : 0)) / s;
    d.scene.labels.push_back({{c + 0.5, y, 1}, to_string(lab), highlight.count(lab) ? style.highlight : style.text, font,
                              false, false});
  }

  std::string head = title;
  if (R < n_rows || C < n_cols)
    head += "   (" + std::to_string(R) + "/" + std::to_string(n_rows) + " rows, " + std::to_string(C) + "/" +
            std::to_string(n_cols) + " cols shown)";
  d.hud.push_back({head, 0.01, 0.01, style.text, static_cast<int>(std::lround(1.15 * font)), 0, false, true});
  char foot[160];
  std::snprintf(foot, sizeof foot, "cost: bright 0 .. dark %.1f   red outline: chosen   grey: gated out (%d pairs)",
                lay.scale, m.gated_out);
  d.hud.push_back({foot, 0.01, 1.0 - 2.2 * font / height, style.text, font, 0, false, false});
  if (layout_out) *layout_out = lay;
  return d;
}

}  // namespace mot3d::viewer
