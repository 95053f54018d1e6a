// `mot3d run`: options -> mot3d::pipeline::run_lidar_sequence, with the renderer passed in
// as a library call. Prints the progress and the summary; nothing else here.
#include "commands.hpp"
#include "detect_options.hpp"
#include "progress.hpp"

#include "mot3d/io/config_yaml.hpp"
#include "mot3d/pipeline/lidar_run.hpp"

#ifdef MOT3D_HAVE_VIEWER
#include "mot3d/viewer/render_job.hpp"
#endif

#include <cstdio>
#include <memory>

namespace mot3d::cli {

namespace {

struct RunOptions {
  std::string points, output, video, calib, poses, sequence, config, preset = "hdl64", tracker_config;
  double frame_rate = 10;
  bool no_render = false, quiet = false;
};

void run(const RunOptions& o) {
  pipeline::RunRequest rq;
  rq.points = o.points;
  rq.output = o.output;
  rq.video = o.video;
  rq.calib = o.calib;
  rq.poses = o.poses;
  rq.sequence = o.sequence;
  const io::DetectFileConfig cfg = detect_file_config(o.config, o.preset);
  rq.detector = cfg.detector;
  rq.odometry = cfg.odometry;
  if (!o.tracker_config.empty()) rq.tracker = io::load_tracker_config(o.tracker_config);
  rq.frame_rate = o.frame_rate;
  std::unique_ptr<Progress> bar;
  std::string current;
  rq.progress = [&](const std::string& stage, int done, int total) {
    if (stage != current) bar = std::make_unique<Progress>("mot3d run: " + stage, total, o.quiet), current = stage;
    bar->update(done);
  };
  if (!o.no_render) {
#ifdef MOT3D_HAVE_VIEWER
    rq.render = [&](const pipeline::RenderInputs& in) {
      viewer::RenderJob job;
      job.sources.points = in.points;
      job.sources.tracks = in.states;
      job.sources.detections = in.detections;
      job.sources.calib = in.calib;
      job.sources.poses = in.poses;
      job.sources.sequence = in.sequence;
      job.output_dir = in.output_dir;
      job.video = in.video;
      job.fps = o.frame_rate;
      viewer::run_render(job, [&](int done, int total) { rq.progress("render", done, total); });
    };
#else
    if (!o.quiet) std::fprintf(stderr, "mot3d run: rendering skipped (built without the viewer)\n");
#endif
  }
  const pipeline::RunSummary s = pipeline::run_lidar_sequence(rq);
  if (o.quiet) return;
  const double per_frame = s.frames ? static_cast<double>(s.detections[0] + s.detections[1] + s.detections[2]) / s.frames : 0;
  std::printf("mot3d run: sequence %s, %d frames, %.1f detections/frame (Car %zu, Pedestrian %zu, Cyclist %zu), "
              "%d tracks (%d longer than 1 s), %d frames with tracks\n",
              s.sequence.c_str(), s.frames, per_frame, s.detections[0], s.detections[1], s.detections[2], s.tracks,
              s.tracks_longer_than_1s, s.frames_with_tracks);
  std::printf("  median per frame: detection %.1f ms, odometry %.1f ms\n", s.median_detect_ms, s.median_odometry_ms);
  for (const auto& st : s.stages) std::printf("  %-16s %8.2f s\n", st.stage.c_str(), st.seconds);
  std::printf("  -> %s (detection/ poses/ tracks/ states/%s)\n", o.output.c_str(),
              s.video.empty() ? "" : (" render/, " + s.video).c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Point clouds -> detect -> odometry -> track -> state export -> render, one command");
  cmd->add_option("--points", o->points, "Folder of point clouds (.pcd .bin .pcd.bin .ply)")->required();
  cmd->add_option("--output", o->output, "Output folder (detection/ poses/ tracks/ states/ render/ video.mp4)")->required();
  cmd->add_option("--video", o->video, "Video path (default OUTPUT/video.mp4)");
  cmd->add_option("--calib", o->calib, "KITTI calib file or folder: results in the camera frame (default: LiDAR frame)");
  cmd->add_option("--poses", o->poses, "Given ego poses (file or folder of SSSS.txt) instead of LiDAR odometry");
  cmd->add_option("--sequence", o->sequence, "Sequence name SSSS (default: the folder's name if four digits, else 0000)");
  cmd->add_option("--config", o->config, "Detector and odometry YAML (examples/config/detect_hdl64.yaml)");
  cmd->add_option("--preset", o->preset, "Detector preset hdl64 or vlp32; a --config file's preset wins")
      ->capture_default_str();
  cmd->add_option("--tracker-config", o->tracker_config, "Tracker YAML (default: the ground preset, as the run has ego poses)");
  cmd->add_option("--frame-rate", o->frame_rate, "Frames per second of the clouds")->capture_default_str();
  cmd->add_flag("--no-render", o->no_render, "Stop after the state export");
  cmd->add_flag("--quiet", o->quiet, "No progress bar or summary");
  cmd->callback([o] { run(*o); });
}

}  // namespace mot3d::cli
