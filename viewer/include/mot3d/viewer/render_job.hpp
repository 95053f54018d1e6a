// `mot3d render` as a library call: load a sequence, draw every frame, write PNG frames,
// an MP4, vector figures (PDF/SVG/EPS) and the trajectories figure. The CLI only fills RenderJob.
#pragma once

#include "mot3d/scene/events.hpp"
#include "mot3d/viewer/renderer.hpp"
#include "mot3d/scene/sequence.hpp"
#include "mot3d/scene/style.hpp"

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mot3d::viewer {

struct RenderJob {
  io::SequenceSources sources;
  /// Two or more named result sets (state exports or KITTI result files) drawn side by side
  /// in one frame, each in its own panel with the same cloud and camera; sources.tracks is
  /// not used then.
  std::vector<std::pair<std::string, std::string>> result_sets;
  /// Per result set (same order; may be shorter): its failures against the ground truth,
  /// marked in its own panel.
  std::vector<std::vector<FailureMark>> result_set_failures;
  std::string output_dir;        ///< frames go to OUTPUT/frames/NNNNNN.png
  std::string video;             ///< MP4 path, empty = none
  std::string style_file;        ///< YAML, empty = defaults
  std::optional<ViewMode> view;  ///< overrides the style
  std::optional<TrackColoring> color_by;  ///< overrides the style's tracks.color_by
  std::optional<double> dpi;     ///< overrides the style's dpi (sizes in points)
  /// Overrides the style's camera.smoothing_s (seconds; 0: every frame framed exactly at
  /// its ego pose, as the nuScenes render does for its 2 Hz samples).
  std::optional<double> camera_smoothing_s;
  int width = 1280, height = 720;
  bool write_frames = true;
  /// Also OUTPUT/<fmt>/NNNNNN.<fmt> for each: every view as vector graphics (GL2PS).
  std::set<VectorFormat> vector_formats;
  VectorOptions vector;
  bool trajectories = false;     ///< OUTPUT/trajectories.png, and .<fmt> for each vector format
  std::optional<double> fps;     ///< video frame rate; default from the data
  /// Read the next cloud and encode the previous frame on other threads while rendering
  /// (unset: on whenever the machine has 2 or more cores).
  std::optional<bool> overlap;
  /// Once true (a SIGINT/SIGTERM handler sets it), the render stops at the next frame with
  /// "<output>: interrupted" and the video's temporary is removed. Null: never.
  const std::atomic<bool>* stop = nullptr;

  // Association debugging (docs/debug.md).
  std::string trace;             ///< SSSS.trace.jsonl or a folder of them: merges marked on the frames
  std::vector<FailureMark> failures;  ///< ID switches, fragments, FPs, misses to mark
  bool lifecycle_marks = false;  ///< also mark terminations and births
  /// Draw only frames with an event of these kinds, each with `context_frames` around it.
  std::set<MarkKind> only_kinds;
  int context_frames = 3;
};

struct RenderStats {
  int frames = 0;
  int frames_with_points = 0;    ///< drawn frames that had a point cloud
  double fps = 0;
  double median_frame_ms = 0;    ///< wall time per frame, load to encode
  std::vector<double> frame_ms;  ///< that time for every drawn frame (any order)
  double median_encode_ms = 0;   ///< PNG and/or video write per frame
  bool overlapped = false;       ///< whether loading / encoding ran on other threads
  std::string context;           ///< GL context used
};

/// Progress: frames done, frames in total.
using RenderProgress = std::function<void(int done, int total)>;

RenderStats run_render(const RenderJob& job, const RenderProgress& progress = {});

/// The same for a sequence loaded elsewhere (job.sources is not read; e.g. a nuScenes scene).
RenderStats render_sequence(const RenderJob& job, const io::Sequence& sequence, const RenderProgress& progress = {});

/// A render whose frames arrive one at a time, in order (`mot3d run`: each cloud is read
/// once, by the detector, and drawn from memory). The same drawing, files and video as
/// run_render; the first kGroundWindowFrames frames are held until the ground height is
/// known (bounded memory). job.sources, trace, failures and only_kinds are not used.
class FrameStream {
 public:
  /// `sequence`: the run's sequence model without frames (name, calib, frame rate).
  FrameStream(const RenderJob& job, io::Sequence sequence);
  ~FrameStream();
  FrameStream(const FrameStream&) = delete;
  FrameStream& operator=(const FrameStream&) = delete;

  /// A frame in the scene frame and its cloud in the sensor frame (null: none).
  void push(const io::SequenceFrame& frame, const pointcloud::PointCloud* sensor_cloud);
  /// Draws what is held, waits for the encoder, closes the video.
  RenderStats finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mot3d::viewer
