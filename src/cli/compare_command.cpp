// `mot3d compare`: two KITTI-format result sets frame by frame (boxes only in one,
// identity changes). Thin wrapper over mot3d::eval::compare_result_folders.
#include "arguments.hpp"
#include "path_checks.hpp"
#include "commands.hpp"

#include "mot3d/eval/compare.hpp"

#include <iostream>
#include <memory>

namespace mot3d::cli {

namespace {

struct CompareArgs {
  std::string a, b, category = "all", sequences, json;
  double iou = 0.9, moved_iou = 0.25;
  std::size_t frames = 20;
  bool quiet = false, no_per_sequence = false;
};

void run(const CompareArgs& args) {
  eval::CompareOptions opt;
  opt.iou_threshold = args.iou;
  opt.moved_iou = args.moved_iou;
  opt.categories = categories_of(args.category);
  opt.sequences = split_list(args.sequences);
  opt.max_listed_frames = args.frames;
  const eval::ComparisonReport rep = eval::compare_result_folders(args.a, args.b, opt);
  if (args.json == "-") {
    std::cout << eval::comparison_to_json(rep);
    for (const auto& w : rep.warnings) std::cerr << "mot3d compare: warning: " << w << "\n";
    return;
  }
  if (!args.json.empty()) eval::write_comparison_json(args.json, rep);
  if (!args.quiet)
    std::cout << eval::format_comparison(rep, !args.no_per_sequence);
  else
    for (const auto& w : rep.warnings) std::cerr << "mot3d compare: warning: " << w << "\n";
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "Compare two KITTI result sets frame by frame: boxes in one only, "
                                            "identity changes (no ground truth needed)");
  cmd->add_option("A", a->a, "first result folder (SSSS.txt, or <prefix>_<Class>/SSSS.txt), or one SSSS.txt")
      ->required()
      ->check(kFileOrFolder);
  cmd->add_option("B", a->b, "second result folder or file, same layouts")->required()->check(kFileOrFolder);
  cmd->add_option("--iou", a->iou, "3D IoU a box pair needs to count as the same box, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--moved-iou", a->moved_iou,
                  "unmatched A and B boxes overlapping this much are listed as one moved box (0: off)")
      ->capture_default_str();
  cmd->add_option("--class,--category", a->category, "Car, Pedestrian, Cyclist, a comma list, or all")
      ->capture_default_str();
  cmd->add_option("--sequences", a->sequences, "comma-separated sequences (default: those of A and B)");
  cmd->add_option("--frames", a->frames, "list the first N differing frames (0: none)")->capture_default_str();
  cmd->add_option("--json", a->json, "write the whole comparison as JSON to this file (atomically); '-': to stdout "
                                     "instead of the table");
  cmd->add_flag("--no-per-sequence", a->no_per_sequence, "omit the per-sequence rows");
  cmd->add_flag("--quiet", a->quiet, "print nothing but warnings (use with --json)");
  cmd->callback([a] { run(*a); });
}

}  // namespace mot3d::cli
