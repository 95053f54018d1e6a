// A cost matrix of the association trace (local or global stage) as a heatmap drawing:
// one cell per (row, column) of the LAP, coloured by cost, gated-out pairs left dark, the
// chosen assignment outlined, rows and columns labelled by tracklet ID ("t12") and
// detection index ("d3"); in the global matrix the blocks A (merge), B (terminate) and
// C (extend) are separated by lines and named. Pure C++; rendered by Renderer.
#pragma once

#include "mot3d/trace.hpp"
#include "mot3d/scene/draw_list.hpp"

#include <set>
#include <string>

namespace mot3d::viewer {

struct HeatmapStyle {
  std::string colormap = "viridis";
  Rgb background{18, 18, 24};
  Rgb empty_cell{44, 44, 54};      ///< gated out / infeasible
  Rgb unused_block{28, 28, 34};    ///< the global matrix's detections x high tracklets corner
  Rgb assignment{255, 50, 50};     ///< outline of a chosen pair
  Rgb separator{235, 235, 235};
  Rgb text{225, 225, 225};
  Rgb highlight{255, 215, 0};      ///< labels of the tracklets / detections of the event
  bool numbers = true;             ///< write the cost in cells of at least 30 px
  int max_rows = 18, max_cols = 18;  ///< larger matrices keep the rows/columns of the event first
  int font_px = 12;
};

/// Where things landed, in image pixels (x right, y down from the top left).
struct HeatmapLayout {
  double cell_px = 0;
  double x0_px = 0, y0_px = 0;       ///< top-left corner of the first shown cell
  std::vector<int> rows, cols;       ///< matrix indices shown, in order
  double scale = 1;                  ///< cost at the dark end of the colormap
  /// Pixel centre of matrix cell (row, col); {-1, -1} if it is not shown.
  std::pair<double, double> centre(int row, int col) const;
};

/// Colour of a cost: the colormap at 1 - cost / scale (strong affinity bright), clamped.
Rgb cost_color(double cost, double scale, const HeatmapStyle& style);

/// `global`: the matrix has the global layout (rows: low tracklets then detections;
/// columns: high tracklets then low tracklets). `highlight`: rows and columns to emphasise.
FrameDrawing build_cost_heatmap(const TraceMatrix& m, bool global, const std::string& title, int width, int height,
                                const std::set<TraceLabel>& highlight, const HeatmapStyle& style = {},
                                HeatmapLayout* layout = nullptr);

}  // namespace mot3d::viewer
