// `mot3d simulate`: scenario YAML -> KITTI-like dataset (src/sim does the work).
#include "commands.hpp"
#include "path_checks.hpp"

#include "mot3d/io/output_run.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/writer.hpp"
#include "mot3d/strings.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace mot3d::cli {

namespace {

struct SimulateArgs {
  std::string scenario, output;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string sequence = "0000";
  bool no_clouds = false, quiet = false;
};

void run_simulate(const SimulateArgs& a) {
  const sim::Scenario s = a.scenario.empty() ? sim::default_scenario() : sim::load_scenario(a.scenario);
  // The dataset is written into a staging folder and moved into place when complete,
  // the manifest last (a manifest means the folder is complete).
  io::OutputRun run(a.output);
  sim::SimulateOptions o;
  o.output_dir = run.staging();
  o.seed = a.seed_given ? a.seed : s.seed;
  o.sequence = a.sequence;
  o.write_clouds = !a.no_clouds;
  o.scenario_source = a.scenario.empty() ? sim::kDefaultScenarioName : a.scenario;
  const auto r = sim::write_simulation(s, o);
  run.commit({"manifest.json"});
  if (a.quiet) return;
  std::printf("mot3d simulate: scenario '%s' (seed %llu): %d frames, %zu points, %zu labels, "
              "detections Car %zu / Pedestrian %zu / Cyclist %zu (%zu false positives) in %.2f s\n"
              "  -> %s (manifest.json)\n",
              s.name.c_str(), static_cast<unsigned long long>(o.seed), r.frames, r.points, r.labels,
              r.detections[0], r.detections[1], r.detections[2], r.false_positives, r.seconds,
              a.output.c_str());
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* cmd = app.add_subcommand(
      "simulate", "Synthetic LiDAR scenario -> point clouds, ground truth, detections, poses");
  cmd->add_option("--scenario", args->scenario,
                  "Scenario YAML (examples/scenarios/*.yaml); default: the embedded intersection")
      ->check(kFile);
  cmd->add_option("--output", args->output, "Output folder (KITTI-like layout)")->required();
  cmd->add_option("--seed", args->seed, "Random seed (default: the scenario's seed)")
      ->check(CLI::Validator(
          [](std::string& v) {
            return v.find_first_not_of("0123456789") == std::string::npos && !v.empty()
                       ? std::string()
                       : "must be a non-negative integer, got " + mot3d::quoted_value(v);
          },
          "UINT"))
      ->each([args](const std::string&) { args->seed_given = true; });
  cmd->add_option("--sequence", args->sequence, "Sequence name, four digits (default 0000)");
  cmd->add_flag("--no-clouds", args->no_clouds, "Do not write velodyne/ point clouds");
  cmd->add_flag("--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args] { run_simulate(*args); });
}

}  // namespace mot3d::cli
