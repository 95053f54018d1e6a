// `mot3d demo`: simulate -> track -> evaluate -> render, each step a library call, with a
// summary of where everything is and the metrics.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mot3d::pipeline {

struct DemoOptions {
  std::string scenario;  ///< empty: the embedded default
  std::string output = "output/demo";
  std::string seed;      ///< empty: the scenario's own seed
};

/// The files of a demo run, under DemoOptions::output.
struct DemoPaths {
  std::string data, tracks, states, render, video;
  explicit DemoPaths(const std::string& output);
};

/// Draws the simulated sequence 0000 into paths.render and paths.video. The pipeline
/// library knows no renderer: the caller (the CLI, which loads the viewer) provides it.
/// `with_states`: the tracker's state export (paths.states) exists. Throws on failure.
using DemoRenderer = std::function<void(const DemoPaths& paths, bool with_states)>;

struct DemoStep {
  std::string name;   ///< simulate, track, eval Car, render, ...
  bool ok = false;
  std::string note;   ///< error message, or why it was skipped
  double seconds = 0;
};

struct DemoReport {
  std::vector<DemoStep> steps;
  bool ok = true;  ///< false if any step failed
};

/// Runs the steps (a step whose input is missing is skipped with a note; without a
/// renderer the render step is skipped) and prints progress and the summary on `out`.
DemoReport run_demo(const DemoOptions& options, std::ostream& out, const DemoRenderer& render = {});

}  // namespace mot3d::pipeline
