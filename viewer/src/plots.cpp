// Plot data from evaluator reports. Pure C++: chart.cpp turns a Plot into VTK.
#include "mot3d/viewer/plots.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mot3d::viewer {

Rgb palette_color(std::size_t i) {
  static const Rgb okabe_ito[] = {{0, 114, 178},  {230, 159, 0},   {0, 158, 115}, {213, 94, 0},
                                  {86, 180, 233}, {204, 121, 167}, {240, 228, 66}, {0, 0, 0}};
  return okabe_ito[i % 8];
}

LegendCorner legend_corner(const Plot& plot, double box_w, double box_h) {
  // Axis spans: the fixed ranges, else the data's (bars and categories from 0).
  double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
  if (!(x0 <= x1)) return LegendCorner::TopRight;  // no data
  if (plot.kind == Plot::Kind::Bars || !plot.x_categories.empty()) y0 = std::min(y0, 0.0);
  if (!plot.x_categories.empty()) x0 = -0.6, x1 = static_cast<double>(plot.x_categories.size()) - 0.4;
  if (plot.x_range) x0 = plot.x_range->first, x1 = plot.x_range->second;
  if (plot.y_range) y0 = plot.y_range->first, y1 = plot.y_range->second;
  const double w = std::max(x1 - x0, 1e-12), h = std::max(y1 - y0, 1e-12);
  // Samples along each curve (or up each bar) in axis fractions [0, 1].
  std::vector<std::pair<double, double>> samples;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double u = (s.x[i] - x0) / w, v = (s.y[i] - y0) / h;
      if (plot.kind == Plot::Kind::Bars) {
        const double base = (std::max(0.0, y0) - y0) / h;
        for (int k = 0; k <= 20; ++k) samples.emplace_back(u, base + (v - base) * k / 20.0);
        continue;
      }
      samples.emplace_back(u, v);
      if (i + 1 < s.x.size() && std::isfinite(s.x[i + 1]) && std::isfinite(s.y[i + 1])) {
        const double u2 = (s.x[i + 1] - x0) / w, v2 = (s.y[i + 1] - y0) / h;
        for (int k = 1; k < 20; ++k) samples.emplace_back(u + (u2 - u) * k / 20.0, v + (v2 - v) * k / 20.0);
      }
    }
  const LegendCorner order[] = {LegendCorner::TopRight, LegendCorner::TopLeft, LegendCorner::BottomRight, LegendCorner::BottomLeft};
  LegendCorner best = LegendCorner::TopRight;
  long fewest = std::numeric_limits<long>::max();
  for (LegendCorner c : order) {
    const bool right = c == LegendCorner::TopRight || c == LegendCorner::BottomRight;
    const bool top = c == LegendCorner::TopRight || c == LegendCorner::TopLeft;
    const double ua = right ? 1 - box_w : 0, ub = right ? 1 : box_w, va = top ? 1 - box_h : 0, vb = top ? 1 : box_h;
    long n = 0;
    for (const auto& [u, v] : samples) n += u >= ua && u <= ub && v >= va && v <= vb;
    if (n < fewest) fewest = n, best = c;
  }
  return fewest == 0 ? best : LegendCorner::Outside;
}

MetricPlot metric_plot_from_string(const std::string& s) {
  for (MetricPlot p : kAllMetricPlots)
    if (s == to_string(p)) return p;
  throw std::invalid_argument("plot must be recall, alpha, sequences or scores, not " + quoted_value(s));
}

const char* to_string(MetricPlot p) {
  switch (p) {
    case MetricPlot::ClearVsRecall: return "recall";
    case MetricPlot::HotaVsAlpha: return "alpha";
    case MetricPlot::PerSequence: return "sequences";
    case MetricPlot::ScoreHistogram: return "scores";
  }
  return "";
}

namespace {

const io::EvalClass& class_of(const ResultSet& s, const std::string& name) {
  const io::EvalClass* c = s.results.find(name);
  if (!c) {
    std::string has;
    for (const auto& k : s.results.classes) has += (has.empty() ? "" : ", ") + quoted_value(k.name);
    throw std::invalid_argument(s.results.path + ": no class " + quoted_value(name) + " in the report (it has " + has + ")");
  }
  return *c;
}

// Side-by-side sets are drawn on one axis: they must be of the same length, else a curve or
// a bar would silently be missing or stand against nothing.
void require_same_length(const ResultSet& first, std::size_t n0, const ResultSet& other, std::size_t n,
                         const char* what) {
  if (n != n0)
    throw std::invalid_argument("result sets " + quoted_value(first.label) + " (" + first.results.path + ") and " +
                                quoted_value(other.label) + " (" + other.results.path + ") differ in length: " +
                                std::to_string(n0) + " and " + std::to_string(n) + " " + what +
                                "; side-by-side sets must come from the same evaluation settings");
}

std::string suffix(const std::vector<ResultSet>& sets, const ResultSet& s) {
  return sets.size() > 1 ? " (" + s.label + ")" : "";
}

// Colour per metric, dashes for the second and later sets.
void add_curve(Plot& p, const std::string& name, std::vector<double> x, std::vector<double> y, std::size_t metric,
               std::size_t set) {
  p.series.push_back({name, std::move(x), std::move(y), palette_color(metric), set > 0});
}

double sequence_metric(const io::EvalSequence& s, const std::string& m) {
  if (m == "HOTA") return s.hota;
  if (m == "DetA") return s.deta;
  if (m == "AssA") return s.assa;
  if (m == "MOTA") return s.mota;
  if (m == "MOTP") return s.motp;
  if (m == "Recall") return s.recall;
  throw std::invalid_argument("per-sequence metric must be HOTA, DetA, AssA, MOTA, MOTP or Recall, not " + quoted_value(m));
}

std::string band_label(double lo) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", lo);
  return b;
}

}  // namespace

Plot make_metric_plot(MetricPlot kind, const std::vector<ResultSet>& sets, const PlotOptions& o) {
  if (sets.empty()) throw std::invalid_argument("a plot needs at least one result set");
  Plot p;
  p.font_pt = o.font_pt;
  p.serif = o.serif;
  std::string cls = o.class_name;
  if (!cls.empty()) cls[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(cls[0])));
  switch (kind) {
    case MetricPlot::ClearVsRecall: {
      p.title = cls + ": CLEAR MOT over recall";
      p.x_label = "recall (fraction)";
      p.y_label = "score (fraction)";
      p.x_range = {{0, 1}};
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const auto& c = class_of(sets[k], o.class_name);
        // Recall sweeps differ in length by nature (they stop at the recall a tracker reaches).
        if (c.recall_points.empty()) throw std::invalid_argument(sets[k].results.path + ": no recall_points");
        std::vector<double> x, s, m, t;
        for (const auto& rp : c.recall_points) {
          x.push_back(rp.recall_point);
          s.push_back(rp.smota);
          m.push_back(rp.mota);
          t.push_back(rp.motp);
        }
        add_curve(p, "sMOTA" + suffix(sets, sets[k]), x, s, 0, k);
        add_curve(p, "MOTA" + suffix(sets, sets[k]), x, m, 1, k);
        add_curve(p, "MOTP" + suffix(sets, sets[k]), x, t, 2, k);
      }
      break;
    }
    case MetricPlot::HotaVsAlpha: {
      p.title = cls + ": HOTA over alpha";
      p.x_label = "localisation threshold alpha (IoU)";
      p.y_label = "score (fraction)";
      p.x_range = {{0, 1}};
      p.y_range = {{0, 1}};
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const auto& c = class_of(sets[k], o.class_name);
        if (c.alpha.empty()) throw std::invalid_argument(sets[k].results.path + ": no per-alpha HOTA");
        if (k > 0) require_same_length(sets[0], class_of(sets[0], o.class_name).alpha.size(), sets[k], c.alpha.size(), "alpha values");
        add_curve(p, "HOTA" + suffix(sets, sets[k]), c.alpha, c.hota_alpha, 0, k);
        add_curve(p, "DetA" + suffix(sets, sets[k]), c.alpha, c.deta_alpha, 1, k);
        add_curve(p, "AssA" + suffix(sets, sets[k]), c.alpha, c.assa_alpha, 2, k);
      }
      break;
    }
    case MetricPlot::PerSequence: {
      p.kind = Plot::Kind::Bars;
      p.title = cls + ": " + o.metric + " per sequence";
      p.x_label = "sequence";
      p.y_label = o.metric + " (fraction)";
      for (const auto& s : class_of(sets[0], o.class_name).sequences) p.x_categories.push_back(s.name);
      if (p.x_categories.empty()) throw std::invalid_argument(sets[0].results.path + ": no per-sequence results");
      for (std::size_t k = 0; k < sets.size(); ++k) {
        const auto& c = class_of(sets[k], o.class_name);
        require_same_length(sets[0], p.x_categories.size(), sets[k], c.sequences.size(), "sequences");
        PlotSeries s{sets[k].label, {}, {}, palette_color(k), false};
        for (std::size_t i = 0; i < p.x_categories.size(); ++i) {
          const auto it = std::find_if(c.sequences.begin(), c.sequences.end(),
                                       [&](const io::EvalSequence& e) { return e.name == p.x_categories[i]; });
          if (it == c.sequences.end())
            throw std::invalid_argument("result sets " + quoted_value(sets[0].label) + " and " + quoted_value(sets[k].label) +
                                        " hold different sequences: " + sets[k].results.path + " has no sequence " +
                                        quoted_value(p.x_categories[i]));
          s.x.push_back(static_cast<double>(i));
          s.y.push_back(sequence_metric(*it, o.metric));
        }
        p.series.push_back(std::move(s));
      }
      break;
    }
    case MetricPlot::ScoreHistogram: {
      // Counts of boxes with score >= threshold at each sweep point; their differences are
      // the true / false positives whose score lies in each band. Merged to <= 12 bands.
      p.kind = Plot::Kind::Bars;
      p.title = cls + ": scores of true and false positives";
      p.x_label = "detection score band (lower edge)";
      p.y_label = "boxes (count)";
      const auto& c = class_of(sets[0], o.class_name);
      std::vector<io::EvalRecallPoint> pts;
      for (const auto& rp : c.recall_points)
        if (std::isfinite(rp.threshold)) pts.push_back(rp);
      std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.threshold < b.threshold; });
      pts.erase(std::unique(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.threshold == b.threshold; }),
                pts.end());
      if (pts.size() < 2) throw std::invalid_argument(sets[0].results.path + ": too few score thresholds for a histogram");
      const std::size_t bands = pts.size();  // the last band is [last threshold, inf)
      const std::size_t merge = (bands + 11) / 12;
      PlotSeries tp{"true positives", {}, {}, palette_color(0), false};
      PlotSeries fp{"false positives", {}, {}, palette_color(3), false};
      for (std::size_t b = 0, i = 0; b < bands; b += merge, ++i) {
        const std::size_t e = std::min(bands, b + merge);
        const long tp_hi = e < bands ? pts[e].tp : 0, fp_hi = e < bands ? pts[e].fp : 0;
        tp.x.push_back(static_cast<double>(i));
        fp.x.push_back(static_cast<double>(i));
        tp.y.push_back(static_cast<double>(std::max(0L, pts[b].tp - tp_hi)));
        fp.y.push_back(static_cast<double>(std::max(0L, pts[b].fp - fp_hi)));
        p.x_categories.push_back(band_label(pts[b].threshold));
      }
      p.series.push_back(std::move(tp));
      p.series.push_back(std::move(fp));
      break;
    }
  }
  return p;
}

}  // namespace mot3d::viewer
