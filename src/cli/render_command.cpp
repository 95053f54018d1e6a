// `mot3d render`: options -> mot3d::viewer::RenderJob -> run_render. Nothing else here.
#include "commands.hpp"

#include <cstdlib>
#include <iostream>

#ifdef MOT3D_HAVE_VIEWER
#include "progress.hpp"

#include "mot3d/viewer/render_job.hpp"

#include <memory>
#endif

namespace mot3d::cli {

#ifdef MOT3D_HAVE_VIEWER

namespace {

struct RenderOptions {
  viewer::RenderJob job;
  std::string format = "kitti", view, size = "1280x720", frames;
  bool no_frames = false, quiet = false, no_overlap = false;
};

void parse_size(const std::string& s, int& w, int& h) {
  const auto x = s.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    std::size_t a = 0, b = 0;
    w = std::stoi(s.substr(0, x), &a);
    h = std::stoi(s.substr(x + 1), &b);
    if (a != x || b != s.size() - x - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT in pixels, e.g. 1280x720, got '" + s + "'");
  }
}

void run(RenderOptions& o) {
  if (o.format != "kitti") throw std::invalid_argument("--format: only kitti is supported");
  parse_size(o.size, o.job.width, o.job.height);
  if (!o.view.empty()) o.job.view = viewer::view_mode_from_string(o.view);
  if (!o.frames.empty()) viewer::parse_frame_range(o.frames, o.job.sources.first_frame, o.job.sources.last_frame);
  o.job.write_frames = !o.no_frames;
  if (o.no_overlap) o.job.overlap = false;
  std::unique_ptr<Progress> bar;
  const auto stats = viewer::run_render(o.job, [&](int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("render", total, o.quiet);
    bar->update(done);
  });
  if (!o.quiet)
    std::cerr << "mot3d render: " << stats.frames << " frames, median " << static_cast<int>(stats.median_frame_ms + 0.5)
              << " ms/frame (" << stats.context << ")"
              << (o.job.video.empty() ? "" : ", video " + o.job.video) << "\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  auto* cmd = app.add_subcommand("render", "Render point clouds, tracks, covariance ellipses, detections and ground "
                                           "truth to PNG frames, an MP4 and figures (headless)");
  auto& j = o->job;
  cmd->add_option("--points", j.sources.points, "Point clouds: DIR/SSSS/*.bin (KITTI) or DIR/*.{pcd,bin,pcd.bin,ply}");
  cmd->add_option("--tracks", j.sources.tracks,
                  "Tracker state export SSSS.jsonl (mot3d track --export-states) or KITTI result file, or a folder");
  cmd->add_option("--detections", j.sources.detections, "Detections (AB3DMOT format): file, DIR/SSSS.txt or DIR/*_Class/");
  cmd->add_option("--gt", j.sources.ground_truth, "Ground truth: KITTI label file or label_02 folder");
  cmd->add_option("--format", o->format, "Input format")->capture_default_str();
  cmd->add_option("--sequence", j.sources.sequence, "Sequence SSSS (default: the first found)");
  cmd->add_option("--calib", j.sources.calib, "KITTI calib file or folder (moves velodyne points to the camera frame)");
  cmd->add_option("--poses", j.sources.poses, "Ego poses file or folder (frame time_s x y z yaw): world frame view");
  cmd->add_option("--output", j.output_dir, "Output folder: frames/NNNNNN.png, svg/, trajectories.*")->required();
  cmd->add_option("--video", j.video, "Also write an H.264 MP4 here (needs the ffmpeg program)");
  cmd->add_option("--view", o->view, "bev, chase or both (default: the style's, both)");
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT in pixels, up to 16384 per side")->capture_default_str();
  cmd->add_option("--style", j.style_file, "YAML style file (see examples/style/default.yaml)");
  cmd->add_option("--frames", o->frames, "Frame range A:B (inclusive; A: or :B open), or one frame A");
  cmd->add_option("--fps", j.fps, "Video frame rate (default: from the timestamps, else 10)");
  cmd->add_flag("--svg", j.write_svg, "Also write svg/NNNNNN.svg: the bird's-eye view as vector graphics");
  cmd->add_flag("--trajectories", j.trajectories, "Also write trajectories.png/.svg: the whole sequence in BEV");
  cmd->add_flag("--no-frames", o->no_frames, "Do not write PNG frames (e.g. video only)");
  cmd->add_flag("--no-overlap", o->no_overlap, "Read, render and encode on one thread (default: overlapped)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar or summary");
  cmd->callback([o] { run(*o); });
}

#else

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "(not built: configure with -DMOT3D_WITH_VIEWER=ON)");
  cmd->allow_extras();
  cmd->callback([] {
    std::cerr << "mot3d render: not built yet in this version (configure with -DMOT3D_WITH_VIEWER=ON)\n";
    std::exit(2);
  });
}

#endif

}  // namespace mot3d::cli
