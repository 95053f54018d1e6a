// One scene of a nuScenes database as a Sequence (sequence.hpp): frame f is the scene's f-th
// sample (time order, time in seconds from the first sample), with the tracking
// submission's boxes, the annotations of the tracking classes as ground truth, the
// LIDAR_TOP cloud when its file exists, and optionally the tracker's state export.
//
// Frames: every box is converted at this boundary from the global frame into its
// sample's ego frame (io/nuscenes_frames.hpp, the sample's LIDAR_TOP ego pose) and the
// cloud is moved from the sensor into the ego frame (calibrated_sensor). SequenceFrame::ego
// is then the sample's planar ego pose relative to the scene's first sample, so that
// trails show true motion; the renderer frames each sample at its ego pose.
#pragma once

#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/io/sequence.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mot3d::io {

struct NuScenesSceneSources {
  const nuscenes::Database* db = nullptr;
  int scene = -1;                                   ///< index into db->scenes
  const nuscenes::Submission* results = nullptr;  ///< tracking submission
  std::string results_path;                         ///< for messages
  /// The scene's state export (`mot3d track --format nuscenes --export-states`), read with
  /// read_state_export; null: tracks come from the submission (no confidence, no
  /// covariance: coloured by ID).
  const std::vector<ExportedFrame>* states = nullptr;
  std::string states_path;                          ///< for messages
  std::optional<std::int64_t> first_frame, last_frame;  ///< inclusive sample indices
};

/// Throws std::runtime_error naming the file (results or states) when a sample of the
/// scene has no entry in the submission, or the export names another scene, a class that
/// is not a tracking class or a frame beyond the scene's samples.
Sequence open_nuscenes_scene(const NuScenesSceneSources& sources);

}  // namespace mot3d::io
