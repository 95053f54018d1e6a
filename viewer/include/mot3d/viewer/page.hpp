// A page made of panels, drawn in one render window so that it can be exported as one
// vector file: rendered frames (each FrameDrawing with its own views), metric plots, and
// page text (panel letters, a shared legend). Coordinates are [0, 1] of the page with
// (0, 0) at the bottom left, like Viewport.
#pragma once

#include "mot3d/scene/draw_list.hpp"
#include "mot3d/viewer/plot.hpp"

#include <vector>

namespace mot3d::viewer {

struct FramePanel {
  FrameDrawing drawing;  ///< its views' viewports are relative to `area`; width/height ignored
  Viewport area;
};

struct PlotPanel {
  Plot plot;
  Viewport area;
};

struct Page {
  int width = 1280, height = 720;  ///< pixels
  Rgb background{255, 255, 255};
  double px_per_pt = 1;            ///< plot sizes are in points: pixels = points * this (DPI / 72)
  std::vector<FramePanel> frames;
  std::vector<PlotPanel> plots;
  std::vector<HudText> text;  ///< positions in [0, 1] of the page, (0, 0) top left; `view` ignored
};

/// A page holding one FrameDrawing over the whole window (what Renderer::draw draws).
Page single_frame_page(const FrameDrawing& drawing);

}  // namespace mot3d::viewer
