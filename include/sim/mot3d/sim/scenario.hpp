// A synthetic driving scenario: ego path, actors, static occluders, sensor and detector
// model. Everything is in a world ground-plane frame (x, y on flat ground at z = 0, z up,
// yaw about +z) in metres, seconds and radians; the YAML loader converts degrees.
#pragma once

#include "mot3d/names.hpp"
#include "mot3d/types.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::sim {

struct Pose2D {
  double x = 0, y = 0;  ///< metres
  double yaw = 0;       ///< radians
};

/// One piece of a motion: constant turn rate and (optionally accelerating) speed.
struct MotionSegment {
  double duration = 0;            ///< seconds, > 0
  std::optional<double> speed;    ///< m/s set at the segment start (default: keep)
  std::optional<double> heading;  ///< radians set at the segment start (default: keep)
  double accel = 0;               ///< m/s^2 during the segment (speed clamped at 0)
  double yaw_rate = 0;            ///< rad/s during the segment
};

/// Initial pose and speed followed by segments; after the last segment the object keeps
/// going straight at its last speed. It exists only in [spawn_time, despawn_time].
struct Motion {
  Pose2D start;
  double speed = 0;  ///< m/s at spawn_time
  std::vector<MotionSegment> segments;
  double spawn_time = 0;                                        ///< seconds
  double despawn_time = std::numeric_limits<double>::infinity(); ///< seconds
};

struct MotionState {
  Pose2D pose;
  double speed = 0;     ///< m/s
  double yaw_rate = 0;  ///< rad/s
};

/// State at time t (seconds); nullopt outside [spawn_time, despawn_time].
std::optional<MotionState> motion_state(const Motion& m, double t);

/// KITTI label types the simulator produces. Truck is labelled but never detected
/// (the KITTI evaluator does not load it), like a PointRCNN car detector ignores trucks.
enum class ActorType { Car, Truck, Pedestrian, Cyclist };
/// Car, Truck, Pedestrian, Cyclist (the KITTI label types).
const NameTable<ActorType>& actor_type_names();
const char* to_string(ActorType t);
/// The tracker category a type is detected as (nullopt: never detected).
std::optional<Category> detected_category(ActorType t);

/// Geometry used by the ray caster; the labelled box is always the whole l x w x h.
/// Box also stands for walls, building blocks, hedges, poles and bollards; the others are
/// made of a few boxes (src/sim/shapes.cpp): a tree is a trunk under a crown, a sign a post
/// under a plate, a shelter a roof on a back wall and two side panels, a van a tall body,
/// a person legs under a torso and a head, a cyclist a rider on a bicycle (thin wheels).
enum class Shape { Box, Car, Truck, Van, Tree, Sign, Shelter, Person, Cyclist };
/// box, car, truck, van, tree, sign, shelter, person, cyclist
const NameTable<Shape>& shape_names();

/// Largest l, w, h (metres) a shape may have: a tree or sign the size of a building is a
/// typing error. Box (walls, buildings) is bounded by the sensor range instead.
struct ShapeLimits {
  double l_m, w_m, h_m;
};
ShapeLimits shape_limits(Shape shape);

struct Actor {
  std::string name;
  ActorType type = ActorType::Car;
  Shape shape = Shape::Box;
  double l = 4, w = 1.8, h = 1.5;  ///< metres
  double reflectivity = 0.6;       ///< LiDAR intensity in [0, 1]
  Motion motion;                   ///< pose = footprint centre on the ground
};

/// An unlabelled occluder (wall, pole, building, parked trailer...).
struct StaticObject {
  std::string name;
  Shape shape = Shape::Box;
  Pose2D pose;                     ///< footprint centre
  double l = 1, w = 1, h = 1;      ///< metres
  double base_z = 0;               ///< metres above the ground of the box bottom
  double reflectivity = 0.3;
};

/// Spinning multi-beam LiDAR (HDL-64-like defaults), mounted on the ego at `height`.
struct LidarConfig {
  int beams = 64;
  double elevation_min = -24.9 * 3.14159265358979323846 / 180;  ///< radians
  double elevation_max = 2.0 * 3.14159265358979323846 / 180;    ///< radians
  double azimuth_step = 0.2 * 3.14159265358979323846 / 180;     ///< radians
  double max_range = 120;   ///< metres
  double min_range = 1.0;   ///< metres (closer returns are dropped)
  double height = 1.73;     ///< metres above the ground
  double range_noise = 0.02;///< metres, standard deviation
  double dropout = 0.05;    ///< probability that a return is lost
  double ground_reflectivity = 0.2;
  int columns() const;      ///< rays per beam per revolution
};

/// Front camera (KITTI camera-2-like), at the LiDAR origin; only objects whose centre is
/// within +-fov/2 of the forward axis get labels and detections.
struct CameraConfig {
  double fov = 90 * 3.14159265358979323846 / 180;  ///< radians, horizontal
  double focal = 721.5377;                          ///< pixels
  double cx = 609.5593, cy = 172.854;               ///< pixels
  double width = 1242, height = 375;                ///< pixels
};

struct LabelConfig {
  double max_range = 80;  ///< metres: farther objects get no label and no detection
};

/// Detector model of one class (see detector.hpp for the formulas).
struct DetectorClassConfig {
  double p_max = 0.95;            ///< detection probability of a densely sampled object
  double points_half = 20;        ///< points at which p = p_max / 2 (and score density term 1/2)
  int min_points = 3;             ///< fewer points: never detected
  double position_sigma = 0.05;   ///< metres at range 0
  double position_sigma_per_m = 0.004;  ///< metres added per metre of range
  double size_sigma_rel = 0.04;   ///< relative std of l, w, h
  double yaw_sigma = 0.03;        ///< radians at range 0
  double yaw_sigma_per_m = 0.001; ///< radians per metre of range
  double flip_probability = 0.02; ///< heading off by pi
  double false_positives_per_frame = 0.2;  ///< Poisson mean
  double fp_score_min = 0.05, fp_score_max = 0.45;
  double score_noise = 0.05;      ///< std added to the quality-derived score
  double score_error_scale = 0.5; ///< metres: position error at which the accuracy term is 1/e
};

struct DetectorConfig {
  std::array<DetectorClassConfig, kNumCategories> classes{};  ///< indexed by Category
  double fp_range_min = 5, fp_range_max = 50;                 ///< metres
  const DetectorClassConfig& of(Category c) const { return classes[static_cast<int>(c)]; }
};

struct Scenario {
  std::string name = "scenario";
  std::string description;
  double duration = 10;    ///< seconds
  double frame_rate = 10;  ///< Hz
  std::uint64_t seed = 1;  ///< default seed (--seed overrides)
  Motion ego;              ///< pose of the LiDAR's footprint on the ground
  std::vector<Actor> actors;
  std::vector<StaticObject> statics;
  LidarConfig lidar;
  CameraConfig camera;
  LabelConfig labels;
  DetectorConfig detector;

  int num_frames() const;  ///< floor(duration * frame_rate + 1e-9), at least 1
};

/// Throws std::invalid_argument naming the first inconsistent field.
void validate(const Scenario& s);

}  // namespace mot3d::sim
