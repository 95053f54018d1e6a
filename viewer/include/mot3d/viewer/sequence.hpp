// Loading what `mot3d render` draws for one sequence: tracker state exports (JSON lines) or
// KITTI result files, detections, ground truth, point clouds, calibration and ego poses,
// merged per frame and converted to the tracker's ground-plane frame.
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/io/pointcloud.hpp"
#include "mot3d/viewer/scene.hpp"

#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::viewer {

struct SequenceSources {
  std::string points;       ///< folder of clouds: DIR/SSSS/*.bin (KITTI) or DIR/* directly
  std::string tracks;       ///< SSSS.jsonl state export or KITTI result file, or a folder of them
  std::string detections;   ///< AB3DMOT detection file, or folder (SSSS.txt or *_Class/SSSS.txt)
  std::string ground_truth; ///< KITTI label file or label_02 folder
  std::string calib;        ///< KITTI calib file or folder: moves velodyne points to the camera frame
  std::string poses;        ///< poses file or folder (`frame time_s x y z yaw` per line)
  std::string sequence;     ///< SSSS; empty: the only or first one found
  std::optional<std::int64_t> first_frame, last_frame;  ///< inclusive range
};

struct Sequence {
  std::string name;
  std::vector<FrameInput> frames;                 ///< consecutive frame numbers, points not loaded
  std::size_t begin = 0;                          ///< first frame to draw (earlier ones only feed
                                                  ///< trails and the camera), from --frames
  std::map<std::int64_t, std::string> point_files;  ///< frame -> cloud file
  std::optional<io::KittiCalib> calib;
  /// frame -> ego <- sensor (nuScenes calibrated_sensor, metres): clouds are moved from the
  /// sensor into the ego frame by it (without calib).
  std::map<std::int64_t, Eigen::Isometry3d> ego_from_sensor;
  bool has_tracks = false, has_detections = false, has_ground_truth = false;
  double fps = 10;                                ///< from timestamps when there are any
};

/// Throws mot3d::io::ParseError (bad files) or std::runtime_error (nothing to render,
/// missing sequence) with a message naming the path.
Sequence load_sequence(const SequenceSources& sources);

/// Moves a frame's boxes, predictions and prediction covariances from its ego frame into
/// the scene frame by `frame.ego` (scene <- ego, planar).
void move_to_scene_frame(FrameInput& frame);

/// Reads a cloud for a frame, crops / downsamples it as styled, moves it into the
/// ground-plane frame (with calib: velodyne -> camera -> ground; with ego_from_sensor:
/// sensor -> ego) and by the ego pose.
std::shared_ptr<const io::PointCloud> load_frame_points(const Sequence& seq, const FrameInput& frame,
                                                        const PointStyle& style);

/// Frames per second from frame -> time (seconds): 1 / the median time step per frame
/// number; `fallback` without two increasing frames.
double frame_rate_of(const std::map<std::int64_t, double>& times, double fallback);

/// Parses "A:B", "A:", ":B", "A" (inclusive frame numbers).
void parse_frame_range(const std::string& text, std::optional<std::int64_t>& first,
                       std::optional<std::int64_t>& last);

}  // namespace mot3d::viewer
