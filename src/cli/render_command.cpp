// `mot3d render`: options -> mot3d::viewer::RenderJob -> run_render. Nothing else here.
#include "commands.hpp"
#include "render_options.hpp"

#include "arguments.hpp"
#include "child_process.hpp"
#include "progress.hpp"
#include "shard_part.hpp"

#include "failure_marks.hpp"
#include "mot3d/debug/failures.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/viewer/debug_sheet.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/viewer/nuscenes_render.hpp"
#include "mot3d/viewer/render_job.hpp"
#include "mot3d/strings.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

namespace mot3d::cli {

namespace {


std::set<viewer::MarkKind> parse_kinds(const std::string& list) {
  std::set<viewer::MarkKind> out;
  std::stringstream ss(list);
  for (std::string k; std::getline(ss, k, ',');) {
    const auto kind = parse_name(viewer::mark_kind_names(), k, /*dashes_as_underscores=*/true);
    if (!kind)
      throw std::invalid_argument("--failure-kinds: unknown kind " + quoted_value(k) + " (" + joined_names(viewer::mark_kind_names()) + ")");
    out.insert(*kind);
  }
  return out;
}

// Ground-truth failures (ID switches, fragments, FPs, misses) when the trace, the ground
// truth and KITTI result files are all given and mot3d_debug is built.
void find_ground_truth_failures(RenderOptions& o) {
  namespace fs = std::filesystem;
  const auto& src = o.job.sources;
  std::string results = o.results;
  if (results.empty() && !src.tracks.empty() && fs::is_directory(src.tracks)) {
    for (const auto& e : fs::directory_iterator(src.tracks))
      if (e.path().extension() == ".txt") {
        results = src.tracks;  // KITTI result files, not a state export
        break;
      }
  }
  if (o.job.trace.empty() || src.ground_truth.empty() || results.empty()) return;
  debug::InspectRequest rq;
  rq.trace = o.job.trace;
  rq.gt_dir = fs::is_directory(src.ground_truth) ? src.ground_truth : fs::path(src.ground_truth).parent_path().string();
  rq.results_dir = results;
  rq.category = category_from_string(o.category);
  rq.iou = o.iou;
  if (!src.sequence.empty()) rq.sequences = {src.sequence};
  o.failures = failure_marks(debug::find_failures(rq));
  o.job.failures = o.failures;
}

void parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    if (a != x || b != s.size() - x - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got " + quoted_value(s));
  }
}

// Options that only one format reads, refused with the other.
void check_format_options(const RenderOptions& o) {
  const auto& s = o.job.sources;
  const bool nuscenes = o.format == "nuscenes";
  if (!nuscenes && o.format != "kitti") throw std::invalid_argument("--format: 'kitti' or 'nuscenes'");
  using Given = std::vector<std::pair<bool, const char*>>;
  const Given kitti_only = {
      {!s.points.empty(), "--points"}, {!s.tracks.empty(), "--tracks"}, {!s.detections.empty(), "--detections"},
      {!s.ground_truth.empty(), "--gt"}, {!s.sequence.empty(), "--sequence"}, {!s.calib.empty(), "--calib"},
      {!s.poses.empty(), "--poses"}, {!o.job.trace.empty(), "--trace"}, {o.only_failures, "--only-failures"},
      {o.sheet.has_value(), "--sheet"}, {o.job.lifecycle_marks, "--lifecycle"}};
  const Given nuscenes_only = {{!o.dataroot.empty(), "--dataroot"},
                               {!o.version.empty(), "--version"},
                               {!o.scenes.empty(), "--scenes"},
                               {!o.states.empty(), "--states"}};
  for (const auto& [given, name] : nuscenes ? kitti_only : nuscenes_only)
    if (given)
      throw std::invalid_argument(std::string(name) + " is not an option of --format " + o.format +
                                  (nuscenes ? " (the database gives clouds, boxes and poses)" : " (only of --format nuscenes)"));
}

// nuScenes: one sub-folder per scene, staged like the KITTI render.
void run_nuscenes(RenderOptions& o) {
  viewer::NuScenesRenderJob nj;
  nj.dataroot = o.dataroot;
  nj.version = o.version;
  nj.results = o.results;
  nj.states = o.states;
  nj.scenes = split_list(o.scenes);
  nj.render = o.job;
  nj.render.camera_smoothing_s = 0.0;  // each sample framed in its own ego frame (2 Hz: no follow filter)
  io::OutputRuns runs;
  const std::string final_output = o.job.output_dir, video = o.job.video;
  nj.render.output_dir = runs.for_folder(final_output)->staging();
  if (!video.empty()) nj.render.video = runs.stage_file(video);  // per-scene videos are staged beside it
  std::unique_ptr<Progress> bar;
  const auto stats = viewer::run_nuscenes_render(nj, [&](int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("render", total, o.quiet);
    bar->update(done);
  });
  runs.commit_all();
  if (!o.quiet)
    std::cerr << "mot3d render: " << stats.scenes << (stats.scenes == 1 ? " scene, " : " scenes, ") << stats.frames << " frames (" << stats.frames_with_points
              << " with a LIDAR_TOP cloud), median " << static_cast<int>(stats.median_frame_ms + 0.5) << " ms/frame ("
              << stats.context << "), frames in " << final_output << "/<scene>/frames"
              << (video.empty() ? "" : ", video " + (stats.scenes > 1 ? viewer::nuscenes_video_path(video, "<scene>", 2) : video))
              << "\n";
}

// --tracks PATH, or NAME=PATH twice or more (side by side).
void set_tracks(RenderOptions& o) {
  if (o.tracks.size() == 1) {
    const auto eq = o.tracks[0].find('=');
    o.job.sources.tracks = eq == std::string::npos ? o.tracks[0] : o.tracks[0].substr(eq + 1);
    return;
  }
  for (const std::string& t : o.tracks) {
    const auto eq = t.find('=');
    std::string name = eq == std::string::npos ? std::filesystem::path(t).filename().string() : t.substr(0, eq);
    const std::string path = eq == std::string::npos ? t : t.substr(eq + 1);
    if (name.empty() || path.empty()) throw std::invalid_argument("--tracks: expected NAME=PATH, got " + quoted_value(t));
    for (const auto& [n, p] : o.job.result_sets)
      if (n == name) throw std::invalid_argument("--tracks: the name " + quoted_value(name) + " is given twice");
    o.job.result_sets.emplace_back(name, path);
  }
}

// Side by side with --gt: each KITTI result set's own failures (from the results and the
// ground truth; no trace needed), marked in its panel.
void find_result_set_failures(RenderOptions& o) {
  namespace fs = std::filesystem;
  const auto& src = o.job.sources;
  if (o.job.result_sets.size() < 2 || src.ground_truth.empty()) return;
  for (const auto& [name, path] : o.job.result_sets) {
    const bool kitti_file = fs::is_regular_file(path) && fs::path(path).extension() == ".txt";
    const bool kitti_dir = fs::is_directory(path) && !io::sequences_with(path, io::SequenceFile::Text).empty();
    std::vector<viewer::FailureMark> marks;
    if (kitti_file || kitti_dir) {
      debug::InspectRequest rq;
      rq.gt_dir = fs::is_directory(src.ground_truth) ? src.ground_truth : fs::path(src.ground_truth).parent_path().string();
      rq.results_dir = kitti_dir ? path : fs::path(path).parent_path().string();
      rq.category = category_from_string(o.category);
      rq.iou = o.iou;
      if (!src.sequence.empty()) rq.sequences = {src.sequence};
      else if (kitti_file) rq.sequences = {fs::path(path).stem().string()};
      marks = failure_marks(debug::find_failures(rq));
    }
    o.job.result_set_failures.push_back(std::move(marks));
  }
}

// --sequences: each sequence rendered as `--sequence SSSS` would be, into OUTPUT/SSSS/ (the
// video to VIDEO-SSSS.mp4), all staged as one run; with --shard, this part's sequences into a
// part folder.
void run_dataset(RenderOptions& o, const CLI::App& cmd) {
  namespace fs = std::filesystem;
  if (o.sheet) throw std::invalid_argument("--sheet draws one frame of one sequence: use --sequence, not --sequences");
  const std::vector<std::string> all = sequence_list(o.sequences, o.job.sources.points, o.job.sources.sequence);
  ListOutput out("render", o.shard, o.job.output_dir);
  const std::vector<std::string> todo = out.items(all);
  const std::string staging = out.staging();
  if (o.only_failures) o.job.only_kinds = parse_kinds(o.failure_kinds);
  const std::string video = out.stage(o.job.video, "--video");
  int frames = 0;
  for (const auto& name : todo) {
    RenderOptions one = o;
    one.job.sources.sequence = name;
    find_ground_truth_failures(one);
    one.job.output_dir = (fs::path(staging) / name).string();
    one.job.video = viewer::nuscenes_video_path(video, name, all.size());
    // In a process of its own (child_process.hpp): drawn as `--sequence SSSS` alone draws it.
    frames += std::stoi(run_in_child(
        [&] {
          std::unique_ptr<Progress> bar;
          const auto stats = viewer::run_render(one.job, [&](int done, int total) {
            if (!bar) bar = std::make_unique<Progress>("render " + name, total, o.quiet);
            bar->update(done);
          });
          return std::to_string(stats.frames);
        },
        "sequence " + name));
  }
  out.commit(cmd, {"--quiet", "--video"});
  if (!o.quiet)
    std::cerr << "mot3d render" << out.which() << ": " << todo.size()
              << " sequences, " << frames << " frames -> " << o.job.output_dir << "/SSSS/\n";
}

void run(RenderOptions& o, const CLI::App& cmd) {
  // The values of options first, so that a bad one is refused before any file is read.
  parse_size(o.size, o.job.width, o.job.height);
  if (!o.view.empty()) o.job.view = viewer::view_mode_from_string(o.view);
  if (!o.color_by.empty()) {
    const auto c = parse_name(viewer::track_coloring_names(), o.color_by);
    if (!c) throw std::invalid_argument("--color-by must be " + joined_names(viewer::track_coloring_names()) + ", not " + quoted_value(o.color_by));
    o.job.color_by = *c;
  }
  parse_kinds(o.failure_kinds);
  set_tracks(o);
  check_format_options(o);
  find_result_set_failures(o);
  if (!o.frames.empty()) io::parse_frame_range(o.frames, o.job.sources.first_frame, o.job.sources.last_frame);
  o.job.write_frames = !o.no_frames;
  if (o.pdf) o.job.vector_formats.insert(viewer::VectorFormat::Pdf);
  if (o.svg) o.job.vector_formats.insert(viewer::VectorFormat::Svg);
  if (o.eps) o.job.vector_formats.insert(viewer::VectorFormat::Eps);
  if (o.points_vector && o.points_raster) throw std::invalid_argument("--points-vector and --points-raster exclude each other");
  o.job.vector.points_as_vectors = o.points_vector;
  o.job.vector.text_as_paths = o.text_as_paths;
  if (o.job.vector.point_budget == 0) throw std::invalid_argument("--point-budget must be at least 1");
  o.job.dpi = o.dpi;
  if (o.no_overlap) o.job.overlap = false;
  if ((o.only_failures || o.sheet) && o.job.trace.empty())
    throw std::invalid_argument(o.only_failures ? "--only-failures needs --trace" : "--sheet needs --trace");
  o.job.context_frames = o.context.value_or(3);
  if (o.format == "nuscenes") {
    if (!o.shard.empty() || !o.sequences.empty())
      throw std::invalid_argument("--sequences and --shard are options of --format kitti (use --scenes)");
    return run_nuscenes(o);
  }
  if (!o.sequences.empty()) return run_dataset(o, cmd);
  if (!o.shard.empty()) throw std::invalid_argument("--shard splits a list of sequences: give --sequences LIST or all");
  find_ground_truth_failures(o);
  // Frames, figures and the video are written into staging folders and moved into place
  // only when the whole render succeeded.
  io::OutputRuns runs;
  const std::string final_output = o.job.output_dir, video = o.job.video;
  o.job.output_dir = runs.for_folder(final_output)->staging();
  if (!o.job.video.empty()) o.job.video = runs.stage_file(o.job.video);
  if (o.sheet) {
    viewer::DebugSheetRequest rq;
    rq.trace = o.job.trace;
    if (std::filesystem::is_directory(rq.trace)) {
      if (o.job.sources.sequence.empty()) throw std::invalid_argument("--sheet with a --trace folder needs --sequence");
      rq.trace = io::sequence_file_for(rq.trace, o.job.sources.sequence, io::SequenceFile::Trace, "--trace");
    }
    rq.states = o.job.sources.tracks;
    if (!rq.states.empty() && std::filesystem::is_directory(rq.states))
      rq.states = io::sequence_file_for(rq.states, o.job.sources.sequence, io::SequenceFile::StateExport, "--tracks");
    if (!rq.states.empty() && rq.states.size() >= 4 && rq.states.substr(rq.states.size() - 4) == ".txt") rq.states.clear();
    rq.gt_dir = o.job.sources.ground_truth;
    rq.sequence = o.job.sources.sequence;
    rq.frame = *o.sheet;
    rq.context = o.context.value_or(1);
    rq.failures = o.failures;
    rq.output_dir = o.job.output_dir;
    if (o.size != "1280x720") parse_size(o.size, rq.width, rq.height);
    const std::string staged = viewer::render_debug_sheet(rq);
    runs.commit_all();
    const std::string path = (std::filesystem::path(final_output) /
                              std::filesystem::path(staged).lexically_relative(o.job.output_dir)).string();
    if (!o.quiet) std::cerr << "mot3d render: debugging sheet " << path << "\n";
    return;
  }
  if (o.only_failures) o.job.only_kinds = parse_kinds(o.failure_kinds);
  std::unique_ptr<Progress> bar;
  const auto stats = viewer::run_render(o.job, [&](int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("render", total, o.quiet);
    bar->update(done);
  });
  runs.commit_all();
  if (!o.quiet)
    std::cerr << "mot3d render: " << stats.frames << " frames, median " << static_cast<int>(stats.median_frame_ms + 0.5)
              << " ms/frame (" << stats.context << ")"
              << (video.empty() ? "" : ", video " + video) << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = define_render_options(app, *o);
  cmd->callback([o, cmd] { run(*o, *cmd); });
}


}  // namespace mot3d::cli
