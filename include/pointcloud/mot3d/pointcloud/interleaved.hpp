// A cloud from interleaved float32 records: x y z intensity per point, the KITTI .bin layout
// in memory (and what sim::Scan holds), for code that has the floats and no file.
#pragma once

#include "mot3d/pointcloud/pointcloud.hpp"

#include <vector>

namespace mot3d::pointcloud {

/// One point per 4 floats (a trailing partial record is ignored); no point is dropped.
PointCloud from_xyzi(const std::vector<float>& xyzi);

}  // namespace mot3d::pointcloud
