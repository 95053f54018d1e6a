// `mot3d render --format nuscenes` as a library call: a nuScenes database, a tracking
// submission and optionally the tracker's state export -> one RenderJob per scene, each
// drawn by render_sequence into OUTPUT/<scene>/ (docs/nuscenes.md, "Rendering").
#pragma once

#include "mot3d/viewer/render_job.hpp"

#include <string>
#include <vector>

namespace mot3d::viewer {

struct NuScenesRenderJob {
  /// Everything but the sources: output_dir gets one sub-folder per scene; video, if set,
  /// is the MP4 of a single scene, or with several scenes names one per scene
  /// (nuscenes_video_path). sources.first_frame/last_frame select samples (0-based).
  RenderJob render;
  std::string dataroot, version;  ///< DATAROOT/VERSION/*.json
  std::string results;            ///< tracking submission (JSON)
  std::string states;             ///< folder of <scene>.jsonl state exports, empty = none
  std::vector<std::string> scenes;  ///< empty: every scene of the database
};

struct NuScenesRenderStats {
  int scenes = 0, frames = 0, frames_with_points = 0;
  double median_frame_ms = 0;     ///< over all drawn frames, load to encode
  std::string context;            ///< GL context used
};

/// `video` for one scene: itself when there is one scene, else FILE-<scene>.mp4 beside it.
std::string nuscenes_video_path(const std::string& video, const std::string& scene, std::size_t scene_count);

/// Throws (nothing rendered is kept by a caller that stages the output): io::ParseError
/// for malformed tables, submissions, state exports or clouds ("path:line: message"),
/// std::runtime_error / std::invalid_argument naming the file for inconsistent input
/// (unknown sample token or scene, a sample missing from the results, an export of
/// another scene). Progress counts frames over all scenes.
NuScenesRenderStats run_nuscenes_render(const NuScenesRenderJob& job, const RenderProgress& progress = {});

}  // namespace mot3d::viewer
