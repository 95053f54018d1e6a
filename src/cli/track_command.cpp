// `mot3d track`: read a KITTI-format detection folder, run the tracker per
// sequence (sequences in parallel), write KITTI result files atomically.
#include "arguments.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/kitti_sequence.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"
#include "mot3d/io/state_export.hpp"
#include "mot3d/pipeline/nuscenes_track.hpp"
#include "mot3d/io/trace_io.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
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
  std::string dataroot, version, scenes, split;  // nuScenes
  std::vector<std::string> score_floors;         // nuScenes: class=score
  bool detection_boxes = false;                  // nuScenes: write detection boxes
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
  cfg.predict_dt = 1.0 / o.frame_rate;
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
  co.frame_rate = 2.0;  // keyframes: predict_dt = 0.5 s, the velocity horizon
  pipeline::NuScenesTrackOptions opt;
  const TrackerConfig base = pipeline::nuscenes_tracking_config(preset(co.preset));
  opt.config = build_config(co, &base);
  opt.detection_boxes = o.detection_boxes;
  for (const auto& kv : o.score_floors) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--score-floor: expected class=score, got '" + kv + "'");
    const std::string cls = kv.substr(0, eq);
    pipeline::parameter_class(cls);  // throws for an unknown class
    opt.score_floor[cls] = std::stod(kv.substr(eq + 1));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const io::nuscenes::Database db = io::nuscenes::load_database(o.dataroot, o.version);
  const io::nuscenes::Submission dets = io::nuscenes::read_submission(o.detections, io::nuscenes::SubmissionKind::Detection);
  const std::vector<int> scenes = io::nuscenes::select_scenes(db, split_list(o.scenes), o.split);
  const auto t1 = std::chrono::steady_clock::now();
  std::map<std::string, std::unique_ptr<io::StateExportWriter>> states;
  if (!o.export_states.empty()) fs::create_directories(o.export_states);
  pipeline::NuScenesFrameSink sink;
  if (!o.export_states.empty())
    sink = [&](const std::string& scene, const std::string& cls, const FrameResult& r, const std::vector<Detection>& d) {
      auto& w = states[scene];
      if (!w) w = std::make_unique<io::StateExportWriter>(o.export_states + "/" + scene + ".jsonl");
      w->write(scene + "/" + cls, r, d);
    };
  pipeline::NuScenesTrackStats st;
  const io::nuscenes::Submission out = pipeline::track_nuscenes(db, dets, scenes, opt, &st, sink);
  io::nuscenes::write_tracking_submission(o.output, out);
  for (auto& [scene, w] : states) w->commit();
  const auto t2 = std::chrono::steady_clock::now();
  if (!o.quiet)
    std::printf("mot3d track: %d scenes, %d samples, %ld of %ld detections tracked, %ld boxes; load %.2f s, track %.2f s -> %s\n",
                st.scenes, st.samples, st.detections_tracked, st.detections, st.boxes_written,
                std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
                o.output.c_str());
  return 0;
}

int run_track(const TrackOptions& o) {
  if (o.format != "kitti") throw std::invalid_argument("--format: 'kitti' or 'nuscenes'");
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
  cmd->add_option("--format", o->format, "Input format (kitti or nuscenes)")->capture_default_str();
  cmd->add_option("--detections", o->detections,
                  "Folder with <name>_<Class>/SSSS.txt or SSSS.txt detection files; nuScenes: the detection JSON")
      ->required();
  cmd->add_option("--dataroot", o->dataroot, "nuScenes: folder holding VERSION/");
  cmd->add_option("--version", o->version, "nuScenes: database version, e.g. v1.0-trainval");
  cmd->add_option("--scenes", o->scenes, "nuScenes: comma-separated scene names (default: every scene)");
  cmd->add_option("--split", o->split, "nuScenes: split name from VERSION/splits.json");
  cmd->add_flag("--detection-boxes", o->detection_boxes,
                "nuScenes: write the associated detection's box instead of the filtered one");
  cmd->add_option("--score-floor", o->score_floors,
                  "nuScenes: drop detections of CLASS below SCORE (class=score; default 0.1 for every class)");
  cmd->add_option("--category", o->category, "Car, Pedestrian, Cyclist, a comma list, or all")->capture_default_str();
  cmd->add_option("--output", o->output, "Folder for SSSS.txt results; nuScenes: the tracking JSON to write")->required();
  cmd->add_option("--calib", o->calib, "Calibration folder (SSSS.txt): 2D boxes of coasting tracks from P2");
  cmd->add_option("--poses", o->poses, "Ego pose folder (SSSS.txt: frame time x y z yaw)");
  cmd->add_option("--config", o->config, "YAML configuration (see examples/config)");
  auto* preset_opt =
      cmd->add_option("--preset", o->preset, "kitti or nuscenes (ignored with --config; nuscenes for --format nuscenes)")
          ->capture_default_str();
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
  cmd->callback([o, preset_opt] {
    if (o->format == "nuscenes") run_track_nuscenes(*o, preset_opt->count() > 0);
    else run_track(*o);
  });
}

}  // namespace mot3d::cli
