// Classical LiDAR object detector built on PCL: crop and voxel grid, ground removal,
// clustering, an oriented box per cluster and a class with a score. The stages are public
// so that each can be tested and measured on its own; detect() chains them.
// Input and output are in the sensor frame (x forward, y left, z up, metres).
#pragma once

#include "mot3d/detect_config.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/types.hpp"

#include <cstdint>
#include <vector>

namespace mot3d::detect {

/// Crop (range, height) then voxel grid: io's filters, the ones the renderer uses.
pointcloud::PointCloud preprocess(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg);

/// 1 for ground points, 0 for the rest (same order as `cloud`).
std::vector<std::uint8_t> classify_ground(const pointcloud::PointCloud& cloud, const GroundConfig& cfg);

/// Point indices of each cluster (clusters below min_points or above max_points dropped).
std::vector<std::vector<int>> cluster_points(const pointcloud::PointCloud& cloud, const ClusterConfig& cfg);

/// Oriented box of one cluster as seen: heading from an L-shape fit (the rectangle around
/// the bird's-eye-view convex hull whose edges the points lie closest to; length along the
/// longer side), height from the points down to `ground_margin_m` below the lowest one.
struct ClusterBox {
  Box3D box;
  int points = 0;
  double range_m = 0;  ///< horizontal distance of the box centre
};
ClusterBox fit_box(const pointcloud::PointCloud& cloud, const std::vector<int>& indices, double ground_margin_m);

/// Class and score from the fitted box and its point count; sizes below the class prior
/// are completed (the box grows away from the sensor, the side it cannot see).
/// Returns a detection with Category::Unknown when nothing fits (to be dropped).
Detection classify_cluster(const ClusterBox& seen, const ClassifyConfig& cfg);

/// Exact shortcut before fit_box: true when the cluster's axis-aligned extents (metres)
/// already rule out every class, so that classify_cluster(fit_box(...)) would give Unknown.
/// Any enclosing rectangle has a diagonal >= max(extent_x, extent_y), hence a length
/// >= that / sqrt(2); the height is the one fit_box will find.
bool surely_unknown(double extent_x_m, double extent_y_m, double height_m, const ClassifyConfig& cfg);

struct DetectTimings {
  double preprocess_ms = 0, ground_ms = 0, cluster_ms = 0, boxes_ms = 0;
  std::size_t input_points = 0, kept_points = 0, obstacle_points = 0, clusters = 0;
};

/// The whole chain; detections sorted by decreasing score. An empty or all-ground cloud
/// gives no detection.
std::vector<Detection> detect(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg, DetectTimings* timings = nullptr);

}  // namespace mot3d::detect
