// The two ground filters behind classify_ground (measured against each other in
// bench/detect_bench.cpp; docs/detect.md says which one is the default and why).
#pragma once

#include "mot3d/detect_config.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"

#include <cstdint>
#include <vector>

namespace mot3d::detect {

/// RANSAC plane (pcl::SACSegmentation, plane perpendicular to z within max_slope) per
/// azimuth sector and range band, grown outwards from the band around the sensor.
std::vector<std::uint8_t> ground_ransac_bands(const pointcloud::PointCloud& cloud, const GroundConfig& cfg);
/// pcl::ProgressiveMorphologicalFilter on the whole cloud.
std::vector<std::uint8_t> ground_morphological(const pointcloud::PointCloud& cloud, const GroundConfig& cfg);

}  // namespace mot3d::detect
