#include "render_options.hpp"

#include "path_checks.hpp"

namespace mot3d::cli {

CLI::App* define_render_options(CLI::App& app, RenderOptions& opt) {
  RenderOptions* o = &opt;
  auto* cmd = app.add_subcommand("render", "Render point clouds, tracks, covariance ellipses, detections and ground "
                                           "truth to PNG frames, an MP4 and figures (headless)");
  auto& j = o->job;
  cmd->add_option("--points", j.sources.points, "Point clouds: DIR/SSSS/*.bin (KITTI) or DIR/*.{pcd,bin,pcd.bin,ply}")
      ->check(kClouds);
  cmd->add_option("--tracks", o->tracks,
                  "Tracker state export SSSS.jsonl (mot3d track --export-states) or KITTI result file, or a folder; "
                  "give it twice or more as NAME=PATH to draw the result sets side by side")
      ->check(labelled_path_of(io::PathKind::FileOrFolder));
  cmd->add_option("--detections", j.sources.detections, "Detections (AB3DMOT format): file, DIR/SSSS.txt or DIR/*_Class/")
      ->check(kFileOrFolder);
  cmd->add_option("--gt", j.sources.ground_truth, "Ground truth: KITTI label file or label_02 folder")->check(kFileOrFolder);
  cmd->add_option("--format", o->format, "Input format: kitti or nuscenes")->capture_default_str();
  cmd->add_option("--dataroot", o->dataroot, "nuScenes: folder holding VERSION/ (and samples/LIDAR_TOP/ if present)")
      ->check(kFolder);
  cmd->add_option("--version", o->version, "nuScenes: database version, e.g. v1.0-mini");
  cmd->add_option("--scenes", o->scenes, "nuScenes: comma-separated scene names (default: every scene)");
  cmd->add_option("--states", o->states,
                  "nuScenes: folder of <scene>.jsonl (mot3d track --format nuscenes --export-states): tracklets "
                  "with confidence and covariance")
      ->check(kFolder);
  cmd->add_option("--sequence", j.sources.sequence, "Sequence SSSS (default: the first found)");
  cmd->add_option("--sequences", o->sequences,
                  "Comma-separated sequences, or all (the SSSS/ folders of --points): each into OUTPUT/SSSS/, "
                  "videos as VIDEO-SSSS.mp4");
  cmd->add_option("--shard", o->shard,
                  "With --sequences: do part I of N of the list into --output as a part folder; `mot3d merge` "
                  "combines the N parts (docs/cluster.md)");
  cmd->add_option("--calib", j.sources.calib, "KITTI calib file or folder (moves velodyne points to the camera frame)")
      ->check(kFileOrFolder);
  cmd->add_option("--poses", j.sources.poses, "Ego poses file or folder (frame time_s x y z yaw): world frame view")
      ->check(kFileOrFolder);
  cmd->add_option("--output", j.output_dir,
                  "Output folder: frames/NNNNNN.png, svg/, trajectories.* (nuScenes: in one sub-folder per scene)")
      ->required();
  cmd->add_option("--video", j.video, "Also write an H.264 MP4 here (encoded with FFmpeg's libraries)");
  cmd->add_option("--view", o->view, "bev, chase or both (default: the style's, both)");
  cmd->add_option("--color-by", o->color_by,
                  "Track colours: confidence (with a colour bar), identity (a stable colour per track) or class "
                  "(default: the style's, confidence)");
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT in pixels, up to 16384 per side")->capture_default_str();
  cmd->add_option("--style", j.style_file, "YAML style file (see examples/style/default.yaml)")->check(kFile);
  cmd->add_option("--frames", o->frames, "Frame range A:B (inclusive; A: or :B open), or one frame A");
  cmd->add_option("--fps", j.fps, "Video frame rate (default: from the timestamps, else 10)");
  cmd->add_flag("--pdf", o->pdf, "Also write pdf/NNNNNN.pdf: every view as vector graphics (VTK GL2PS)");
  cmd->add_flag("--svg", o->svg, "Also write svg/NNNNNN.svg: every view as vector graphics");
  cmd->add_flag("--eps", o->eps, "Also write eps/NNNNNN.eps: every view as vector graphics");
  cmd->add_flag("--points-raster", o->points_raster, "Vector files: points as one raster image inside the page (default)");
  cmd->add_flag("--points-vector", o->points_vector, "Vector files: points as vector dots, subsampled to --point-budget");
  cmd->add_option("--point-budget", j.vector.point_budget, "Most vector points per file with --points-vector")
      ->capture_default_str();
  cmd->add_flag("--text-as-paths", o->text_as_paths,
                "EPS: text as outlines (identical everywhere, not searchable); PDF/SVG keep base-14 font text");
  cmd->add_option("--dpi", o->dpi, "Line widths, point sizes and fonts in points at this DPI (default: scaled for 720p)")
      ->check(CLI::Range(10.0, 2400.0));
  cmd->add_flag("--trajectories", j.trajectories,
                "Also write trajectories.png (and .pdf/.svg/.eps as asked): the whole sequence in BEV");
  cmd->add_flag("--no-frames", o->no_frames, "Do not write PNG frames (e.g. video only)");
  cmd->add_flag("--no-overlap", o->no_overlap, "Read, render and encode on one thread (default: overlapped)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar or summary");
  cmd->add_option("--trace", j.trace, "Association trace SSSS.trace.jsonl or folder (mot3d track --trace): marks events")
      ->check(kFileOrFolder);
  cmd->add_option("--results", o->results,
                  "nuScenes: the tracking submission JSON; KITTI: result folder for ground-truth failures with "
                  "--trace and --gt (default: --tracks if KITTI)")
      ->check(kFileOrFolder);
  cmd->add_option("--category", o->category, "Category for ground-truth failures")->capture_default_str();
  cmd->add_option("--iou", o->iou, "3D IoU threshold for ground-truth failures")->capture_default_str();
  cmd->add_flag("--lifecycle", j.lifecycle_marks, "Also mark terminations and births from the trace");
  cmd->add_flag("--only-failures", o->only_failures, "Draw only frames with events, with --context frames around each");
  cmd->add_option("--failure-kinds", o->failure_kinds,
                  "Events --only-failures keeps: id_switch,fragmentation,false_positive,miss,merge,termination,birth "
                  "(or with dashes)")
      ->capture_default_str();
  cmd->add_option("--context", o->context,
                  "Frames of context around each event (default 3 for --only-failures, 1 for --sheet)");
  cmd->add_option("--sheet", o->sheet,
                  "Write one debugging sheet for this frame (OUTPUT/sheet_SSSS_NNNNNN.png; --size default 1920x1080)");
  return cmd;
}

}  // namespace mot3d::cli
