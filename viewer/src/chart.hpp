// Builds a VTK chart (vtkChartXY) from a Plot, for the renderer's plot panels.
#pragma once

#include "mot3d/viewer/plot.hpp"

#include <vtkChartXY.h>
#include <vtkSmartPointer.h>

namespace mot3d::viewer {

/// The chart, sizes from points with `px_per_pt`, for a chart `width_px` by `height_px`
/// (the legend goes to the corner where it hides the least data); the caller places it
/// (SetSize).
vtkSmartPointer<vtkChartXY> make_chart(const Plot& plot, double px_per_pt, double width_px, double height_px);

}  // namespace mot3d::viewer
