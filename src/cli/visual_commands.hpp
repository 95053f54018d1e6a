// Sub-commands that need the renderer (VTK, OSMesa/EGL) or PCL. They live in the plugin
// libmot3d_visual.so, loaded only when one of them runs, so that track, eval and the
// other commands start without loading those libraries.
#pragma once

#include <string>

namespace mot3d::cli {

struct VisualCommand {
  const char* name;
  const char* description;
};

inline constexpr VisualCommand kVisualCommands[] = {
    {"render", "Render point clouds, tracks, covariance ellipses, detections and ground truth to PNG frames, "
               "an MP4 and figures (headless)"},
    {"demo", "Simulate a scenario, track it, evaluate and render it"},
    {"detect", "Point clouds -> detections (PCL: ground removal, clustering, oriented boxes, classes)"},
    {"run", "Point clouds -> detect -> odometry -> track -> state export -> render, one command"},
    {"plot", "Metric plots from `mot3d eval --json` files (PDF + PNG)"},
    {"figure", "A multi-panel paper figure from a YAML spec (PDF + PNG)"},
};

/// Whether this command line runs in the plugin: a visual sub-command, or
/// `inspect --frame` (a debugging sheet).
bool wants_visual(int argc, char** argv);
/// Loads the plugin next to the executable (or in ../lib/mot3d when installed) and runs
/// the command line there; exit status 1 with a clear message when it is not built.
int run_visual(int argc, char** argv);

}  // namespace mot3d::cli
