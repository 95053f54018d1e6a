// `mot3d demo`: the README's first command (mot3d::pipeline::run_demo does the work; the
// viewer draws the video).
#include "commands.hpp"
#include "path_checks.hpp"

#include "mot3d/io/dataset_layout.hpp"

#include "mot3d/pipeline/demo.hpp"
#include "mot3d/viewer/render_job.hpp"

#include <cstdlib>
#include <iostream>
#include <memory>

namespace mot3d::cli {

void add_demo_command(CLI::App& app) {
  auto opt = std::make_shared<pipeline::DemoOptions>();
  auto* cmd = app.add_subcommand("demo", "Simulate a scenario, track it, evaluate and render it");
  cmd->add_option("--scenario", opt->scenario, "Scenario YAML (default: the embedded intersection)")->check(kFile);
  cmd->add_option("--output", opt->output, "Output folder (default output/demo)");
  cmd->add_option("--seed", opt->seed, "Random seed (default: the scenario's seed)");
  cmd->callback([opt] {
    const auto render = [](const pipeline::DemoPaths& p, bool with_states) {
      viewer::RenderJob job;
      job.sources.sequence = "0000";
      const io::DatasetTree tree{p.data};
      job.sources.points = tree.velodyne("0000");
      job.sources.ground_truth = tree.labels();
      job.sources.detections = tree.detections();
      job.sources.calib = tree.calib();
      // The state export carries confidence, high/low and the predicted covariance, so the
      // video shows confidence colours and ellipses (a KITTI result file would not).
      if (with_states) job.sources.tracks = p.states;
      job.output_dir = p.render;
      job.video = p.video;
      viewer::run_render(job);
    };
    const auto report = pipeline::run_demo(*opt, std::cout, render);
    if (!report.ok) std::exit(1);
  });
}

}  // namespace mot3d::cli
