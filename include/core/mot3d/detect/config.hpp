// Parameters of the point-cloud detector and of the LiDAR odometry: plain data with no
// dependencies, kept with the core's other configuration so that io's YAML reader
// (mot3d/io/detect_yaml.hpp) can fill it like TrackerConfig. Sensor frame everywhere:
// x forward, y left, z up, origin at the LiDAR; metres, degrees where the name says so.
#pragma once

#include "mot3d/field_error.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::detect {

enum class GroundMethod { RansacBands, Morphological };
enum class ClusterMethod { Euclidean, Conditional };
enum class OdometryMethod { Ndt, Gicp };

struct CropConfig {
  double min_range_m = 2.0;   ///< horizontal range; drops returns from the ego vehicle
  double max_range_m = 50.0;
  double min_z_m = -3.0;      ///< sensor frame (ground is about -height below the LiDAR)
  double max_z_m = 1.0;       ///< objects end ~0.6 m above a roof-mounted sensor; trees and walls above
};

struct GroundConfig {
  GroundMethod method = GroundMethod::RansacBands;
  double sensor_height_m = 1.73;     ///< LiDAR above the road; seeds the innermost band
  // RANSAC plane per sector x range band.
  int sectors = 16;                  ///< azimuth sectors of 360/sectors degrees
  std::vector<double> band_edges_m = {0, 6, 12, 18, 26, 36, 50, 80};  ///< horizontal range band edges
  double distance_threshold_m = 0.2;   ///< a point this close to its cell's plane is ground (kerbs too)
  double max_slope_deg = 15;         ///< planes steeper than this are not ground
  double max_step_m = 0.35;          ///< plane height jump allowed between adjacent bands
  double seed_margin_m = 0.4;        ///< candidate points: at most this above the inner plane
  int min_cell_points = 20;          ///< fewer candidates: the inner band's plane is reused
  int ransac_iterations = 60;
  // pcl::ProgressiveMorphologicalFilter.
  double pmf_cell_m = 0.5;
  double pmf_max_window_m = 6.0;
  double pmf_slope = 0.7;            ///< rise over run used to grow the height threshold
  double pmf_initial_distance_m = 0.15;
  double pmf_max_distance_m = 2.0;
};

struct ClusterConfig {
  ClusterMethod method = ClusterMethod::Conditional;
  double tolerance_m = 0.45;         ///< euclidean: fixed neighbour distance
  // conditional: neighbour distance grows with range (beam spacing grows with range)
  double min_tolerance_m = 0.08;
  double tolerance_per_m = 0.006;    ///< added per metre of horizontal range
  double max_tolerance_m = 0.35;   ///< also the kd-tree search radius: the main cost
  int min_points = 5;
  int max_points = 25000;
  /// conditional: clusters closer than tol + merge_gap_m are merged when both are at least
  /// merge_min_extent_m long in x or y (faces split by voxel quantisation); 0 turns it off
  double merge_gap_m = 0.05;
  double merge_min_extent_m = 1.2;   ///< longer than a pedestrian (classify: at most 1.1 m); cyclists side on are not
  int threads = 0;                   ///< conditional: workers for the neighbour searches; 0: every hardware thread
};

/// Size window of a class and the prior used to complete partly seen objects.
struct ClassShape {
  std::array<double, 2> length_m{};  ///< [min, max] of the longer footprint side
  std::array<double, 2> width_m{};   ///< [min, max] of the shorter side
  std::array<double, 2> height_m{};
  std::array<double, 3> prior_lwh_m{};  ///< typical l, w, h
  double full_score_points = 60;     ///< points at 10 m for a full-confidence score
};

struct ClassifyConfig {
  ClassShape car{{1.2, 6.5}, {0.0, 2.6}, {1.0, 2.3}, {4.3, 1.8, 1.55}, 150};
  ClassShape pedestrian{{0.15, 1.1}, {0.1, 0.9}, {1.0, 2.1}, {0.7, 0.6, 1.75}, 40};
  ClassShape cyclist{{1.2, 2.2}, {0.2, 1.0}, {1.3, 2.1}, {1.8, 0.6, 1.75}, 50};
  double min_score = 0.15;           ///< detections below are dropped
  double max_footprint_m = 8.0;      ///< longer side above this: static structure
};

struct DetectorConfig {
  std::string preset = "hdl64";
  CropConfig crop;
  double voxel_leaf_m = 0.1;         ///< below the smallest neighbour distance, or near objects split
  GroundConfig ground;
  ClusterConfig cluster;
  ClassifyConfig classify;
};

struct OdometryConfig {
  OdometryMethod method = OdometryMethod::Gicp;  ///< GICP with keyframes: less drift and faster (bench/RESULTS.md)
  double voxel_leaf_m = 1.0;         ///< downsampling of both scans before registration
  double max_range_m = 60.0;
  double min_range_m = 3.0;
  double ndt_resolution_m = 3.0;
  double ndt_step_m = 0.3;
  double gicp_max_correspondence_m = 1.5;
  int max_iterations = 30;
  double epsilon_m = 0.001;          ///< convergence: translation change per iteration
  bool constant_velocity_guess = true;  ///< initial guess: the previous frame's motion
  /// Scans are registered against a keyframe, replaced once the sensor is this far (metres) or
  /// this much turned (degrees) from it: a standing or slow ego then adds no error per scan
  /// (scan to scan, a stopped ego drifted 1.5 m to 43 m on the simulator). 0 and 0: every
  /// scan against the previous one.
  double keyframe_distance_m = 4.0;
  double keyframe_angle_deg = 10.0;
};

/// Dense 64-beam sensors (HDL-64, KITTI): fine voxels, tight clustering.
inline DetectorConfig detector_preset_64() { return DetectorConfig{}; }

/// 16/32-beam sensors (VLP-16/32, HDL-32): rings 1-2 degrees apart, so neighbour distances
/// grow faster with range and fewer points make a full score.
inline DetectorConfig detector_preset_16_32() {
  DetectorConfig c;
  c.preset = "vlp32";
  c.voxel_leaf_m = 0.1;
  c.ground.band_edges_m = {0, 6, 12, 20, 30, 45, 60};
  c.ground.min_cell_points = 10;
  c.cluster.min_tolerance_m = 0.2;
  c.cluster.tolerance_per_m = 0.03;
  c.cluster.max_tolerance_m = 1.0;
  c.cluster.tolerance_m = 0.7;
  c.cluster.min_points = 4;
  c.classify.car.full_score_points = 50;
  c.classify.pedestrian.full_score_points = 12;
  c.classify.cyclist.full_score_points = 15;
  return c;
}

/// "hdl64" (also "64") or "vlp32" (also "vlp16", "16", "32").
inline DetectorConfig detector_preset(const std::string& name) {
  if (name == "hdl64" || name == "64") return detector_preset_64();
  if (name == "vlp32" || name == "vlp16" || name == "16" || name == "32") return detector_preset_16_32();
  throw std::invalid_argument("unknown detector preset '" + name + "' (hdl64 or vlp32)");
}

/// Throws mot3d::FieldError naming the first bad field (its YAML key under `detector`).
inline void validate(const DetectorConfig& c) {
  auto need = [](bool ok, const std::string& field, const char* what) {
    if (!ok) throw FieldError("detector." + field, std::string("detector.") + what);
  };
  need(c.crop.min_range_m >= 0 && c.crop.max_range_m > c.crop.min_range_m, "crop.max_range_m",
       "crop: need 0 <= min_range_m < max_range_m");
  need(c.crop.max_z_m > c.crop.min_z_m, "crop.max_z_m", "crop: need min_z_m < max_z_m");
  need(c.voxel_leaf_m >= 0 && c.voxel_leaf_m <= 2, "voxel_leaf_m", "voxel_leaf_m must be in [0, 2] m");
  need(c.ground.sectors >= 1 && c.ground.sectors <= 360, "ground.sectors", "ground.sectors must be in [1, 360]");
  need(c.ground.band_edges_m.size() >= 2, "ground.band_edges_m", "ground.band_edges_m needs at least two edges");
  for (std::size_t i = 1; i < c.ground.band_edges_m.size(); ++i)
    need(c.ground.band_edges_m[i] > c.ground.band_edges_m[i - 1], "ground.band_edges_m", "ground.band_edges_m must increase");
  need(c.ground.distance_threshold_m > 0, "ground.distance_threshold_m", "ground.distance_threshold_m must be > 0");
  need(c.ground.max_slope_deg > 0 && c.ground.max_slope_deg < 60, "ground.max_slope_deg",
       "ground.max_slope_deg must be in (0, 60)");
  need(c.ground.ransac_iterations >= 1, "ground.ransac_iterations", "ground.ransac_iterations must be >= 1");
  need(c.ground.min_cell_points >= 3, "ground.min_cell_points", "ground.min_cell_points must be >= 3");
  need(c.ground.pmf_cell_m > 0 && c.ground.pmf_max_window_m >= c.ground.pmf_cell_m, "ground.pmf_cell_m",
       "ground: need 0 < pmf_cell_m <= pmf_max_window_m");
  need(c.cluster.tolerance_m > 0, "cluster.tolerance_m", "cluster.tolerance_m must be > 0");
  need(c.cluster.min_tolerance_m > 0 && c.cluster.max_tolerance_m >= c.cluster.min_tolerance_m, "cluster.min_tolerance_m",
       "cluster: need 0 < min_tolerance_m <= max_tolerance_m");
  need(c.cluster.tolerance_per_m >= 0, "cluster.tolerance_per_m", "cluster.tolerance_per_m must be >= 0");
  need(c.cluster.min_points >= 1 && c.cluster.max_points >= c.cluster.min_points, "cluster.min_points",
       "cluster: need 1 <= min_points <= max_points");
  need(c.cluster.merge_gap_m >= 0 && c.cluster.merge_gap_m <= 1, "cluster.merge_gap_m", "cluster.merge_gap_m must be in [0, 1] m");
  need(c.cluster.merge_min_extent_m >= 0 && c.cluster.merge_min_extent_m <= 100, "cluster.merge_min_extent_m",
       "cluster.merge_min_extent_m must be in [0, 100] m");
  need(c.cluster.threads >= 0 && c.cluster.threads <= 256, "cluster.threads", "cluster.threads must be in [0, 256]");
  const std::pair<const char*, const ClassShape*> shapes[] = {
      {"Car", &c.classify.car}, {"Pedestrian", &c.classify.pedestrian}, {"Cyclist", &c.classify.cyclist}};
  for (const auto& [name, s] : shapes) {
    const std::string k = std::string("classify.") + name + ".";
    need(s->length_m[0] >= 0 && s->length_m[1] > s->length_m[0], k + "length_m", "classify: each [min, max] window must have min < max");
    need(s->width_m[1] > s->width_m[0], k + "width_m", "classify: each [min, max] window must have min < max");
    need(s->height_m[1] > s->height_m[0], k + "height_m", "classify: each [min, max] window must have min < max");
    need(s->prior_lwh_m[0] > 0 && s->prior_lwh_m[1] > 0 && s->prior_lwh_m[2] > 0, k + "prior_lwh_m",
         "classify: priors must be > 0");
    need(s->full_score_points > 0, k + "full_score_points", "classify: full_score_points must be > 0");
  }
  need(c.classify.min_score > 0 && c.classify.min_score <= 1, "classify.min_score", "classify.min_score must be in (0, 1]");
}

/// Throws mot3d::FieldError naming the first bad field (its YAML key under `odometry`).
inline void validate(const OdometryConfig& c) {
  auto need = [](bool ok, const std::string& field, const char* what) {
    if (!ok) throw FieldError("odometry." + field, std::string("odometry.") + what);
  };
  need(c.voxel_leaf_m > 0, "voxel_leaf_m", "voxel_leaf_m must be > 0");
  need(c.max_range_m > c.min_range_m && c.min_range_m >= 0, "max_range_m", "need 0 <= min_range_m < max_range_m");
  need(c.ndt_resolution_m > 0, "ndt_resolution_m", "ndt_resolution_m must be > 0");
  need(c.ndt_step_m > 0, "ndt_step_m", "ndt_step_m must be > 0");
  need(c.gicp_max_correspondence_m > 0, "gicp_max_correspondence_m", "gicp_max_correspondence_m must be > 0");
  need(c.max_iterations >= 1, "max_iterations", "need max_iterations >= 1");
  need(c.epsilon_m > 0, "epsilon_m", "need epsilon_m > 0");
  need(c.keyframe_distance_m >= 0 && c.keyframe_distance_m <= 50, "keyframe_distance_m",
       "keyframe_distance_m must be in [0, 50] m");
  need(c.keyframe_angle_deg >= 0 && c.keyframe_angle_deg <= 180, "keyframe_angle_deg",
       "keyframe_angle_deg must be in [0, 180] degrees");
}

}  // namespace mot3d::detect
