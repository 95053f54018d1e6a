// From a folder of raw point clouds to tracks: detect -> odometry -> track -> state export
// -> render, each stage's output kept on disk so that any stage can be rerun alone:
//   OUT/detection/det_<Class>/SSSS.txt   AB3DMOT detections (mot3d track --detections OUT/detection)
//   OUT/poses/SSSS.txt                   frame time_s x y z yaw (mot3d track --poses OUT/poses)
//   OUT/tracks/SSSS.txt                  KITTI tracking results
//   OUT/states/SSSS.jsonl                tracker state export (mot3d render --tracks)
//   OUT/render/frames/NNNNNN.png, and the video (default OUT/video.mp4)
// Boxes are in the LiDAR frame, or in KITTI's camera frame when a calibration is given.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/detect/config.hpp"
#include "mot3d/io/kitti.hpp"

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::pipeline {

/// Stage name ("detect", "track", "render"...), frames done, frames in total.
using StageProgress = std::function<void(const std::string& stage, int done, int total)>;

/// The sequence name `mot3d run` and `mot3d detect` use: the cloud folder's name when it
/// is four digits, else "0000".
std::string sequence_name_for(const std::string& points_dir);
/// A calibration argument that is a file, or a folder holding SSSS.txt.
io::KittiCalib read_calib_for(const std::string& file_or_dir, const std::string& sequence);

struct DetectRequest {
  std::string points;                     ///< folder of clouds
  std::string output;                     ///< detection folder: det_<Class>/SSSS.txt go here
  std::string sequence;                   ///< empty: sequence_name_for(points)
  std::optional<io::KittiCalib> calib;    ///< camera frame output when set
  detect::DetectorConfig detector;
  /// Also run LiDAR odometry on the same clouds (read once) and write OUTPUT_POSES/SSSS.txt.
  std::optional<detect::OdometryConfig> odometry;
  std::string poses_output;
  double frame_rate = 10;                 ///< Hz; pose timestamps = frame / frame_rate
  StageProgress progress;
};

struct DetectResult {
  std::string sequence;
  int frames = 0;
  std::array<std::size_t, kNumCategories> detections{};  ///< per class
  std::vector<double> read_ms, detect_ms, odometry_ms;   ///< per frame
  std::map<int, int> frame_detections;                  ///< frame -> count
};

/// Reads every cloud, detects (and registers), then writes the files: a bad cloud stops
/// the run before anything is written. An empty or all-ground cloud gives no detection.
DetectResult detect_sequence(const DetectRequest& request);

/// What the renderer needs (the CLI calls mot3d::viewer::run_render with it).
struct RenderInputs {
  std::string points, states, detections, calib, poses, sequence, output_dir, video;
};

struct RunRequest {
  std::string points, output;
  std::string video;                      ///< empty: OUT/video.mp4
  std::string calib;                      ///< file or folder; empty: LiDAR frame
  std::string poses;                      ///< file or folder of given poses; empty: odometry
  std::string sequence;                   ///< empty: sequence_name_for(points)
  detect::DetectorConfig detector;
  detect::OdometryConfig odometry;
  TrackerConfig tracker = ground_preset();
  double frame_rate = 10;
  /// Rendering, provided by the caller (the renderer sits above this library); empty: none.
  std::function<void(const RenderInputs&)> render;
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
  std::vector<StageTime> stages;
  std::string video;              ///< empty when not rendered
};

RunSummary run_lidar_sequence(const RunRequest& request);

}  // namespace mot3d::pipeline
