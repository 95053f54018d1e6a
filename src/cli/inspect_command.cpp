// `mot3d inspect`: failure frames of a traced run against KITTI ground truth
// (mot3d::debug::find_failures), optionally a debugging sheet for one frame.
#include "arguments.hpp"
#include "path_checks.hpp"
#include "commands.hpp"

#include "mot3d/debug/failures.hpp"
#include "mot3d/io/sequence.hpp"

// Compiled twice: into the executable, and with MOT3D_HAVE_VIEWER into the visual plugin,
// which runs `inspect --frame` (a debugging sheet; visual_commands.hpp).
#ifdef MOT3D_HAVE_VIEWER
#include "failure_marks.hpp"
#include "mot3d/viewer/debug_sheet.hpp"
#endif

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace mot3d::cli {

namespace {

struct InspectArgs {
  std::string trace, gt, results, category = "Car", sequences, json, sequence, output, states;
  double iou = 0.25;
  std::size_t top = 40;
  std::optional<int> frame;
  int context = 1;
  bool quiet = false;
};

void run(const InspectArgs& a) {
  debug::InspectRequest rq;
  rq.trace = a.trace;
  rq.gt_dir = a.gt;
  rq.results_dir = a.results;
  rq.category = category_from_string(a.category);
  if (rq.category == Category::Unknown) throw std::invalid_argument("--category must be Car, Pedestrian or Cyclist");
  rq.iou = a.iou;
  rq.sequences = split_list(a.sequences);
  if (a.frame) {
    if (a.sequence.empty() || a.output.empty()) throw std::invalid_argument("--frame needs --sequence and --output");
    if (rq.sequences.empty()) rq.sequences = {a.sequence};
  }
  const debug::FailureReport report = debug::find_failures(rq);
  if (!a.json.empty()) debug::write_failures_json(a.json, report);
  if (!a.quiet) std::cout << debug::format_failures(report, a.top);
  else
    for (const auto& w : report.warnings) std::cerr << "mot3d inspect: warning: " << w << "\n";
#ifdef MOT3D_HAVE_VIEWER
  if (a.frame) {
    viewer::DebugSheetRequest sq;
    sq.trace = a.trace;
    sq.trace = io::sequence_file_for(sq.trace, a.sequence, io::SequenceFile::Trace, "--trace");
    sq.states = a.states;
    if (!sq.states.empty()) sq.states = io::sequence_file_for(sq.states, a.sequence, io::SequenceFile::StateExport, "--states");
    sq.gt_dir = a.gt;
    sq.sequence = a.sequence;
    sq.frame = *a.frame;
    sq.context = a.context;
    sq.failures = failure_marks(report);
    sq.output_dir = a.output;
    const std::string path = viewer::render_debug_sheet(sq);
    if (!a.quiet) std::cout << "debugging sheet: " << path << "\n";
  }
#endif
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto a = std::make_shared<InspectArgs>();
  auto* cmd = app.add_subcommand("inspect", "Failure frames of a traced run (ID switches, fragments, FP, misses) "
                                            "and the association stage that caused each identity error");
  cmd->add_option("--trace", a->trace, "SSSS.trace.jsonl file or folder (mot3d track --trace)")->required()->check(kFileOrFolder);
  cmd->add_option("--gt", a->gt, "ground-truth folder (label_02/SSSS.txt)")->required()->check(kFolder);
  cmd->add_option("--results", a->results, "result folder of the same run (SSSS.txt)")->required()->check(kFolder);
  cmd->add_option("--category", a->category, "Car, Pedestrian or Cyclist")->capture_default_str();
  cmd->add_option("--iou", a->iou, "3D IoU threshold of a match, in (0, 1]")->capture_default_str();
  cmd->add_option("--sequences", a->sequences, "comma-separated sequences (default: those of the trace)");
  cmd->add_option("--json", a->json, "write every event to this JSON file (atomically)");
  cmd->add_option("--top", a->top, "print at most N events, most severe first (0: all)")->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "print nothing but warnings (use with --json)");
  cmd->add_option("--frame", a->frame, "render a debugging sheet of this frame (needs the viewer)");
  cmd->add_option("--sequence", a->sequence, "with --frame: the sequence, e.g. 0000");
  cmd->add_option("--output", a->output, "with --frame: folder for sheet_SSSS_NNNNNN.png");
  cmd->add_option("--states", a->states, "with --frame: state export (SSSS.jsonl or its folder)")->check(kFileOrFolder);
  cmd->add_option("--context", a->context, "with --frame: frames before/after shown")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace mot3d::cli
