// Tracking a nuScenes database: one tracker per tracking class and scene, in the global
// frame, timestamps from the samples, written as a tracking submission.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/types.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mot3d::pipeline {

/// Which of the preset's three parameter sets a nuScenes tracking class uses:
/// car, truck, bus, trailer -> Car; pedestrian -> Pedestrian; bicycle, motorcycle -> Cyclist.
Category parameter_class(const std::string& tracking_class);

/// Keyframes (samples) per second: a predict_dt of one frame period is 0.5 s, the horizon
/// of the velocities written.
constexpr double kKeyframeRateHz = 2.0;

/// Detection score floors per tracking class (detections below are dropped before tracking).
std::map<std::string, double> default_score_floors();

/// `base` (the nuscenes preset by default) with the output the devkit rewards: it averages
/// each track's scores and interpolates its gaps, so newborn tracklets are reported and
/// every class writes the detection score.
TrackerConfig nuscenes_tracking_config(TrackerConfig base = nuscenes_preset());

struct NuScenesTrackOptions {
  TrackerConfig config = nuscenes_tracking_config();
  std::map<std::string, double> score_floor = default_score_floors();
};

struct NuScenesTrackStats {
  int scenes = 0, samples = 0;
  long detections = 0, detections_tracked = 0, boxes_written = 0;
};

/// Called after each tracker step: scene name, tracking class, the step's result and the
/// detections it got (global frame, tracker's Box3D convention).
using NuScenesFrameSink =
    std::function<void(const std::string& scene, const std::string& cls, const FrameResult&, const std::vector<Detection>&)>;

/// Tracks the detection submission on `scenes` (indices into db.scenes). Every sample of
/// those scenes must be in the detections (empty lists allowed); throws
/// std::invalid_argument otherwise. The result has every sample of the scenes, in scene
/// order; tracking ids are "<scene>_<class>_<n>", one class per id; tracking_score is the
/// preset's reported score; velocity is the filter's one-step prediction minus the
/// current position over the prediction horizon (m/s).
io::nuscenes::Submission track_nuscenes(const io::nuscenes::Database& db, const io::nuscenes::Submission& detections,
                                        const std::vector<int>& scenes, const NuScenesTrackOptions& options,
                                        NuScenesTrackStats* stats = nullptr, const NuScenesFrameSink& sink = {});

}  // namespace mot3d::pipeline
