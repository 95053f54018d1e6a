// `mot3d eval`: KITTI 3D MOT metrics (AB3DMOT protocol) and HOTA. Thin wrapper over
// mot3d::eval::evaluate_kitti.
#include "arguments.hpp"
#include "commands.hpp"

#include "mot3d/eval.hpp"

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace mot3d::cli {

namespace {

struct EvalArgs {
  std::string format = "kitti", gt, results, category = "Car", sequences, seqmap, json, markdown;
  bool markdown_header = false;
  double iou = 0.25;
  bool no_drift = false, continuity = false, quiet = false, no_per_sequence = false;
};

void run(const EvalArgs& a) {
  if (a.format != "kitti") throw std::runtime_error("--format: only 'kitti' is supported");
  eval::KittiEvalRequest req;
  req.gt_dir = a.gt;
  req.results_dir = a.results;
  req.iou_threshold = a.iou;
  req.seqmap = a.seqmap;
  req.sequences = split_list(a.sequences);
  req.reproduce_score_drift = !a.no_drift;
  req.keep_previous_matches = a.continuity;
  req.categories = categories_of(a.category);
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
  cmd->add_option("--format", args->format, "dataset format (kitti)")->capture_default_str();
  cmd->add_option("--gt", args->gt, "ground-truth folder (label_02/SSSS.txt)")->required();
  cmd->add_option("--results", args->results, "tracker output folder (SSSS.txt)")->required();
  cmd->add_option("--category", args->category, "Car, Pedestrian, Cyclist or all")->capture_default_str();
  cmd->add_option("--iou", args->iou, "3D IoU threshold of a match, in (0, 1]")->capture_default_str();
  auto* seqs = cmd->add_option("--sequences", args->sequences, "comma-separated sequences, e.g. 0000,0002");
  cmd->add_option("--seqmap", args->seqmap, "KITTI seqmap file (SSSS empty FIRST LAST)")->excludes(seqs);
  cmd->add_option("--json", args->json, "write every metric to this JSON file (atomically)");
  cmd->add_flag("--no-drift", args->no_drift,
                "average track scores once (the reference re-averages every pass, which drifts)");
  cmd->add_flag("--keep-previous-matches", args->continuity,
                "CLEAR MOT continuity: keep last frame's GT/track pairs while they pass the IoU threshold "
                "(the reference does not)");
  cmd->add_flag("--no-per-sequence", args->no_per_sequence, "omit the per-sequence table");
  cmd->add_flag("--quiet", args->quiet, "print nothing (use with --json)");
  cmd->add_option("--markdown", args->markdown, "print only markdown table rows labelled LABEL (values in %)");
  cmd->add_flag("--markdown-header", args->markdown_header, "with --markdown: print the table header first");
  cmd->callback([args] { run(*args); });
}

}  // namespace mot3d::cli
