// Tracks every sequence of a KITTI-format detection folder (sequences in parallel) and
// writes the KITTI result files, and optionally state exports and association traces.
#pragma once

#include "mot3d/config.hpp"
#include "mot3d/types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mot3d::pipeline {

struct KittiTrackJob {
  std::string detections;              ///< file or folder, see io::DetectionSource
  std::vector<Category> classes;       ///< tracked classes
  std::vector<std::string> sequences;  ///< empty: every sequence found
  std::string output;                  ///< folder for SSSS.txt results (KITTI camera frame)
  std::string calib;                   ///< optional folder of SSSS.txt calibrations
  std::string poses;                   ///< optional folder of SSSS.txt ego poses
  std::string export_states;           ///< optional folder for SSSS.jsonl
  std::string trace;                   ///< optional folder for SSSS.trace.jsonl
  TrackerConfig config;
  double frame_rate = 10.0;            ///< Hz, when there are no pose timestamps
  int jobs = 0;                        ///< sequences in parallel; 0: hardware threads
};

struct TrackSummary {
  std::size_t sequences = 0;
  long frames = 0;
  long tracks = 0;
  double seconds = 0;  ///< wall time of the tracking (after reading the inputs)
};

/// Reads and checks every input before anything is written, then tracks into staging
/// folders (io::OutputRun) that are renamed into place only when every sequence
/// succeeded; a second run into the same folder fails at once. `progress`
/// (optional) is called after each sequence with (done, total, name), serialised.
TrackSummary track_kitti_dataset(const KittiTrackJob& job,
                                 const std::function<void(int, int, const std::string&)>& progress = {});

}  // namespace mot3d::pipeline
