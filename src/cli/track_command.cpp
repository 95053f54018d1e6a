// `mot3d track`: read a KITTI-format detection folder, run the tracker per
// sequence (sequences in parallel), write KITTI result files atomically.
#include "arguments.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/pipeline/track_dataset.hpp"

#include <cstdio>
#include <optional>

namespace mot3d::cli {

namespace {

struct TrackOptions {
  std::string format = "kitti";
  std::string detections, output, calib, poses, config, preset = "kitti", category = "all";
  std::string sequences, solver, termination, score, export_states, trace;
  std::vector<std::string> overrides;
  bool no_reid = false, global_only = false, cv_only = false, no_size = false, quiet = false;
  double frame_rate = 10.0;
  int jobs = 0;
};

TrackerConfig build_config(const TrackOptions& o) {
  TrackerConfig cfg = o.config.empty() ? preset(o.preset) : io::load_tracker_config(o.config);
  if (!o.solver.empty()) io::apply_override(cfg, "solver=" + o.solver);
  if (!o.termination.empty()) io::apply_override(cfg, "termination=" + o.termination);
  if (!o.score.empty()) io::apply_override(cfg, "output.score=" + o.score);
  if (o.no_reid) cfg.ablation.reidentification = false;
  if (o.global_only) cfg.ablation.local_stage = false;
  if (o.cv_only) cfg.ablation.force_cv = true;
  if (o.no_size) cfg.ablation.size_affinity = false;
  for (const auto& s : o.overrides) io::apply_override(cfg, s);
  cfg.predict_dt = 1.0 / o.frame_rate;
  validate(cfg);
  return cfg;
}

int run_track(const TrackOptions& o) {
  if (o.format != "kitti") throw std::invalid_argument("--format: only 'kitti' is supported");
  pipeline::KittiTrackJob job;
  job.detections = o.detections;
  job.classes = categories_of(o.category);
  job.sequences = split_list(o.sequences);
  job.output = o.output;
  job.calib = o.calib;
  job.poses = o.poses;
  job.export_states = o.export_states;
  job.trace = o.trace;
  job.frame_rate = o.frame_rate;
  job.jobs = o.jobs;
  if (!(o.frame_rate > 0)) throw std::invalid_argument("--frame-rate must be > 0");
  job.config = build_config(o);
  std::optional<Progress> bar;
  const auto s = pipeline::track_kitti_dataset(job, [&](int done, int total, const std::string& name) {
    if (!bar) bar.emplace("mot3d track", total, o.quiet);
    bar->update(done, name);
  });
  std::printf("mot3d track: %zu sequences, %ld frames, %ld tracks, %.2f s, %.0f frames/s -> %s\n", s.sequences,
              s.frames, s.tracks, s.seconds, s.seconds > 0 ? s.frames / s.seconds : 0.0, o.output.c_str());
  return 0;
}

}  // namespace

void add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  auto* cmd = app.add_subcommand("track", "Track detections (KITTI format) and write KITTI result files");
  cmd->add_option("--format", o->format, "Input format (kitti)")->capture_default_str();
  cmd->add_option("--detections", o->detections, "Folder with <name>_<Class>/SSSS.txt or SSSS.txt detection files")
      ->required();
  cmd->add_option("--category", o->category, "Car, Pedestrian, Cyclist, a comma list, or all")->capture_default_str();
  cmd->add_option("--output", o->output, "Folder for SSSS.txt results")->required();
  cmd->add_option("--calib", o->calib, "Calibration folder (SSSS.txt): 2D boxes of coasting tracks from P2");
  cmd->add_option("--poses", o->poses, "Ego pose folder (SSSS.txt: frame time x y z yaw)");
  cmd->add_option("--config", o->config, "YAML configuration (see examples/config)");
  cmd->add_option("--preset", o->preset, "kitti or nuscenes (ignored with --config)")->capture_default_str();
  cmd->add_option("--sequences", o->sequences, "Comma-separated sequence names (default: all)");
  cmd->add_option("--solver", o->solver, "hungarian or greedy");
  cmd->add_option("--termination", o->termination, "seed (-log(c - conf)) or paper (-log(1 - conf))");
  cmd->add_option("--score", o->score, "Reported score: detection, confidence or product");
  cmd->add_flag("--no-reid", o->no_reid, "Ablation: no re-identification (global block A off)");
  cmd->add_flag("--global-only", o->global_only, "Ablation: global association only (no local stage)");
  cmd->add_flag("--cv-only", o->cv_only, "Ablation: constant velocity for every class");
  cmd->add_flag("--no-size-affinity", o->no_size, "Ablation: position term only");
  cmd->add_option("--set", o->overrides, "Override any config field: key=value (e.g. classes.Car.beta=5)");
  cmd->add_option("--frame-rate", o->frame_rate, "Frames per second when there are no pose timestamps")
      ->capture_default_str();
  cmd->add_option("--export-states", o->export_states, "Folder for per-frame tracker states (SSSS.jsonl)");
  cmd->add_option("--trace", o->trace, "Folder for per-frame association traces (SSSS.trace.jsonl)");
  cmd->add_option("--jobs", o->jobs, "Sequences tracked in parallel (default: cores)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o] { run_track(*o); });
}

}  // namespace mot3d::cli
