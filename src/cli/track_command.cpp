// `mot3d track`: read a KITTI-format detection folder, run the tracker per
// sequence (sequences in parallel), write KITTI result files atomically.
#include "arguments.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/kitti_sequence.hpp"
#include "mot3d/io/trace_io.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <set>
#include <thread>

namespace fs = std::filesystem;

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

// Detection files of one class: DIR/<prefix>_<Class>/ if such a folder exists, else DIR.
std::string class_folder(const std::string& dir, Category c) {
  const std::string suffix = std::string("_") + to_string(c);
  std::vector<std::string> hits;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) {
      const std::string n = e.path().filename().string();
      if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
        hits.push_back(e.path().string());
    }
  std::sort(hits.begin(), hits.end());
  if (hits.size() > 1) throw std::invalid_argument(dir + ": several folders end in " + suffix);
  return hits.empty() ? dir : hits.front();
}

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
  if (!(o.frame_rate > 0)) throw std::invalid_argument("--frame-rate must be > 0");
  if (!fs::is_directory(o.detections)) throw std::invalid_argument(o.detections + ": detection folder not found");
  const TrackerConfig cfg = build_config(o);
  const auto cats = categories_of(o.category);

  // Gather and parse every input before writing anything.
  std::vector<std::pair<Category, std::string>> folders;
  for (Category c : cats) folders.emplace_back(c, class_folder(o.detections, c));
  std::vector<std::string> names = o.sequences.empty() ? std::vector<std::string>{} : split_list(o.sequences);
  if (names.empty()) {
    std::set<std::string> all;
    for (const auto& f : folders)
      for (const auto& s : io::list_sequences(f.second)) all.insert(s);
    names.assign(all.begin(), all.end());
  }
  if (names.empty()) throw std::invalid_argument(o.detections + ": no SSSS.txt detection files found");
  std::vector<io::SequenceInput> inputs;
  for (const auto& name : names) {
    io::SequenceInput in;
    in.name = name;
    in.frame_rate = o.frame_rate;
    bool any = false;
    for (const auto& [c, folder] : folders) {
      const std::string path = folder + "/" + name + ".txt";
      if (!fs::exists(path)) continue;
      any = true;
      for (auto& d : io::read_kitti_detections(path))
        if (d.detection.category == c || folder == o.detections) {
          if (std::find(cats.begin(), cats.end(), d.detection.category) != cats.end())
            in.detections.push_back(std::move(d));
        }
      if (folder == o.detections) break;  // one mixed file holds every class
    }
    if (!any) throw std::invalid_argument("sequence " + name + ": no detection file in " + o.detections);
    std::stable_sort(in.detections.begin(), in.detections.end(),
                     [](const io::KittiDetection& a, const io::KittiDetection& b) { return a.frame < b.frame; });
    in.num_frames = in.detections.empty() ? 0 : in.detections.back().frame + 1;
    if (!o.calib.empty()) in.calib = io::read_kitti_calib(o.calib + "/" + name + ".txt");
    if (!o.poses.empty()) {
      in.poses = io::read_poses(o.poses + "/" + name + ".txt");
      if (!in.poses.empty()) in.num_frames = std::max(in.num_frames, in.poses.rbegin()->first + 1);
    }
    inputs.push_back(std::move(in));
  }

  fs::create_directories(o.output);
  if (!o.export_states.empty()) fs::create_directories(o.export_states);
  if (!o.trace.empty()) fs::create_directories(o.trace);
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<int> next{0}, done{0};
  std::atomic<long> frames{0}, tracks{0};
  std::exception_ptr error;
  std::mutex mu;
  Progress bar("mot3d track", static_cast<int>(inputs.size()), o.quiet);
  auto worker = [&] {
    Tracker tracker(cfg);
    for (int i = next++; i < static_cast<int>(inputs.size()); i = next++) {
      try {
        const io::SequenceInput& in = inputs[static_cast<std::size_t>(i)];
        std::optional<io::StateExportWriter> states;
        if (!o.export_states.empty()) states.emplace(o.export_states + "/" + in.name + ".jsonl");
        std::optional<io::TraceWriter> trace;
        if (!o.trace.empty()) trace.emplace(o.trace + "/" + in.name + ".trace.jsonl");
        std::function<void(const FrameTrace&)> on_trace;
        if (trace) on_trace = [&](const FrameTrace& t) { trace->write(in.name, t); };
        const auto out = io::track_sequence(
            tracker, in,
            [&](const FrameResult& r, const std::vector<Detection>& d) {
              if (states) states->write(in.name, r, d);
            },
            on_trace);
        io::write_kitti_tracking(o.output + "/" + in.name + ".txt", out.results);
        if (states) states->commit();
        if (trace) trace->commit();
        frames += out.frames;
        tracks += out.tracks;
        std::lock_guard<std::mutex> lock(mu);
        bar.update(++done, in.name);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        next = static_cast<int>(inputs.size());
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                                            static_cast<int>(inputs.size())));
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("mot3d track: %zu sequences, %ld frames, %ld tracks, %.2f s, %.0f frames/s -> %s\n", inputs.size(),
              frames.load(), tracks.load(), secs, secs > 0 ? frames.load() / secs : 0.0, o.output.c_str());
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
  cmd->add_option("--preset", o->preset, "kitti, seed or nuscenes (ignored with --config)")->capture_default_str();
  cmd->add_option("--sequences", o->sequences, "Comma-separated sequence names (default: all)");
  cmd->add_option("--solver", o->solver, "hungarian or greedy");
  cmd->add_option("--termination", o->termination, "seed (-log(c - conf)) or paper (-log(1 - conf))");
  cmd->add_option("--score", o->score, "Reported score: detection, confidence, product or mean_detection");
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
