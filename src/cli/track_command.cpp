// `mot3d track`: read a KITTI-format detection folder, run the tracker per
// sequence (sequences in parallel), write KITTI result files atomically.
#include "arguments.hpp"
#include "commands.hpp"
#include "path_checks.hpp"
#include "progress.hpp"
#include "shard_part.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/dataset_layout.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/pipeline/nuscenes_track.hpp"
#include "mot3d/pipeline/track_dataset.hpp"
#include "mot3d/strings.hpp"

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>

namespace mot3d::cli {

namespace {

struct TrackOptions {
  std::string format = "kitti";
  std::string detections, output, calib, poses, config, preset, category = "all";
  std::string sequences, solver, termination, score, export_states, trace, shard;
  std::vector<std::string> overrides;
  bool no_reid = false, global_only = false, cv_only = false, no_size = false, quiet = false;
  double frame_rate = 10.0;
  int jobs = 0;
  std::string dataroot, version, scenes, split;  // nuScenes
  std::vector<std::string> score_floors;         // nuScenes: class=score
};

// `base` replaces the named preset when given (and no --config file).
TrackerConfig build_config(const TrackOptions& o, const TrackerConfig* base = nullptr) {
  TrackerConfig cfg = !o.config.empty() ? io::load_tracker_config(o.config) : base ? *base : preset(o.preset);
  if (!o.solver.empty()) io::apply_override(cfg, "solver=" + o.solver);
  if (!o.termination.empty()) io::apply_override(cfg, "termination=" + o.termination);
  if (!o.score.empty()) io::apply_override(cfg, "output.score=" + o.score);
  if (o.no_reid) cfg.ablation.reidentification = false;
  if (o.global_only) cfg.ablation.local_stage = false;
  if (o.cv_only) cfg.ablation.force_cv = true;
  if (o.no_size) cfg.ablation.size_affinity = false;
  for (const auto& s : o.overrides) io::apply_override(cfg, s);
  validate(cfg);
  return cfg;
}

// nuScenes: one detection JSON in, one tracking JSON out (global frame, database timestamps).
int run_track_nuscenes(const TrackOptions& o, bool preset_given) {
  if (o.dataroot.empty() || o.version.empty()) throw std::invalid_argument("--format nuscenes needs --dataroot and --version");
  if (!o.scenes.empty() && !o.split.empty()) throw std::invalid_argument("--scenes and --split exclude each other");
  if (!o.sequences.empty()) throw std::invalid_argument("--sequences: use --scenes with --format nuscenes");
  TrackOptions co = o;
  if (!preset_given) co.preset = "nuscenes";
  pipeline::NuScenesTrackOptions opt;
  const TrackerConfig base = pipeline::nuscenes_tracking_config(preset(co.preset));
  opt.config = build_config(co, &base);
  for (const auto& kv : o.score_floors) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--score-floor: expected class=score, got " + quoted_value(kv));
    const std::string cls = kv.substr(0, eq);
    pipeline::parameter_class(cls);  // throws for an unknown class
    const std::string value = kv.substr(eq + 1);
    char* end = nullptr;
    const double score = std::strtod(value.c_str(), &end);
    // nuScenes detection scores are fractions.
    if (value.empty() || *end != '\0' || !(score >= 0.0 && score <= 1.0))
      throw std::invalid_argument("--score-floor " + cls + ": expected a score in [0, 1], got " + quoted_value(value));
    opt.score_floor[cls] = score;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const io::nuscenes::Database db = io::nuscenes::load_database(o.dataroot, o.version);
  const io::nuscenes::Submission dets = io::nuscenes::read_submission(o.detections, io::nuscenes::SubmissionKind::Detection, db);
  const std::vector<int> scenes = io::nuscenes::select_scenes(db, split_list(o.scenes), o.split);
  const auto t1 = std::chrono::steady_clock::now();
  std::map<std::string, std::unique_ptr<io::StateExportWriter>> states;
  io::OutputRuns runs;  // the state export is staged and moved into place at the end
  io::OutputRun* states_run = runs.for_folder(o.export_states);
  pipeline::NuScenesFrameSink sink;
  if (!o.export_states.empty())
    sink = [&](const std::string& scene, const std::string& cls, const FrameResult& r, const std::vector<Detection>& d) {
      auto& w = states[scene];
      if (!w) w = std::make_unique<io::StateExportWriter>(states_run->path(scene + ".jsonl"));
      w->write(scene + "/" + cls, r, d);
    };
  pipeline::NuScenesTrackStats st;
  const io::nuscenes::Submission out = pipeline::track_nuscenes(db, dets, scenes, opt, &st, sink);
  io::nuscenes::write_tracking_submission(o.output, out);
  for (auto& [scene, w] : states) w->commit();
  runs.commit_all();
  const auto t2 = std::chrono::steady_clock::now();
  if (!o.quiet)
    std::printf("mot3d track: %d scenes, %d samples, %ld of %ld detections tracked, %ld boxes; load %.2f s, track %.2f s -> %s\n",
                st.scenes, st.samples, st.detections_tracked, st.detections, st.boxes_written,
                std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
                o.output.c_str());
  return 0;
}

int run_track(const TrackOptions& o, const CLI::App& cmd) {
  if (o.format != "kitti") throw std::invalid_argument("--format: 'kitti' or 'nuscenes'");
  for (const auto& [given, name] : {std::pair{!o.dataroot.empty(), "--dataroot"}, std::pair{!o.version.empty(), "--version"},
                                    std::pair{!o.scenes.empty(), "--scenes"}, std::pair{!o.split.empty(), "--split"},
                                    std::pair{!o.score_floors.empty(), "--score-floor"}})
    if (given) throw std::invalid_argument(std::string(name) + " is an option of --format nuscenes only");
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
  // A shard tracks its items of the list one run would track, into its part folder.
  std::optional<ShardPart> part;
  if (!o.shard.empty()) {
    part.emplace("track", o.shard, o.output);
    const std::vector<std::string> all =
        job.sequences.empty() ? io::DetectionSource(job.detections, job.classes).sequences() : job.sequences;
    if (all.empty()) throw std::invalid_argument(job.detections + ": no SSSS.txt detection files found");
    job.sequences = part->items(all);
    job.output = part->staging();
    job.export_states = part->staged(o.export_states, "--export-states");
    job.trace = part->staged(o.trace, "--trace");
  }
  std::optional<Progress> bar;
  const auto progress = [&](int done, int total, const std::string& name) {
    if (!bar) bar.emplace("mot3d track", total, o.quiet);
    bar->update(done, name);
  };
  const auto s = job.sequences.empty() && part ? pipeline::TrackSummary{} : pipeline::track_kitti_dataset(job, progress);
  if (part) part->commit(cmd, {"--export-states", "--trace", "--jobs", "--quiet"});
  const std::string used = o.config.empty() ? "preset " + o.preset : o.config;
  const std::string which = part ? " part " + part->shard().text() : "";
  std::printf("mot3d track%s: %zu sequences, %ld frames, %ld tracks, %.2f s, %.0f frames/s, %s -> %s\n", which.c_str(),
              s.sequences, s.frames, s.tracks, s.seconds, s.seconds > 0 ? s.frames / s.seconds : 0.0, used.c_str(),
              o.output.c_str());
  return 0;
}

}  // namespace

void add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  auto* cmd = app.add_subcommand("track", "Track detections (KITTI format) and write KITTI result files");
  cmd->add_option("--format", o->format, "Input format (kitti or nuscenes)")->capture_default_str();
  cmd->add_option("--detections", o->detections,
                  "Folder with <name>_<Class>/SSSS.txt or SSSS.txt detection files; nuScenes: the detection JSON")
      ->required()
      ->check(kFileOrFolder);
  cmd->add_option("--dataroot", o->dataroot, "nuScenes: folder holding VERSION/")->check(kFolder);
  cmd->add_option("--version", o->version, "nuScenes: database version, e.g. v1.0-trainval");
  cmd->add_option("--scenes", o->scenes, "nuScenes: comma-separated scene names (default: every scene)");
  cmd->add_option("--split", o->split, "nuScenes: split name from VERSION/splits.json");
  cmd->add_option("--score-floor", o->score_floors,
                  "nuScenes: drop detections of CLASS below SCORE (class=score; default 0.1 for every class)");
  cmd->add_option("--category", o->category, "Car, Pedestrian, Cyclist, a comma list, or all")->capture_default_str();
  cmd->add_option("--output", o->output, "Folder for SSSS.txt results; nuScenes: the tracking JSON to write")->required();
  cmd->add_option("--calib", o->calib, "Calibration folder (SSSS.txt): 2D boxes of coasting tracks from P2")
      ->check(kFileOrFolder);
  cmd->add_option("--poses", o->poses, "Ego pose folder (SSSS.txt: frame time x y z yaw)")->check(kFileOrFolder);
  cmd->add_option("--config", o->config, "YAML configuration (see examples/config)")->check(kFile);
  auto* preset_opt =
      cmd->add_option("--preset", o->preset, "kitti, ground, seed, nuscenes or lidar (ignored with --config); default: "
                      "kitti, ground with --poses, nuscenes for --format nuscenes");
  cmd->add_option("--sequences", o->sequences, "Comma-separated sequence names (default: all)");
  cmd->add_option("--solver", o->solver, "hungarian or greedy");
  cmd->add_option("--termination", o->termination, "seed (-log(c - conf)) or paper (-log(1 - conf))");
  cmd->add_option("--score", o->score, "Reported score: detection, confidence, product or mean_detection");
  cmd->add_flag("--no-reid", o->no_reid, "Ablation: no re-identification (global block A off)");
  cmd->add_flag("--global-only", o->global_only, "Ablation: global association only (no local stage)");
  cmd->add_flag("--cv-only", o->cv_only, "Ablation: constant velocity for every class");
  cmd->add_flag("--no-size-affinity", o->no_size, "Ablation: position term only");
  cmd->add_option("--set", o->overrides,
                  "Override any config field: key=value (e.g. classes.Car.beta=5; keys: docs/config.md)");
  // A callback, as --help: it runs before the required options are checked.
  cmd->add_flag_callback(
      "--config-reference",
      [] {
        std::fputs(io::tracker_config_reference().c_str(), stdout);
        throw CLI::Success();
      },
      "Print the reference of every configuration key (docs/config.md) and exit");
  cmd->add_option("--frame-rate", o->frame_rate,
                  "Frames per second: the time step without pose timestamps, and the horizon of predict_dt 0 (one frame)")
      ->capture_default_str();
  cmd->add_option("--export-states", o->export_states, "Folder for per-frame tracker states (SSSS.jsonl)");
  cmd->add_option("--trace", o->trace, "Folder for per-frame association traces (SSSS.trace.jsonl)");
  cmd->add_option("--jobs", o->jobs, "Sequences tracked in parallel (default: cores)");
  add_shard_option(cmd, o->shard);
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  cmd->callback([o, preset_opt, cmd] {
    if (o->format == "nuscenes") {
      if (!o->shard.empty()) throw std::invalid_argument("--shard: not available with --format nuscenes (KITTI sequences only)");
      return void(run_track_nuscenes(*o, preset_opt->count() > 0));
    }
    TrackOptions co = *o;
    if (preset_opt->count() == 0) co.preset = default_preset_name(/*with_ego_poses=*/!o->poses.empty());
    run_track(co, *cmd);
  });
}

}  // namespace mot3d::cli
