// Public data model of mot3d.
//
// Frame convention (everything in include/mot3d and src/core): a right-handed
// ground-plane frame, x and y on the ground, z up, yaw about +z measured from +x,
// in radians wrapped to (-pi, pi]. Lengths in metres, times in seconds.
// Dataset frames (e.g. KITTI's rectified camera frame) are converted at the I/O
// boundary (src/io), never here.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mot3d {

/// Object classes the tracker knows. `Unknown` is never tracked.
enum class Category : std::uint8_t { Car = 0, Pedestrian = 1, Cyclist = 2, Unknown = 3 };
constexpr int kNumCategories = 3;

/// "Car", "Pedestrian", "Cyclist", "Unknown".
const char* to_string(Category c);
/// Case-insensitive parse; returns Unknown for anything else.
Category category_from_string(const std::string& s);

/// Which motion model a class uses (state layouts: StateField, state_index).
/// SeedCtrv / SeedCv are the filters of the seed paper's own code, run as that code runs them
/// on KITTI: in camera axes (x right, y down, z forward, heading about y), one fixed step per
/// frame, diagonal per-step noise (ClassConfig::step). In those axes its CTRV moves along the
/// heading in the camera x-y plane (lateral and vertical) and forward with a separate
/// constant velocity; the state is still exposed in the ground frame.
enum class MotionModelKind { CTRV, CV, SeedCtrv, SeedCv };

/// Named quantities of a filter state. CTRV: x = [x, y, z, yaw, v, yaw_rate, vz];
/// CV: x = [x, y, z, yaw, vx, vy, vz, yaw_rate] (metres, radians, m/s, rad/s). The
/// first four, the measured pose, are the same in both.
enum class StateField { X, Y, Z, Yaw, V, YawRate, Vx, Vy, Vz };
/// Index of `f` in the state of `model`, or -1 where the model does not hold it as a
/// state (V for CV, Vx and Vy for CTRV: TrackReport derives those).
int state_index(MotionModelKind model, StateField f);
/// Number of states: 7 (CTRV) or 8 (CV).
int state_size(MotionModelKind model);

/// Upright 3D box in the ground-plane frame.
struct Box3D {
  double x = 0, y = 0, z = 0;  ///< geometric centre, metres (z is the centre, not the bottom)
  double l = 0, w = 0, h = 0;  ///< length along the heading, width across it, height; metres
  double yaw = 0;              ///< heading about +z from +x, radians in (-pi, pi]
};

/// Axis-aligned image box in pixels (KITTI camera-2 image), used for output only.
struct Box2D {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
};

/// One detector output.
struct Detection {
  Box3D box;
  Category category = Category::Unknown;
  double score = 0;             ///< detector confidence, any monotone scale
  std::optional<Box2D> image_box;
  /// The detector's own estimate of the object's ground velocity (m/s, planar), in the
  /// axes of `box`: with an ego pose the tracker rotates it with the box. It is a velocity
  /// over the ground, not relative to the ego vehicle. Used when the class's
  /// MeasurementNoise::velocity is > 0 (nuScenes detectors give one; KITTI files do not).
  std::optional<Eigen::Vector2d> velocity;
};

/// Rigid 2D pose of the ego vehicle in a world frame: world <- ego.
/// z is carried so that boxes keep their height above the ground plane.
struct EgoPose {
  double x = 0, y = 0, z = 0;  ///< metres
  double yaw = 0;              ///< radians
};

/// What the tracker reports about one tracklet after a frame. Everything is in the frame
/// the detections were given in (the ego frame when Tracker::step got an ego pose, which
/// the tracker tracks in the world frame and converts back).
struct TrackReport {
  std::int64_t id = 0;
  Category category = Category::Unknown;
  Box3D box;                    ///< filtered box
  double confidence = 0;        ///< paper eq. 2, in [0, 1]
  bool high_confidence = false; ///< confidence > tau_c (strictly)
  bool associated = false;      ///< got a detection this frame (local or global stage)
  bool reported = false;        ///< passes the output policy (see OutputPolicy)
  double score = 0;             ///< score written to result files (OutputPolicy::score)
  int detection_index = -1;     ///< index into this frame's detections, -1 if none
  std::int64_t birth_frame = 0;
  int num_associated = 0;       ///< L: frames with an associated detection
  int num_missed = 0;           ///< W: frames since birth without one
  double speed = 0;             ///< metres per second (ground plane), |v()|
  MotionModelKind motion = MotionModelKind::CTRV;  ///< the model that produced state and covariance
  /// Full filter state and covariance, laid out as StateField says for `motion`; prefer
  /// the named accessors below, which do not depend on the layout.
  Eigen::VectorXd state;
  Eigen::MatrixXd covariance;
  /// Prediction to the next frame (t + predict_dt): position mean and 2x2 covariance
  /// of (x, y), metres and square metres. Filled when TrackerConfig::report_prediction.
  Eigen::Vector2d predicted_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d predicted_cov_xy = Eigen::Matrix2d::Zero();

  double x() const { return state(0); }    ///< metres
  double y() const { return state(1); }    ///< metres
  double z() const { return state(2); }    ///< metres
  double yaw() const { return state(3); }  ///< radians, (-pi, pi]
  /// Speed along the heading, m/s: CTRV's v (negative when moving backwards); for CV
  /// the norm of (vx, vy).
  double v() const { return value(StateField::V); }
  double yaw_rate() const { return value(StateField::YawRate); }  ///< rad/s
  double vz() const { return value(StateField::Vz); }             ///< m/s
  /// Any field, including the derived ones (CTRV's vx = v cos(yaw), CV's v).
  double value(StateField f) const;
  /// Covariance of (x, y, z, yaw): metres^2, metres x radians, radians^2.
  Eigen::Matrix4d pose_covariance() const { return covariance.topLeftCorner<4, 4>(); }
  /// Covariance of the listed fields, in that order (J P J^T; derived fields linearised
  /// at the current state).
  Eigen::MatrixXd covariance_of(const std::vector<StateField>& fields) const;
};

/// Result of one Tracker::step.
struct FrameResult {
  std::int64_t frame = 0;
  double time = 0;                  ///< seconds
  std::vector<TrackReport> tracks;  ///< every live tracklet; filter on `reported` for output
};

}  // namespace mot3d
