// Classical LiDAR object detector built on PCL: crop and voxel grid, ground removal,
// clustering, an oriented box per cluster and a class with a score. The stages are public
// so that each can be tested and measured on its own; detect() chains them.
// Input and output are in the sensor frame (x forward, y left, z up, metres).
#pragma once

#include "mot3d/detect_config.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/types.hpp"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace mot3d::detect {

/// Crop (range, height) then voxel grid: io's filters, the ones the renderer uses.
pointcloud::PointCloud preprocess(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg);

/// 1 for ground points, 0 for the rest (same order as `cloud`). With cfg.sensor_height_m 0,
/// the height is measured on `cloud`.
std::vector<std::uint8_t> classify_ground(const pointcloud::PointCloud& cloud, const GroundConfig& cfg);

/// The LiDAR's height above the road in one scan (metres, > 0): minus the most common height
/// (0.1 m bins from 6 m below the sensor to its height, refined to the mean within a bin) of
/// about 8192 points strided over the scan that lie 3-20 m away, where the road holds more
/// returns than anything else whatever the mount. A low percentile would follow a tilted or
/// sloping road's low side. nullopt when no point lies there, or the level is not below the
/// sensor.
std::optional<double> measured_sensor_height(const pointcloud::PointCloud& scan);

/// What a frame uses for the height: cfg.sensor_height_m when set, else the scan's measured
/// one, else GroundConfig::kFallbackSensorHeightM (a scan with nothing 3-20 m away).
double sensor_height_for(const pointcloud::PointCloud& scan, const GroundConfig& cfg);

/// Point indices of each cluster (clusters below min_points or above max_points dropped).
std::vector<std::vector<int>> cluster_points(const pointcloud::PointCloud& cloud, const ClusterConfig& cfg);

/// Merges the fragments of one object (cfg.cluster.fragment_gap_m; nothing when 0), in the
/// order of their first cluster; each merged cluster's indices sorted. A wheel stands on the
/// road cfg.ground.sensor_height_m below the sensor (detect_stages sets it for the frame; 0
/// here: GroundConfig::kFallbackSensorHeightM).
void merge_fragments(const pointcloud::PointCloud& cloud, std::vector<std::vector<int>>& clusters, const DetectorConfig& cfg);

/// Whether a cluster's highest point (at `top_z_m`, sensor frame, horizontal range
/// `top_range_m`) lies within cfg.classify.top_cut_margin_m of the top of what the sensor
/// sees there: the upper beam (fov_top_deg), or the crop's max_z_m less one beam step at
/// that range (beam_step_deg). Such a cluster is taller than seen (a pole, a trunk, a wall,
/// a truck). False when the margin is 0.
bool top_cut(double top_z_m, double top_range_m, const DetectorConfig& cfg);

/// Oriented box of one cluster as seen: heading from an L-shape fit (the rectangle around
/// the bird's-eye-view convex hull whose edges the points lie closest to; length along the
/// longer side), height from the points down to `ground_margin_m` below the lowest one.
struct ClusterBox {
  Box3D box;
  int points = 0;
  double range_m = 0;  ///< horizontal distance of the box centre
  /// Height profile along the length: the highest point of each 0.4 m slice (slices with
  /// 2 points or more), max minus min, metres. A car seen from the side steps from bonnet
  /// to cabin; a hedge, a wall or a fence is flat on top. Infinity: not measured (no check).
  double top_step_m = std::numeric_limits<double>::infinity();
  /// The same along the width: a car seen from ahead or behind steps from its bonnet or
  /// boot to its roof across the face it shows, along its true length.
  double top_step_across_m = std::numeric_limits<double>::infinity();
  /// Range of the nearest point 0.7 to 1.2 m above the cluster's lowest point, less that of
  /// the nearest among its lowest 0.35 m (metres). A cyclist seen from behind or ahead has
  /// its wheel nearer the sensor than the rider's torso (0.5 m or more); a person's legs and
  /// torso are at one depth. -Infinity: fewer than 2 points in either band.
  double depth_step_m = -std::numeric_limits<double>::infinity();
};
ClusterBox fit_box(const pointcloud::PointCloud& cloud, const std::vector<int>& indices, double ground_margin_m);

/// Which rule dropped a cluster (DetectStages::dropped_by), in the order they are tried.
enum class DropRule {
  None,         ///< not dropped
  NoClassSize,  ///< surely_unknown: its extents rule out every class before the box fit
  TopCut,       ///< top_cut: taller than seen (a pole, a trunk, a wall, a truck)
  Footprint,    ///< longer than max_footprint_m
  SizeWindow,   ///< its seen box fits no class's window
  CarShape,     ///< only the Car window fits, and the flat-top or narrow-along-sight rule says no car
  LowScore,     ///< a class fits, with a score below min_score
};
/// Class and score from the fitted box and its point count; sizes below the class prior
/// are completed (the box grows away from the sensor, the side it cannot see).
/// Returns a detection with Category::Unknown when nothing fits (to be dropped), and then
/// tells why in `dropped_by` when given.
/// `other_reading`, when given: for a car view whose heading is a guess, the box completed
/// with its length along the other seen side (reset otherwise).
Detection classify_cluster(const ClusterBox& seen, const ClassifyConfig& cfg, DropRule* dropped_by = nullptr,
                           std::optional<Box3D>* other_reading = nullptr);

/// Exact shortcut before fit_box: true when the cluster's axis-aligned extents (metres)
/// already rule out every class, so that classify_cluster(fit_box(...)) would give Unknown.
/// Any enclosing rectangle has a diagonal >= max(extent_x, extent_y), hence a length
/// >= that / sqrt(2); the height is the one fit_box will find.
bool surely_unknown(double extent_x_m, double extent_y_m, double height_m, const ClassifyConfig& cfg);

struct DetectTimings {
  double preprocess_ms = 0, ground_ms = 0, cluster_ms = 0, boxes_ms = 0;
  std::size_t input_points = 0, kept_points = 0, obstacle_points = 0, clusters = 0;
};

/// What every stage of the chain gave, for measuring the stages (eval::score_ground,
/// eval::score_clusters): `per_cluster[k]` is the detection of `clusters[k]`, of
/// Category::Unknown where the cluster was dropped.
struct DetectStages {
  pointcloud::PointCloud kept;             ///< after crop and voxel grid
  std::vector<std::uint8_t> ground;        ///< per point of `kept`
  pointcloud::PointCloud obstacles;        ///< the points of `kept` that are not ground
  std::vector<std::vector<int>> clusters;  ///< indices into `obstacles`
  std::vector<Detection> per_cluster;
  std::vector<DropRule> dropped_by;        ///< per cluster: what dropped it, DropRule::None if nothing
  double sensor_height_m = 0;              ///< what this frame used (sensor_height_for)
  DetectTimings timings;
};
DetectStages detect_stages(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg);

/// The whole chain; detections sorted by decreasing score. An empty or all-ground cloud
/// gives no detection.
std::vector<Detection> detect(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg, DetectTimings* timings = nullptr);

}  // namespace mot3d::detect
