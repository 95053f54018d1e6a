// Runs a Tracker over one KITTI-format sequence and turns its reports into result
// lines: the glue between the readers, the core and the writers.
#pragma once

#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/kitti.hpp"
#include "mot3d/io/poses.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/trace.hpp"
#include "mot3d/tracker.hpp"

#include <functional>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::pipeline {

struct SequenceInput {
  std::string name;                       ///< e.g. "0000"
  std::vector<io::KittiDetection> detections; ///< sorted by frame
  int num_frames = 0;                     ///< frames 0 .. num_frames-1 are stepped
  std::optional<io::KittiCalib> calib;        ///< for 2D boxes of coasting tracks
  std::map<int, io::StampedPose> poses;       ///< empty: no ego motion, time = frame / frame_rate
  double frame_rate = 10.0;               ///< Hz
  std::string poses_source;               ///< poses file, for error messages
};

/// Checks what track_sequence would otherwise find only mid-run: detections sorted and
/// inside 0 .. num_frames-1, and (with poses) one pose for every frame 0 .. num_frames-1.
/// Throws ParseError naming the poses file (or std::invalid_argument for the sequence).
void validate_sequence_input(const SequenceInput& in);

/// One sequence read as `mot3d track` reads it: the detections of `source` (its classes),
/// the calibration and ego poses when their files are given (empty: none); num_frames
/// covers the last detection and the last pose. Checked with validate_sequence_input.
SequenceInput read_sequence_input(const io::DetectionSource& source, const std::string& name,
                                  const std::string& calib_file, const std::string& poses_file, double frame_rate);

/// The 3D box written for tracklet `t` (output.box): the filter's, the associated detection's
/// (`det`, null when coasting: then the filter's) or the two blended by the confidence.
Box3D written_box(const TrackReport& t, const Detection* det, ReportedBox which);

/// The result lines `mot3d track` writes for one frame: every reported track of `r`, in
/// the KITTI camera frame, with the 3D box and 2D box `policy` asks for (`dets` are the
/// frame's detections as given to Tracker::step; `calib` may be null). Appended to `out`.
void append_kitti_results(int frame, const FrameResult& r, const std::vector<Detection>& dets,
                          const OutputPolicy& policy, const io::KittiCalib* calib,
                          std::vector<io::KittiObject>& out);

struct SequenceOutput {
  std::vector<io::KittiObject> results;  ///< reported boxes, KITTI camera frame
  int frames = 0;
  int tracks = 0;                    ///< distinct reported track IDs
};

/// One sequence tracked frame by frame: the tracker's reports become result lines (KITTI
/// camera frame). For callers that produce frames as they go (`mot3d run`); track_sequence
/// drives it over a whole SequenceInput.
class SequenceStepper {
 public:
  /// Resets `tracker`. `calib` gives the 2D boxes of coasting tracks.
  SequenceStepper(Tracker& tracker, std::optional<io::KittiCalib> calib);
  /// Steps one frame (time in seconds, pose world <- ego) with its detections in the
  /// tracking frame. Without `trace`, a frame with nothing alive and nothing seen is not
  /// stepped (stepping it changes nothing): then nullptr.
  const FrameResult* step(int frame, double time, const std::vector<io::KittiDetection>& detections,
                          const std::optional<EgoPose>& pose, FrameTrace* trace);
  /// The last stepped frame's detections, as the tracker saw them.
  const std::vector<Detection>& detections() const { return dets_; }
  const SequenceOutput& output() const { return out_; }
  SequenceOutput take_output() { return std::move(out_); }

 private:
  Tracker& tracker_;
  std::optional<io::KittiCalib> calib_;
  std::vector<Detection> dets_;
  FrameResult result_;
  SequenceOutput out_;
  std::set<std::int64_t> ids_;
};

/// Steps `tracker` (reset first) through the frames. Stretches of frames with neither
/// detections nor live tracks are skipped (stepping them changes nothing), so the work
/// follows the frames that hold data, not the largest frame number. With `on_trace`
/// every frame is stepped, so that the trace has one line per frame. `on_frame` (optional) sees each
/// frame's result and detections in the tracking frame, e.g. for a state export;
/// `on_trace` (optional) turns on the association trace and sees it every frame.
SequenceOutput track_sequence(
    Tracker& tracker, const SequenceInput& in,
    const std::function<void(const FrameResult&, const std::vector<Detection>&)>& on_frame = {},
    const std::function<void(const FrameTrace&)>& on_trace = {});

}  // namespace mot3d::pipeline
