// Parameters of the point-cloud detector and of the LiDAR odometry: plain data with no
// dependencies, kept with the core's other configuration so that io's YAML reader
// (mot3d/io/detect_yaml.hpp) can fill it like TrackerConfig. Its namespace is the
// detector's; the header sits in core, at the top level like every core header. Sensor frame everywhere:
// x forward, y left, z up, origin at the LiDAR; metres, degrees where the name says so.
#pragma once

#include <array>
#include <string>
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
  /// LiDAR above the road (metres); seeds the innermost band and places a wheel's foot. 0:
  /// measured in each frame (measured_sensor_height in mot3d/detect/detector.hpp), so that a
  /// mount other than KITTI's needs no setting. Set it for a cloud with no road returns (a
  /// synthetic object alone), whose most common height is no road.
  double sensor_height_m = 0;
  /// Where no scan measures it (a cloud with nothing 3-20 m away, fragments merged alone):
  /// KITTI's mount.
  static constexpr double kFallbackSensorHeightM = 1.73;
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
  /// Pieces of at least this many points take part in the fragment merge (a far cyclist's
  /// wheel or head, a few returns each); clusters still need min_points after it. At least 1.
  int min_fragment_points = 3;
  int max_points = 25000;
  /// conditional: clusters closer than tol + merge_gap_m are merged when both are at least
  /// merge_min_extent_m long in x or y (faces split by voxel quantisation); 0 turns it off
  double merge_gap_m = 0.05;
  double merge_min_extent_m = 1.2;   ///< longer than a pedestrian (classify: at most 1.1 m); cyclists side on are not
  /// Fragments of one object (a car's roof and bonnet seen from above, whose scan lines lie
  /// farther apart than the rule; the side of a cyclist seen edge on) merge when their
  /// bird's-eye gap is at most this and the union still fits a car's footprint (the Car
  /// window's length and width), provided one of them is flat (< 0.7 m high) or their gap
  /// runs along the line of sight (within fragment_radial_deg; 0: not by that). 0 turns it off.
  double fragment_gap_m = 1.0;
  double fragment_radial_deg = 20.0;
  /// Faces of one stepped body seen end on (a car's rear or front below its cabin's, set
  /// back by the boot or bonnet; a van's cab below its box) merge across a larger gap, up
  /// to this, when the gap runs along the line of sight, the far piece shows above the near
  /// one and both span most of the same width across the line of sight. 0 turns it off.
  double fragment_stacked_gap_m = 1.5;
  /// A piece at most this thick on the ground plane, at most 0.8 m high and 0.9 m long, is
  /// taken for a bicycle wheel: pieces within fragment_gap_m join it, people-sized ones
  /// included, while the union fits the Cyclist window. 0 turns it off.
  double wheel_max_width_m = 0.08;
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
  ClassShape pedestrian{{0.15, 1.1}, {0.0, 0.9}, {1.0, 2.1}, {0.7, 0.6, 1.75}, 40};  // width from 0: a person seen as one flat face
  ClassShape cyclist{{1.1, 2.2}, {0.0, 1.0}, {1.3, 2.1}, {1.8, 0.6, 1.75}, 50};  // width from 0: a bicycle seen edge on
  double min_score = 0.15;           ///< detections below are dropped
  double max_footprint_m = 8.0;      ///< longer side above this: static structure
  /// Clusters whose highest point lies within top_cut_margin_m of the top of what the
  /// sensor sees there are taller than seen: poles, trunks, walls, trucks. They are dropped.
  /// That top is the upper beam (fov_top_deg) or the crop's max_z_m; below the crop's, the
  /// next beam up (beam_step_deg higher) may already be above it, so its margin grows by
  /// range * tan(beam_step_deg). 0 turns it off.
  double top_cut_margin_m = 0.03;
  double beam_step_deg = 0.42;       ///< elevation between neighbouring beams (HDL-64: 26.9 / 63)
  /// A car whose two seen sides are both at most its prior width + 0.5 m (a rear or front
  /// face with a bit of roof, a corner): its length is taken along the side nearer the line
  /// of sight, as for the cars ahead, behind and oncoming that most such views are. Off: the
  /// longer seen side is the length unless the shorter is under 1 m.
  bool car_length_along_sight = true;
  /// Before that rule: an ambiguous car view at least 0.8 m deep whose height profile steps
  /// this much more along one seen side than along the other (ClusterBox::top_step_m and
  /// top_step_across_m: bonnet or boot up to the roof) has its length along that side. Cars
  /// in a perpendicular parking row, seen front or back on, break the line-of-sight rule. 0
  /// turns it off.
  double car_length_by_profile_m = 0.15;
  /// Two objects do not overlap: an ambiguous car view whose completed box, shrunk by
  /// car_overlap_shrink_m on every side, holds at least car_overlap_min_points points of other
  /// clusters (at the box's heights) while the box completed with its length along the other
  /// seen side holds none takes that other reading. A front of a perpendicular parking row,
  /// seen from the lane along the line of sight, otherwise reaches into the next car of the row.
  /// 0 points turns it off.
  int car_overlap_min_points = 6;
  double car_overlap_shrink_m = 0.4;
  /// Score factor of such an ambiguous car view (its heading, hence its box, is a guess), so
  /// that whole views rank above it; 1 leaves the score as it is.
  double car_ambiguous_score_factor = 0.6;
  /// A cluster seen over at least 2.5 m whose height profile is flatter than this
  /// (ClusterBox::top_step_m) is a hedge, wall or fence, not a car. 0 turns it off.
  double car_min_top_step_m = 0.35;
  /// A cluster no longer and wider than a cyclist whose long side lies within this angle of
  /// the line of sight is no car: a car seen that way would show its front or back across the
  /// ray, so it is a cyclist (or a narrow thing) seen from the side ahead of the sensor. 0 turns it off.
  double car_narrow_along_sight_deg = 15.0;
  /// A pedestrian-sized cluster whose torso band lies at least this much farther from the
  /// sensor than its lowest points (ClusterBox::depth_step_m) is a cyclist seen from behind
  /// or ahead, its length along the line of sight. 0 turns it off.
  double cyclist_min_depth_step_m = 0.25;
  /// A car view no longer than its prior width + 0.5 m, or a person view longer than the
  /// person prior, whose height profile steps at least this much (ClusterBox::top_step_m)
  /// and which fits the Cyclist window is a cyclist seen from the side: the rider's head
  /// above the wheels ahead and behind. 0 turns it off.
  double cyclist_min_top_step_m = 0.9;
  double fov_top_deg = 2.0;          ///< elevation of the highest beam (HDL-64: +2; HDL-32: +10.7; VLP-16/32: +15)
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
  double max_range_m = 60.0;
  double min_range_m = 3.0;
  /// NDT: every point of both scans at this leaf (at 0.6 m NDT lost the street drive).
  double ndt_voxel_leaf_m = 1.0;
  /// GICP: points above the ground (gicp_ground_margin_m) at this leaf. Coarser grids alias
  /// with regular structure (a parking row's cars 2.7 m apart, a row of trees): 0.6 m has the
  /// smallest worst-case error over the simulator scenes (bench/RESULTS.md, Odometry).
  double gicp_voxel_leaf_m = 0.6;
  /// GICP: points less than this (metres) above the scan's ground level are the ground,
  /// voxelised at gicp_ground_voxel_leaf_m. The level is measured in each scan (the most common
  /// height 3-20 m away, 0.1 m bins: measured_sensor_height), so no mount is assumed. At the
  /// fine leaf the ground's scan rings, which travel with the sensor, hold the registration
  /// still where little else stands (a parking lot: 19 m short after 24 m); NDT's cells
  /// already average them.
  double gicp_ground_margin_m = 0.5;
  /// GICP: the ground's leaf. Cells spanning several rings keep its hold on height, roll and
  /// pitch without the rings' pull (1.5 m aliased again on the parking lot). 0: left out.
  double gicp_ground_voxel_leaf_m = 2.0;
  /// Points on detected objects are left out of the registration: inside an object's box
  /// footprint (any class) or within this many metres of it. Objects may move, and one that
  /// moves with the ego holds the registration to it; on the simulator scenes this halved the
  /// worst-case error (bench/RESULTS.md). Negative (down to -1): every point is kept.
  double object_margin_m = 0.3;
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
DetectorConfig detector_preset_64();
/// 16/32-beam sensors (VLP-16/32, HDL-32): rings 1-2 degrees apart, so neighbour distances
/// grow faster with range and fewer points make a full score.
DetectorConfig detector_preset_16_32();
/// Turns off the stages chosen on the 64-beam simulator scenes (fragment merge, stacked faces,
/// wheels, clutter rules, the car-heading and cyclist rules) and restores the class windows
/// they widened: the detector as it was before them. The vlp32 preset and the stage benchmark's
/// "before" row use it; keep it in step when a stage is added.
void without_scene_rules(DetectorConfig& c);
/// "hdl64" (also "64") or "vlp32" (also "vlp16", "16", "32").
DetectorConfig detector_preset(const std::string& name);
/// Throws mot3d::FieldError naming the first bad field (its YAML key under `detector`).
void validate(const DetectorConfig& c);
/// Throws mot3d::FieldError naming the first bad field (its YAML key under `odometry`).
void validate(const OdometryConfig& c);

}  // namespace mot3d::detect
