// `mot3d run`: options -> mot3d::lidar::run_sequence, with the renderer as its frame sink
// (frames drawn from memory as they are tracked). Prints the progress and the summary.
#include "arguments.hpp"
#include "child_process.hpp"
#include "commands.hpp"
#include "path_checks.hpp"
#include "detect_options.hpp"
#include "progress.hpp"
#include "shard_part.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/output_run.hpp"
#include "mot3d/lidar/run.hpp"

#ifdef MOT3D_HAVE_VIEWER
#include "mot3d/viewer/nuscenes_render.hpp"
#include "mot3d/viewer/render_job.hpp"
#endif

#include <cstdio>
#include <filesystem>
#include <memory>

namespace mot3d::cli {

namespace {

struct RunOptions {
  std::string points, output, video, calib, poses, sequence, config, preset = "hdl64", tracker_config;
  std::string sequences, shard;
  // Set for one sequence of --sequences: frames to OUTPUT/render/SSSS, the video to this path.
  std::string render_subdir = "render", staged_video;
  double frame_rate = 10;
  bool no_render = false, quiet = false;
};

#ifdef MOT3D_HAVE_VIEWER
// Frames and the video go into the run's staging folder (the video to --video when given,
// staged beside it), so they appear with the other outputs or not at all.
class RenderSink : public lidar::RunSink {
 public:
  RenderSink(const RunOptions& o, io::OutputRuns& video_runs) : o_(o), video_runs_(video_runs) {}
  void begin(const io::Sequence& sequence, const std::string& staging) override {
    viewer::RenderJob job;
    job.output_dir = staging + "/" + o_.render_subdir;
    job.video = !o_.staged_video.empty() ? o_.staged_video
                : o_.video.empty()       ? staging + "/video.mp4"
                                         : video_runs_.stage_file(o_.video);
    job.fps = o_.frame_rate;
    stream_ = std::make_unique<viewer::FrameStream>(job, sequence);
  }
  void frame(lidar::RunFrame&& f) override { stream_->push(f.frame, f.cloud.get()); }
  void finish() override { stats_ = stream_->finish(); }
  const viewer::RenderStats& stats() const { return stats_; }

 private:
  const RunOptions& o_;
  io::OutputRuns& video_runs_;
  std::unique_ptr<viewer::FrameStream> stream_;
  viewer::RenderStats stats_;
};
#endif

lidar::RunSummary run_one(const RunOptions& o, std::string* render_summary) {
  lidar::RunRequest rq;
  rq.points = o.points;
  rq.output = o.output;
  rq.calib = o.calib;
  rq.poses = o.poses;
  rq.sequence = o.sequence;
  const io::DetectFileConfig cfg = detect_file_config(o.config, o.preset);
  rq.detector = cfg.detector;
  rq.odometry = cfg.odometry;
  if (!o.tracker_config.empty()) rq.tracker = io::load_tracker_config(o.tracker_config);
  rq.frame_rate = o.frame_rate;
  std::unique_ptr<Progress> bar;
  rq.progress = [&](const std::string&, int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("mot3d run", total, o.quiet);
    bar->update(done);
  };
  io::OutputRuns video_runs;  // a --video outside OUTPUT
#ifdef MOT3D_HAVE_VIEWER
  std::unique_ptr<RenderSink> sink;
  if (!o.no_render) rq.sink = (sink = std::make_unique<RenderSink>(o, video_runs)).get();
#else
  if (!o.video.empty()) throw std::invalid_argument("--video needs the renderer (configure with -DMOT3D_WITH_VIEWER=ON)");
  if (!o.no_render && !o.quiet) std::fprintf(stderr, "mot3d run: rendering skipped (built without the viewer)\n");
#endif
  const lidar::RunSummary s = lidar::run_sequence(rq);
  video_runs.commit_all();
#ifdef MOT3D_HAVE_VIEWER
  if (sink && render_summary) {
    char line[256];
    std::snprintf(line, sizeof line, "  render: median %.1f ms/frame (%s)\n", sink->stats().median_frame_ms,
                  sink->stats().context.c_str());
    *render_summary = line;
  }
#endif
  return s;
}

// --sequences: each SSSS/ folder of --points run as `--sequence SSSS` would be, into one
// output (frames to OUTPUT/render/SSSS/, videos VIDEO-SSSS.mp4), staged as one run, each in a
// process of its own (child_process.hpp); with --shard, this part's sequences into a part folder.
void run_dataset(const RunOptions& o, const CLI::App& cmd) {
  const std::vector<std::string> all = sequence_list(o.sequences, o.points, o.sequence);
  ListOutput out("run", o.shard, o.output);
  const std::vector<std::string> todo = out.items(all);
  const std::string staging = out.staging();
  [[maybe_unused]] const std::string video = o.video.empty() ? staging + "/video.mp4" : out.stage(o.video, "--video");
  int frames = 0;
  for (const auto& name : todo) {
    RunOptions one = o;
    one.points = (std::filesystem::path(o.points) / name).string();
    one.sequence = name;
    one.output = staging;
    one.render_subdir = "render/" + name;
#ifdef MOT3D_HAVE_VIEWER
    one.staged_video = viewer::nuscenes_video_path(video, name, all.size());
#endif
    one.quiet = true;
    frames += std::stoi(run_in_child([&] { return std::to_string(run_one(one, nullptr).frames); }, "sequence " + name));
  }
  out.commit(cmd, {"--quiet", "--video"});
  if (!o.quiet)
    std::printf("mot3d run%s: %zu sequences, %d frames -> %s (detection/ poses/ tracks/ states/ render/SSSS/)\n",
                out.which().c_str(), todo.size(), frames, o.output.c_str());
}

void run(const RunOptions& o, const CLI::App& cmd) {
  if (!o.sequences.empty()) return run_dataset(o, cmd);
  if (!o.shard.empty()) throw std::invalid_argument("--shard splits a list of sequences: give --sequences LIST or all");
  std::string render_summary;
  const lidar::RunSummary s = run_one(o, &render_summary);
  if (o.quiet) return;
  const double per_frame = s.frames ? static_cast<double>(s.detections[0] + s.detections[1] + s.detections[2]) / s.frames : 0;
  std::printf("mot3d run: sequence %s, %d frames, %.1f detections/frame (Car %zu, Pedestrian %zu, Cyclist %zu), "
              "%d tracks (%d longer than 1 s), %d frames with tracks\n",
              s.sequence.c_str(), s.frames, per_frame, s.detections[0], s.detections[1], s.detections[2], s.tracks,
              s.tracks_longer_than_1s, s.frames_with_tracks);
  std::printf("  median per frame: detection %.1f ms, odometry %.1f ms; whole run %.2f s\n", s.median_detect_ms,
              s.median_odometry_ms, s.seconds);
  std::string rendered;
  if (!render_summary.empty()) {
    rendered = " render/, " + (o.video.empty() ? o.output + "/video.mp4" : o.video);
    std::fputs(render_summary.c_str(), stdout);
  }
  std::printf("  -> %s (detection/ poses/ tracks/ states/%s)\n", o.output.c_str(), rendered.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Point clouds -> detect -> odometry -> track -> state export -> render, one command");
  cmd->add_option("--points", o->points, "Folder of point clouds (.pcd .bin .pcd.bin .ply)")->required()->check(kClouds);
  cmd->add_option("--output", o->output, "Output folder (detection/ poses/ tracks/ states/ render/ video.mp4)")->required();
  cmd->add_option("--video", o->video, "Video path (default OUTPUT/video.mp4)");
  cmd->add_option("--calib", o->calib, "KITTI calib file or folder: results in the camera frame (default: LiDAR frame)")
      ->check(kFileOrFolder);
  cmd->add_option("--poses", o->poses, "Given ego poses (file or folder of SSSS.txt) instead of LiDAR odometry")
      ->check(kFileOrFolder);
  cmd->add_option("--sequence", o->sequence, "Sequence name SSSS (default: the folder's name if four digits, else 0000)");
  cmd->add_option("--config", o->config, "Detector and odometry YAML (examples/config/detect_hdl64.yaml)")->check(kFile);
  cmd->add_option("--preset", o->preset, "Detector preset hdl64 or vlp32; a --config file's preset wins")
      ->capture_default_str();
  cmd->add_option("--tracker-config", o->tracker_config, "Tracker YAML (default: the lidar preset: ground with detection score x confidence and the Pedestrian/Cyclist class handover)")
      ->check(kFile);
  cmd->add_option("--frame-rate", o->frame_rate, "Frames per second of the clouds")->capture_default_str();
  cmd->add_flag("--no-render", o->no_render, "Stop after the state export");
  cmd->add_option("--sequences", o->sequences,
                  "Comma-separated sequences, or all: --points holds SSSS/ cloud folders (KITTI velodyne/); frames "
                  "to OUTPUT/render/SSSS/, videos VIDEO-SSSS.mp4");
  add_shard_option(cmd, o->shard);
  cmd->add_flag("--quiet", o->quiet, "No progress bar or summary");
  cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace mot3d::cli
