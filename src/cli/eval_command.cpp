// `mot3d eval`: KITTI 3D MOT metrics (AB3DMOT protocol) and HOTA. Thin wrapper over
// mot3d::eval::evaluate_kitti, and over evaluate_kitti_each for --each-sequence (which alone
// can be split with --shard).
#include "arguments.hpp"
#include "path_checks.hpp"
#include "commands.hpp"
#include "shard_part.hpp"

#include "mot3d/eval.hpp"
#include "mot3d/eval/nuscenes.hpp"
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/eval_sequence_table.hpp"
#include "mot3d/io/nuscenes_db.hpp"
#include "mot3d/io/nuscenes_submission.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace mot3d::cli {

namespace {

struct EvalArgs {
  std::string format = "kitti", gt, results, category = "Car", sequences, seqmap, json, markdown;
  std::string dataroot, version, scenes, split, each_sequence, shard;
  bool markdown_header = false;
  double iou = 0.25;
  double max_range_m = 0;  // 0: no region filter (the KITTI protocol)
  double max_bearing_deg = 0;  // 0: no bearing filter
  int max_occlusion = 2;   // the reference's
  bool no_drift = false, continuity = false, quiet = false, no_per_sequence = false;
};

// nuScenes: the devkit's tracking evaluation on the database's scenes.
void run_nuscenes(const EvalArgs& a) {
  if (a.dataroot.empty() || a.version.empty()) throw std::invalid_argument("--format nuscenes needs --dataroot and --version");
  if (!a.scenes.empty() && !a.split.empty()) throw std::invalid_argument("--scenes and --split exclude each other");
  const auto t0 = std::chrono::steady_clock::now();
  const io::nuscenes::Database db = io::nuscenes::load_database(a.dataroot, a.version);
  const io::nuscenes::Submission sub = io::nuscenes::read_submission(a.results, io::nuscenes::SubmissionKind::Tracking, db);
  const std::vector<int> scenes = io::nuscenes::select_scenes(db, split_list(a.scenes), a.split);
  const auto t1 = std::chrono::steady_clock::now();
  const auto r = eval::nuscenes::evaluate_tracking(db, sub, scenes, {}, a.scenes.empty());
  if (!a.json.empty()) io::write_file_atomic(a.json, eval::nuscenes::tracking_result_json(r));
  if (!a.quiet) {
    std::cout << eval::nuscenes::format_tracking_result(r);
    std::printf("mot3d eval: %zu scenes; load %.3f s, evaluation %.3f s\n", r.scenes.size(),
                std::chrono::duration<double>(t1 - t0).count(), r.seconds);
  }
}

// --each-sequence DIR: every sequence (or with --shard, this part's) on its own, into DIR.
void run_each_sequence(const EvalArgs& a, const eval::KittiEvalRequest& req, const CLI::App& cmd) {
  const std::vector<std::string> all = eval::kitti_sequence_names(req);
  ListOutput out("eval", a.shard, a.each_sequence);
  const std::vector<std::string> mine = out.items(all);
  const std::string staging = out.staging();
  const std::vector<eval::EvalReport> reports = eval::evaluate_kitti_each(req, mine);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    for (const auto& w : reports[i].warnings) std::cerr << "mot3d eval: warning: " << w << "\n";
    io::write_file_atomic((std::filesystem::path(staging) / io::eval_sequence_file_name(mine[i])).string(),
                          eval::report_to_json(reports[i]));
  }
  // A part holds only its reports: the table over every sequence is written by `mot3d merge`.
  const std::string table = a.quiet || mine.empty() ? "" : io::eval_sequence_table(staging, mine);
  if (a.shard.empty()) io::write_eval_sequence_table(staging, mine);
  out.commit(cmd, {"--each-sequence", "--quiet"});
  if (a.quiet) return;
  std::cout << table;
  std::printf("mot3d eval%s: %zu of %zu sequences, each on its own -> %s\n", out.which().c_str(), mine.size(),
              all.size(), a.each_sequence.c_str());
}

// Only per-sequence metrics can be split: the pooled ones are not sums over sequences.
constexpr const char* kShardNeedsEachSequence =
    "--shard needs --each-sequence DIR: the pooled metrics cannot be merged from parts (the recall-point and "
    "best-MOTA score thresholds are chosen from the track scores of every sequence at once); evaluate the merged "
    "tracks in one process, or each sequence on its own with --each-sequence";

void run(const EvalArgs& a, const CLI::App& cmd) {
  if (!a.shard.empty() && a.each_sequence.empty()) throw std::invalid_argument(kShardNeedsEachSequence);
  if (a.format == "nuscenes") {
    if (!a.each_sequence.empty()) throw std::invalid_argument("--each-sequence: not available with --format nuscenes");
    return run_nuscenes(a);
  }
  if (a.format != "kitti") throw std::runtime_error("--format: 'kitti' or 'nuscenes'");
  if (a.gt.empty()) throw std::invalid_argument("--gt is required with --format kitti");
  eval::KittiEvalRequest req;
  req.gt_dir = a.gt;
  req.results_dir = a.results;
  req.iou_threshold = a.iou;
  req.seqmap = a.seqmap;
  req.sequences = split_list(a.sequences);
  req.reproduce_score_drift = !a.no_drift;
  req.keep_previous_matches = a.continuity;
  req.categories = categories_of(a.category);
  req.max_range_m = a.max_range_m;
  req.max_bearing_deg = a.max_bearing_deg;
  req.max_occlusion = a.max_occlusion;
  if (!a.each_sequence.empty()) return run_each_sequence(a, req, cmd);
  const eval::EvalReport rep = eval::evaluate_kitti(req);
  for (const auto& w : rep.warnings) std::cerr << "mot3d eval: warning: " << w << "\n";
  if (!a.json.empty()) eval::write_report_json(a.json, rep);
  if (!a.markdown.empty())
    std::cout << eval::format_markdown_rows(rep, a.markdown, a.markdown_header);
  else if (!a.quiet)
    std::cout << eval::format_report(rep, !a.no_per_sequence);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "KITTI 3D MOT metrics (AB3DMOT protocol: sAMOTA, AMOTA, "
                                         "CLEAR MOT) and HOTA");
  cmd->add_option("--format", args->format, "dataset format (kitti or nuscenes)")->capture_default_str();
  cmd->add_option("--gt", args->gt, "ground-truth folder (label_02/SSSS.txt; kitti)")->check(kFolder);
  cmd->add_option("--results", args->results, "tracker output folder (SSSS.txt), or the nuScenes tracking JSON")
      ->required()
      ->check(kFileOrFolder);
  cmd->add_option("--dataroot", args->dataroot, "nuScenes: folder holding VERSION/ (and samples/)")->check(kFolder);
  cmd->add_option("--version", args->version, "nuScenes: database version, e.g. v1.0-trainval");
  cmd->add_option("--scenes", args->scenes, "nuScenes: comma-separated scene names (default: every scene)");
  cmd->add_option("--split", args->split, "nuScenes: split name from VERSION/splits.json");
  cmd->add_option("--category", args->category, "Car, Pedestrian, Cyclist or all")->capture_default_str();
  cmd->add_option("--iou", args->iou, "3D IoU threshold of a match, in (0, 1]")->capture_default_str();
  cmd->add_option("--max-range", args->max_range_m,
                  "kitti: count only objects within METRES horizontally of the sensor (the origin of the "
                  "boxes' frame); GT and results beyond are don't care (default: no limit)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-bearing", args->max_bearing_deg,
                  "kitti: count only objects within DEGREES of the camera's optical axis (|atan2(x, z)|); GT "
                  "and results beside or behind are don't care (default: no limit)")
      ->check(CLI::Range(0.0, 180.0));
  cmd->add_option("--max-occlusion", args->max_occlusion,
                  "kitti: GT with a higher occlusion level (0-3) is don't care")
      ->capture_default_str()
      ->check(CLI::Range(0, 3));
  auto* seqs = cmd->add_option("--sequences", args->sequences, "comma-separated sequences, e.g. 0000,0002");
  cmd->add_option("--seqmap", args->seqmap, "KITTI seqmap file (SSSS empty FIRST LAST)")->excludes(seqs)->check(kFile);
  auto* json = cmd->add_option("--json", args->json, "write every metric to this JSON file (atomically)");
  cmd->add_flag("--no-drift", args->no_drift,
                "average track scores once (the reference re-averages every pass, which drifts)");
  cmd->add_flag("--keep-previous-matches", args->continuity,
                "CLEAR MOT continuity: keep last frame's GT/track pairs while they pass the IoU threshold "
                "(the reference does not)");
  auto* no_per_sequence = cmd->add_flag("--no-per-sequence", args->no_per_sequence, "omit the per-sequence table");
  cmd->add_flag("--quiet", args->quiet, "print nothing (use with --json)");
  auto* markdown =
      cmd->add_option("--markdown", args->markdown, "print only markdown table rows labelled LABEL (values in %)");
  cmd->add_flag("--markdown-header", args->markdown_header, "with --markdown: print the table header first");
  cmd->add_option("--each-sequence", args->each_sequence,
                  "evaluate every sequence on its own (its own recall points and best-MOTA threshold) into this "
                  "folder: SSSS.json each, and the table sequences.txt")
      ->excludes(json)
      ->excludes(markdown)
      ->excludes(no_per_sequence);
  add_shard_option(cmd, args->shard, "--each-sequence");
  cmd->callback([args, cmd] { run(*args, *cmd); });
}

}  // namespace mot3d::cli
