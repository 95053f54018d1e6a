// A metric plot as plain data (series, axis titles, sizes in points), drawn with VTK Charts
// (vtkChartXY) by the renderer as one panel of a Page. Built from eval results by plots.cpp.
#pragma once

#include "mot3d/scene/image.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::viewer {

struct PlotSeries {
  std::string name;           ///< legend entry
  std::vector<double> x, y;   ///< same length; bars: x = bar centre
  Rgb color;
  bool dashed = false;
};

struct Plot {
  enum class Kind { Lines, Bars };
  Kind kind = Kind::Lines;
  std::string title, x_label, y_label;  ///< labels carry their unit, e.g. "recall (fraction)"
  std::vector<PlotSeries> series;
  /// Bars: a text tick per integer x (0, 1, ...), e.g. sequence names. Empty: numeric ticks.
  std::vector<std::string> x_categories;
  std::optional<std::pair<double, double>> x_range, y_range;
  double font_pt = 8;        ///< axis labels and legend; titles 1 pt larger
  double line_pt = 1.0;      ///< curve width
  bool serif = false;        ///< Times instead of Helvetica/Arial
  bool legend = true;
};

/// Where the legend goes: a corner of the plot area whose legend-sized box, `box_w` by
/// `box_h` (fractions of the axis spans), covers no curve or bar sample, in this order (top
/// right first); when every corner holds data, Outside: beside the plot area, on the right,
/// which the chart narrows to make room, so that the legend hides no data.
enum class LegendCorner { TopRight, TopLeft, BottomRight, BottomLeft, Outside };
LegendCorner legend_corner(const Plot& plot, double box_w, double box_h);

/// Okabe & Ito's colour-blind-safe palette (blue, orange, green, vermillion, sky blue,
/// purple, yellow, black), cycled by index.
Rgb palette_color(std::size_t i);

}  // namespace mot3d::viewer
