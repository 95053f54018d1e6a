// The sequence model: one sequence's data as the commands see it, whatever the layout it
// came from. open_sequence() knows every layout rule of a KITTI-style tree (velodyne/SSSS,
// label_02, calib, poses, per-class detection folders, state exports, a file or a folder);
// open_nuscenes_scene() (nuscenes_sequence.hpp) makes the same model from a nuScenes scene.
// Boxes are converted at this boundary into the tracker's ground-plane frame and, with ego
// poses, into the world frame, so the layers above (eval, viewer, pipeline) never convert.
// Clouds are not read here: each frame names its file and ground_from_sensor() gives the
// transform; the pointcloud library reads one frame at a time.
#pragma once

#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/types.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::io {

/// Where one sequence's data lives. Each path is a file or a folder (then the sequence's
/// file in it is found by the layout rules); empty: not given.
struct SequenceSources {
  std::string points;       ///< folder of clouds: DIR/SSSS/*.bin (KITTI) or DIR/* directly, or one cloud
  std::string tracks;       ///< SSSS.jsonl state export or KITTI result file, or a folder of them
  std::string detections;   ///< detection file, or folder (SSSS.txt or <prefix>_<Class>/SSSS.txt)
  std::string ground_truth; ///< KITTI label file or label_02 folder
  std::string calib;        ///< KITTI calib file or folder: velodyne -> camera -> ground frame
  std::string poses;        ///< poses file or folder (`frame time_s x y z yaw` per line)
  std::string sequence;     ///< SSSS; empty: the only or first one found
  std::optional<std::int64_t> first_frame, last_frame;  ///< inclusive range
};

/// A labelled object (KITTI label, nuScenes annotation) in the ground-plane frame.
struct LabelledBox {
  std::int64_t id = -1;
  std::string type;  ///< as labelled: Car, Van, Pedestrian, ...
  Box3D box;
};

/// Everything known about one frame. Boxes, predictions and covariances are in the scene
/// frame: the world frame (by `ego`) when the sequence has ego poses, else the ego frame.
struct SequenceFrame {
  std::int64_t frame = 0;
  double time = 0;                         ///< seconds
  std::vector<TrackReport> tracks;
  bool tracks_have_confidence = true;      ///< false for plain KITTI result files
  bool tracks_have_prediction = true;      ///< false when there is no covariance
  std::vector<Detection> detections;
  std::vector<LabelledBox> ground_truth;
  EgoPose ego;                             ///< scene <- ego; identity when there are no poses
  /// Track ID -> label text shown instead of "ID category" (nuScenes: "tracking_id class");
  /// null or an ID not in it: "ID category".
  std::shared_ptr<const std::map<std::int64_t, std::string>> track_names;
  /// What the whole sequence has (not just this frame), so that a legend does not flicker.
  bool sequence_has_tracks = true, sequence_has_detections = true, sequence_has_ground_truth = true;
};

struct Sequence {
  std::string name;
  std::vector<SequenceFrame> frames;               ///< consecutive frame numbers
  std::size_t begin = 0;                           ///< first frame of the requested range (earlier
                                                   ///< ones only feed trails and a camera)
  std::map<std::int64_t, std::string> cloud_files; ///< frame -> cloud file
  std::optional<KittiCalib> calib;
  /// frame -> ego <- sensor (nuScenes calibrated_sensor, metres), used without calib.
  std::map<std::int64_t, Eigen::Isometry3d> ego_from_sensor;
  bool has_tracks = false, has_detections = false, has_ground_truth = false;
  double fps = 10;                                 ///< from timestamps when there are any
};

/// Reads the small files (tracks, detections, labels, calib, poses) and lists the clouds.
/// Throws mot3d::io::ParseError (bad files) or std::runtime_error (nothing there, missing
/// sequence, a path of the wrong kind) with a message naming the path.
Sequence open_sequence(const SequenceSources& sources);

/// The per-sequence files of the KITTI-style layout: DIR/SSSS.txt (labels, results,
/// detections, calibration, poses), DIR/SSSS.jsonl (state exports), DIR/SSSS.trace.jsonl.
enum class SequenceFile { Text, StateExport, Trace };
/// "0000.txt", "0000.jsonl", "0000.trace.jsonl".
std::string sequence_file_name(const std::string& sequence, SequenceFile kind);
/// A path argument that is the sequence's file itself, or a folder holding it. Throws
/// std::runtime_error naming the path and `what` ("calibration", "--trace", ...) when
/// neither exists.
std::string sequence_file_for(const std::string& file_or_dir, const std::string& sequence, SequenceFile kind,
                              const std::string& what);
/// The sequence names of the files of a kind in a folder, sorted.
std::vector<std::string> sequences_with(const std::string& dir, SequenceFile kind);

/// The sequence name of a bare folder of clouds (`mot3d detect`, `mot3d run`): the folder's
/// name when it is four digits (KITTI velodyne/SSSS), else "0000".
std::string cloud_sequence_name(const std::string& points_dir);
/// The sequences of a folder of cloud folders (KITTI velodyne/: SSSS/*.bin): its four-digit
/// sub-folders, sorted. Throws std::runtime_error naming `points_root` when there are none.
std::vector<std::string> cloud_sequences(const std::string& points_root);
/// A calibration argument that is a file, or a folder holding SSSS.txt.
KittiCalib read_calib_for(const std::string& file_or_dir, const std::string& sequence);
/// A poses argument that is a file, or a folder holding SSSS.txt.
std::map<int, StampedPose> read_poses_for(const std::string& file_or_dir, const std::string& sequence);

/// scene <- sensor for a frame's cloud: ground <- velodyne (with calib) or ego <- sensor
/// (nuScenes), then the frame's ego pose.
Eigen::Isometry3d scene_from_sensor(const Sequence& sequence, const SequenceFrame& frame);

/// Moves a frame's boxes, predictions and prediction covariances from its ego frame into
/// the scene frame by `frame.ego` (scene <- ego, planar).
void move_to_scene_frame(SequenceFrame& frame);

/// Frames per second from frame -> time (seconds): 1 / the median time step per frame
/// number; `fallback` without two increasing frames.
double frame_rate_of(const std::map<std::int64_t, double>& times, double fallback);

/// Parses "A:B", "A:", ":B", "A" (inclusive frame numbers).
void parse_frame_range(const std::string& text, std::optional<std::int64_t>& first,
                       std::optional<std::int64_t>& last);

}  // namespace mot3d::io
