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
};

/// Rigid 2D pose of the ego vehicle in a world frame: world <- ego.
/// z is carried so that boxes keep their height above the ground plane.
struct EgoPose {
  double x = 0, y = 0, z = 0;  ///< metres
  double yaw = 0;              ///< radians
};

/// What the tracker reports about one tracklet after a frame.
struct TrackReport {
  std::int64_t id = 0;
  Category category = Category::Unknown;
  Box3D box;                    ///< filtered box, in the frame detections were given in
  double confidence = 0;        ///< paper eq. 2, in [0, 1]
  bool high_confidence = false; ///< confidence >= tau_c
  bool associated = false;      ///< got a detection this frame (local or global stage)
  bool reported = false;        ///< passes the output policy (see OutputPolicy)
  double score = 0;             ///< score written to result files (OutputPolicy::score)
  int detection_index = -1;     ///< index into this frame's detections, -1 if none
  std::int64_t birth_frame = 0;
  int num_associated = 0;       ///< L: frames with an associated detection
  int num_missed = 0;           ///< W: frames since birth without one
  double speed = 0;             ///< metres per second (ground plane)
  Eigen::VectorXd state;        ///< full filter state (see MotionModelKind for indices)
  Eigen::MatrixXd covariance;   ///< full filter covariance
  /// Prediction to the next frame (t + predict_dt): position mean and 2x2 covariance
  /// of (x, y), metres and square metres. Filled when TrackerConfig::report_prediction.
  Eigen::Vector2d predicted_xy = Eigen::Vector2d::Zero();
  Eigen::Matrix2d predicted_cov_xy = Eigen::Matrix2d::Zero();
};

/// Result of one Tracker::step.
struct FrameResult {
  std::int64_t frame = 0;
  double time = 0;                  ///< seconds
  std::vector<TrackReport> tracks;  ///< every live tracklet; filter on `reported` for output
};

}  // namespace mot3d
