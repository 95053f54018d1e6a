// The options of `mot3d render`, apart from what it does with them: compiled into the
// plugin, which runs the command, and into the executable, which prints `render --help`
// without loading the renderer (visual_commands.hpp). Only plain data of the viewer's
// headers is used here, so the executable links nothing of the viewer.
#pragma once

#include "mot3d/viewer/render_job.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mot3d::cli {

struct RenderOptions {
  viewer::RenderJob job;
  std::string format = "kitti", view, color_by, size = "1280x720", frames;
  std::vector<std::string> tracks;  // PATH, or NAME=PATH each
  bool no_frames = false, quiet = false, no_overlap = false;
  bool pdf = false, svg = false, eps = false, points_vector = false, points_raster = false, text_as_paths = false;
  std::optional<double> dpi;
  // Association debugging.
  std::string results, category = "Car", failure_kinds = "id_switch,fragmentation,merge";
  double iou = 0.25;
  bool only_failures = false;
  std::optional<int> sheet, context;
  std::vector<viewer::FailureMark> failures;
  // Several KITTI sequences, each into OUTPUT/SSSS/, and the part of them a shard does.
  std::string sequences, shard;
  // nuScenes (--results is the tracking submission there).
  std::string dataroot, version, scenes, states;
};

/// Adds the `render` sub-command with every option bound to `o` (no callback).
CLI::App* define_render_options(CLI::App& app, RenderOptions& o);

}  // namespace mot3d::cli
