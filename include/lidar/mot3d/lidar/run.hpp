// From a folder of raw point clouds to tracks, in memory: each cloud is read once, then
// detected (and registered by the odometry), and the frame flows on to the tracker and to
// the caller's frame sink (the renderer, which sits above this library). The files are side
// outputs, written through the run-level staging of io::OutputRun (nothing under a final
// name unless the whole run succeeds):
//   OUT/detection/det_<Class>/SSSS.txt   AB3DMOT detections (mot3d track --detections OUT/detection)
//   OUT/poses/SSSS.txt                   frame time_s x y z yaw (mot3d track --poses OUT/poses)
//   OUT/tracks/SSSS.txt                  KITTI tracking results
//   OUT/states/SSSS.jsonl                tracker state export (mot3d render --tracks)
// What flows in memory is rounded as the files are (io::as_written), so `mot3d run` gives
// the same files as `mot3d detect` followed by `mot3d track`. Boxes are in the LiDAR frame,
// or in KITTI's camera frame when a calibration is given.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/detect_config.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/pointcloud/pointcloud.hpp"

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::lidar {

/// Stage name ("detect", "track"...), frames done, frames in total.
using StageProgress = std::function<void(const std::string& stage, int done, int total)>;

struct DetectRequest {
  std::string points;                     ///< folder of clouds
  std::string sequence;                   ///< empty: io::cloud_sequence_name(points)
  std::optional<io::KittiCalib> calib;    ///< camera frame output when set
  detect::DetectorConfig detector;
  /// Also run LiDAR odometry on the same clouds (read once): a pose per frame.
  std::optional<detect::OdometryConfig> odometry;
  double frame_rate = 10;                 ///< Hz; pose timestamps = frame / frame_rate
  StageProgress progress;
};

/// One frame as the detection stage hands it on.
struct DetectedFrame {
  int frame = 0;
  std::vector<io::KittiDetection> detections;  ///< tracking frame, as written
  std::optional<io::StampedPose> pose;         ///< from the odometry, as written
  std::shared_ptr<const pointcloud::PointCloud> cloud;  ///< sensor frame, as read
};

struct DetectResult {
  std::string sequence;
  int frames = 0;
  std::array<std::size_t, kNumCategories> detections{};  ///< per class
  std::vector<double> read_ms, detect_ms, odometry_ms;   ///< per frame
  std::map<int, int> frame_detections;                  ///< frame -> count
};

/// Reads every cloud once, in frame order, detects (and registers) it and hands the frame
/// to `on_frame`. A bad cloud throws io::ParseError naming the file. An empty or all-ground
/// cloud gives no detection.
DetectResult detect_frames(const DetectRequest& request, const std::function<void(DetectedFrame&&)>& on_frame);

/// `mot3d detect`: detect_frames, then OUTPUT/det_<Class>/SSSS.txt through the run-level
/// staging (and OUTPUT_POSES/SSSS.txt with odometry; empty: none).
DetectResult detect_sequence(const DetectRequest& request, const std::string& output,
                             const std::string& poses_output = {});

/// A frame on its way to the renderer: the sequence model's frame (boxes in the scene
/// frame, as io::open_sequence gives them from the run's files) and its cloud.
struct RunFrame {
  io::SequenceFrame frame;
  std::shared_ptr<const pointcloud::PointCloud> cloud;  ///< sensor frame
};

/// Where the frames go (the CLI's renderer). The sequence model it gets describes the run's
/// outputs (name, calibration, frame rate; no frames): clouds are moved into the scene
/// frame by io::scene_from_sensor with it.
struct RunSink {
  virtual ~RunSink() = default;
  virtual void begin(const io::Sequence& sequence, const std::string& staging_folder) = 0;
  virtual void frame(RunFrame&& frame) = 0;
  /// After the last frame, before the outputs are moved into place.
  virtual void finish() = 0;
};

struct RunRequest {
  std::string points, output;
  std::string calib;                      ///< file or folder; empty: LiDAR frame
  std::string poses;                      ///< file or folder of given poses; empty: odometry
  std::string sequence;                   ///< empty: io::cloud_sequence_name(points)
  detect::DetectorConfig detector;
  detect::OdometryConfig odometry;
  TrackerConfig tracker = lidar_preset();
  double frame_rate = 10;
  RunSink* sink = nullptr;                ///< rendering; null: none
  StageProgress progress;
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct RunSummary {
  std::string sequence;
  int frames = 0;
  std::array<std::size_t, kNumCategories> detections{};
  int tracks = 0;                 ///< distinct reported track IDs
  int frames_with_tracks = 0;
  int tracks_longer_than_1s = 0;  ///< first to last reported frame > 1 s
  double median_detect_ms = 0, median_odometry_ms = 0;
  double seconds = 0;             ///< the whole run, wall
};

RunSummary run_sequence(const RunRequest& request);

}  // namespace mot3d::lidar
