// Turns what is known about one frame (point cloud, tracker state, detections, ground
// truth, ego pose) into a FrameDrawing. Pure C++: no VTK, no GL, so it is unit-tested
// directly and compiles fast. Nothing here recomputes filtering: tracks, covariances and
// predictions are drawn as the tracker exported them.
#pragma once

#include "mot3d/io/sequence.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"
#include "mot3d/types.hpp"
#include "mot3d/scene/draw_list.hpp"
#include "mot3d/scene/style.hpp"

#include <array>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mot3d::viewer {

/// A ground-truth object in the ground-plane frame.
using GtObject = io::LabelledBox;

/// Everything drawn for one frame, all in the scene frame: the sequence model's frame and
/// its cloud, read for drawing (may be null).
struct FrameInput : io::SequenceFrame {
  std::shared_ptr<const pointcloud::PointCloud> points;
};

/// Tracks shown under a style (all live tracklets, or only reported ones).
std::vector<const TrackReport*> shown_tracks(const FrameInput& in, const Style& style);
/// Colour of a track under style.tracks.color_by: confidence through the colormap (its ID
/// colour when the input has no confidence), its identity colour from `identities`, or its
/// class colour.
Rgb track_color(const TrackReport& t, bool have_confidence, const Style& style, const IdentityColors& identities);

/// What a sequence's earlier frames leave for the next one, fed frame by frame in order:
/// past ground positions per track ID (trails) and each ID's identity colour.
class TrailBook {
 public:
  explicit TrailBook(int max_frames) : max_frames_(max_frames) {}
  void update(const FrameInput& in, const Style& style);
  /// Oldest first; empty when the ID has no history.
  const std::deque<Eigen::Vector2d>& trail(std::int64_t id) const;
  const IdentityColors& identities() const { return identities_; }

 private:
  struct Entry {
    std::deque<Eigen::Vector2d> xy;
    std::int64_t last_frame = 0;
  };
  int max_frames_;
  std::map<std::int64_t, Entry> trails_;
  IdentityColors identities_;
};

/// Camera framing that follows the ego smoothly (first-order filter on position and
/// heading with time constant CameraStyle::smoothing_s), so the view never jitters.
class CameraRig {
 public:
  void update(const EgoPose& ego, double time_s, const CameraStyle& style);
  EgoPose framing() const { return framing_; }

 private:
  bool started_ = false;
  double last_time_ = 0;
  EgoPose framing_;
  double unwrapped_yaw_ = 0;
};

/// Frames that decide the ground height: a render that gets its frames one at a time holds
/// this many before it draws.
inline constexpr int kGroundWindowFrames = 20;

/// Ground height (z of the road, metres) for a sequence, estimated once so that it never
/// jitters: the median bottom of the boxes of the first kGroundWindowFrames frames; without
/// boxes there, the densest 10 cm height layer of `cloud` below the sensor; else -1.65
/// (KITTI camera height).
double estimate_ground_z(const std::vector<FrameInput>& frames, const pointcloud::PointCloud* cloud);

/// Views for a window of width x height pixels under the style's view mode.
std::vector<View> make_views(const Style& style, const EgoPose& framing, double ground_z, int width,
                             int height);

/// The whole frame: geometry, labels, views, HUD and legend.
FrameDrawing build_frame(const FrameInput& in, const TrailBook& trails, const EgoPose& framing,
                         double ground_z, const Style& style, int width, int height);

/// Style sizes (line widths, point sizes, fonts) are for 720-pixel-high frames; taller
/// frames (figures at 2160 p) scale them up by height / 720 so they look the same. With
/// `dpi` set they are points instead: pixels = points * dpi / 72.
/// Called by build_frame and build_trajectories.
void scale_to_resolution(FrameDrawing& drawing, std::optional<double> dpi = std::nullopt);

/// Oriented ellipse of a 2x2 covariance at k standard deviations (Mahalanobis distance k),
/// as `segments` points on the ground plane (closed: last != first).
std::vector<Eigen::Vector2d> covariance_ellipse(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov,
                                                double k, int segments = 64);
/// The 8 corners of a box: bottom face then top face, each front-left, front-right,
/// rear-right, rear-left.
std::array<Eigen::Vector3d, 8> box_corners(const Box3D& b);

/// One accumulated figure of a whole sequence in BEV: panels of tracks (coloured by ID),
/// ground truth (by ID) and detections, each present only if the input has it.
FrameDrawing build_trajectories(const std::vector<FrameInput>& frames, double ground_z, const Style& style,
                                int width, int height);

}  // namespace mot3d::viewer
