// Paper figures: a multi-panel page from a figure spec (rendered frames, metric plots,
// panel letters, a shared legend) and single metric plots, written as PDF + PNG.
#pragma once

#include "mot3d/io/figure_spec.hpp"
#include "mot3d/viewer/page.hpp"
#include "mot3d/viewer/renderer.hpp"

#include <string>

namespace mot3d::viewer {

/// Page size of a figure: physical size and the resolution of its raster parts.
struct PageSize {
  double width_in = 8.5 / 2.54, height_in = 6.0 / 2.54;  ///< one 8.5 cm column by default
  double dpi = 300;
  int width_px() const;
  int height_px() const;
  double px_per_pt() const { return dpi / 72.0; }
};

/// The page of a spec, with every frame rendered into its drawing and every plot built.
/// Throws io::ParseError / std::runtime_error naming the bad file or panel.
Page build_figure_page(const io::FigureSpec& spec);

/// Draws `page` and writes `stem`.png and `stem` + extension(f) for each vector format.
void write_page(Renderer& renderer, const Page& page, const std::string& stem,
                const std::vector<VectorFormat>& formats, const VectorOptions& options = {});

/// One plot on a page of its own.
Page plot_page(const Plot& plot, const PageSize& size);

}  // namespace mot3d::viewer
