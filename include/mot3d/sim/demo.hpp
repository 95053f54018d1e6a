// `mot3d demo`: simulate -> track -> eval -> render, each step a child process of the
// same executable, with a summary of where everything is and the metrics.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace mot3d::sim {

struct DemoOptions {
  std::string executable;      ///< the mot3d binary (normally /proc/self/exe)
  std::string scenario;        ///< empty: the embedded default
  std::string output = "output/demo";
  std::string seed;            ///< empty: the scenario's own seed
};

/// Exit status a sub-command uses for "not built yet in this version".
constexpr int kNotBuiltExit = 2;

struct DemoStep {
  std::string name;               ///< simulate, track, eval, render
  std::vector<std::string> args;  ///< without the executable
  std::string log;                ///< file receiving the child's stdout and stderr
  int exit_code = -1;             ///< -1: skipped
  std::string note;               ///< why skipped / what happened
  double seconds = 0;
};

/// Runs `executable args...` with stdout and stderr sent to `log`; returns the exit
/// status (128 + signal if killed, 127 if it could not start).
using StepRunner = std::function<int(const std::string& executable,
                                     const std::vector<std::string>& args,
                                     const std::string& log)>;
int run_child_process(const std::string& executable, const std::vector<std::string>& args,
                      const std::string& log);

struct DemoReport {
  std::vector<DemoStep> steps;
  bool ok = true;  ///< false if a step failed for a reason other than "not built yet"
};

/// Runs the steps (a step whose input is missing is skipped with a note) and prints the
/// progress and final summary on `out`.
DemoReport run_demo(const DemoOptions& options, std::ostream& out,
                    const StepRunner& runner = run_child_process);

}  // namespace mot3d::sim
