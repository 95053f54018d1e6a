// `mot3d detect`: options -> mot3d::lidar::detect_sequence. Nothing else here.
#include "arguments.hpp"
#include "commands.hpp"
#include "path_checks.hpp"
#include "detect_options.hpp"
#include "progress.hpp"
#include "shard_part.hpp"

#include "mot3d/io/sequence.hpp"
#include "mot3d/lidar/run.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <cstdio>
#include <memory>

namespace mot3d::cli {

namespace {

struct DetectOptions {
  std::string points, output, calib, sequence, config, preset = "hdl64", sequences, shard;
  bool quiet = false;
};

// --sequences: every listed SSSS/ folder of --points into one output (det_<Class>/SSSS.txt
// each), staged as one run; with --shard, this part's sequences into a part folder.
void run_dataset(const DetectOptions& o, const CLI::App& cmd) {
  const std::vector<std::string> all = sequence_list(o.sequences, o.points, o.sequence);
  ListOutput out("detect", o.shard, o.output);
  const std::vector<std::string> todo = out.items(all);
  const std::string staging = out.staging();
  lidar::DetectRequest rq;
  rq.detector = detect_file_config(o.config, o.preset).detector;
  Progress bar("mot3d detect", static_cast<int>(todo.size()), o.quiet);
  int frames = 0, done = 0;
  std::array<std::size_t, kNumCategories> detections{};
  for (const auto& name : todo) {
    rq.points = (std::filesystem::path(o.points) / name).string();
    rq.sequence = name;
    if (!o.calib.empty()) rq.calib = io::read_calib_for(o.calib, name);
    const auto r = lidar::detect_sequence(rq, staging);
    frames += r.frames;
    for (std::size_t c = 0; c < detections.size(); ++c) detections[c] += r.detections[c];
    bar.update(++done, name);
  }
  out.commit(cmd, {"--quiet"});
  if (o.quiet) return;
  std::printf("mot3d detect%s: %zu sequences, %d frames, Car %zu / Pedestrian %zu / Cyclist %zu detections -> "
              "%s/det_<Class>/\n",
              out.which().c_str(), todo.size(), frames, detections[0], detections[1], detections[2], o.output.c_str());
}

void run(const DetectOptions& o, const CLI::App& cmd) {
  if (!o.sequences.empty()) return run_dataset(o, cmd);
  if (!o.shard.empty()) throw std::invalid_argument("--shard splits a list of sequences: give --sequences LIST or all");
  lidar::DetectRequest rq;
  rq.points = o.points;
  rq.sequence = o.sequence.empty() ? io::cloud_sequence_name(o.points) : o.sequence;
  rq.detector = detect_file_config(o.config, o.preset).detector;
  if (!o.calib.empty()) rq.calib = io::read_calib_for(o.calib, rq.sequence);
  std::unique_ptr<Progress> bar;
  rq.progress = [&](const std::string& stage, int done, int total) {
    if (!bar) bar = std::make_unique<Progress>("mot3d " + stage, total, o.quiet);
    bar->update(done);
  };
  const auto r = lidar::detect_sequence(rq, o.output);
  if (o.quiet) return;
  std::vector<double> ms = r.detect_ms;
  std::sort(ms.begin(), ms.end());
  std::printf("mot3d detect: sequence %s, %d frames, Car %zu / Pedestrian %zu / Cyclist %zu detections, "
              "median %.1f ms/frame -> %s/det_<Class>/%s.txt\n",
              r.sequence.c_str(), r.frames, r.detections[0], r.detections[1], r.detections[2],
              ms.empty() ? 0.0 : ms[ms.size() / 2], o.output.c_str(), r.sequence.c_str());
}

}  // namespace

void add_detect_command(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  auto* cmd = app.add_subcommand("detect", "Point clouds -> 3D detections (AB3DMOT format) with a classical PCL pipeline");
  cmd->add_option("--points", o->points, "Folder of point clouds (.pcd .bin .pcd.bin .ply)")->required()->check(kClouds);
  cmd->add_option("--output", o->output, "Detection folder: det_<Class>/SSSS.txt")->required();
  cmd->add_option("--calib", o->calib, "KITTI calib file or folder: write boxes in the camera frame")->check(kFileOrFolder);
  cmd->add_option("--sequence", o->sequence, "Sequence name SSSS (default: the folder's name if four digits, else 0000)");
  cmd->add_option("--config", o->config, "Detector YAML (examples/config/detect_hdl64.yaml)")->check(kFile);
  cmd->add_option("--preset", o->preset, "hdl64 or vlp32 (16/32 beams); a --config file's preset wins")
      ->capture_default_str();
  cmd->add_option("--sequences", o->sequences,
                  "Comma-separated sequences, or all: --points holds SSSS/ cloud folders (KITTI velodyne/)");
  add_shard_option(cmd, o->shard);
  cmd->add_flag("--quiet", o->quiet, "No progress bar or summary");
  cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace mot3d::cli
