// Builds a VTK chart (vtkChartXY) from a Plot, for the renderer's plot panels.
#pragma once

#include "mot3d/viewer/plot.hpp"

#include <vtkChartXY.h>
#include <vtkSmartPointer.h>

namespace mot3d::viewer {

/// The chart, sizes from points with `px_per_pt`; the caller places it (SetSize).
vtkSmartPointer<vtkChartXY> make_chart(const Plot& plot, double px_per_pt);

}  // namespace mot3d::viewer
