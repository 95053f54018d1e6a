// `mot3d crossval`: cross-validation of tracker candidates (eval::score_crossval over the
// results of pipeline::run_crossval_items), whole, one shard of it, or a merge of shard parts.
#include "path_checks.hpp"
#include "arguments.hpp"
#include "commands.hpp"

#include "mot3d/eval/crossval_parts.hpp"
#include "mot3d/io/atomic_file.hpp"
#include "mot3d/io/config_yaml.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/pipeline/crossval_track.hpp"
#include "mot3d/strings.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace mot3d::cli {

namespace {

namespace fs = std::filesystem;

struct CrossvalArgs {
  std::string data, gt, detections, calib, poses, sequences, groups, base, cells, shard, output;
  std::vector<std::string> candidates, grids, merge;
  double frame_rate = 10.0;
  int resamples = 2000, jobs = 0;
  std::uint64_t seed = 1;
  bool quiet = false;
};

std::string absolute(const std::string& p) { return p.empty() ? p : fs::absolute(p).lexically_normal().string(); }

// "a;b;c" -> {"a", "b", "c"}.
std::vector<std::string> split_on(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (std::size_t e; (e = s.find(sep, b)) != std::string::npos; b = e + 1) out.push_back(s.substr(b, e - b));
  out.push_back(s.substr(b));
  return out;
}

// LABEL=@DIR | [LABEL=]preset:NAME[;key=value...] | [LABEL=]FILE.yaml[;key=value...]
eval::CrossvalCandidateSpec candidate_of(const std::string& text) {
  eval::CrossvalCandidateSpec c;
  const auto eq = text.find('=');
  std::string spec = text;
  const bool labelled = eq != std::string::npos && text.find_first_of(";@:/") > eq;
  if (labelled) {
    c.label = text.substr(0, eq);
    spec = text.substr(eq + 1);
  }
  if (!spec.empty() && spec[0] == '@') {
    if (c.label.empty()) throw std::invalid_argument("--candidate " + quoted_value(text) + ": a result folder needs a label (LABEL=@DIR)");
    c.results_dir = absolute(spec.substr(1));
    if (!fs::is_directory(c.results_dir)) throw std::invalid_argument("--candidate " + quoted_value(text) + ": no such folder");
    return c;
  }
  const auto parts = split_on(spec, ';');
  TrackerConfig cfg;
  if (parts[0].rfind("preset:", 0) == 0) {
    cfg = preset(parts[0].substr(7));
    if (c.label.empty()) c.label = parts[0].substr(7);
  } else {
    cfg = io::load_tracker_config(parts[0]);
    if (c.label.empty()) c.label = fs::path(parts[0]).stem().string();
  }
  for (std::size_t i = 1; i < parts.size(); ++i) io::apply_override(cfg, parts[i]);
  validate(cfg);
  if (c.label.empty()) throw std::invalid_argument("--candidate " + quoted_value(text) + ": empty label");
  c.config_yaml = io::tracker_config_to_yaml(cfg);
  return c;
}

// The base's configuration with every combination of the --grid values (the last key varies
// fastest); labelled "key=value key=value".
std::vector<eval::CrossvalCandidateSpec> grid_candidates(const eval::CrossvalCandidateSpec& base,
                                                         const std::vector<std::string>& grids) {
  if (grids.empty()) return {};
  if (base.is_results()) throw std::invalid_argument("--grid: the base " + quoted_value(base.label) + " is a result folder");
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  for (const auto& g : grids) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size())
      throw std::invalid_argument("--grid " + quoted_value(g) + ": expected key=v1,v2,...");
    axes.emplace_back(g.substr(0, eq), split_list(g.substr(eq + 1)));
  }
  std::vector<eval::CrossvalCandidateSpec> out;
  std::vector<std::size_t> at(axes.size(), 0);
  for (;;) {
    TrackerConfig cfg = io::apply_tracker_config_yaml(kitti_preset(), base.config_yaml, base.label);
    eval::CrossvalCandidateSpec c;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const std::string set = axes[a].first + "=" + axes[a].second[at[a]];
      io::apply_override(cfg, set);
      c.label += (c.label.empty() ? "" : " ") + set;
    }
    validate(cfg);
    c.config_yaml = io::tracker_config_to_yaml(cfg);
    out.push_back(std::move(c));
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].second.size()) at[--a] = 0;
    if (a == 0) break;
  }
  return out;
}

eval::CrossvalRun build_run(const CrossvalArgs& a) {
  eval::CrossvalRun run;
  const std::string data = a.data.empty() ? "" : absolute(a.data);
  auto in_data = [&](const std::string& given, const char* sub, bool optional) {
    if (!given.empty()) return absolute(given);
    if (data.empty()) return std::string();
    const std::string p = (fs::path(data) / sub).string();
    return optional && !fs::is_directory(p) ? std::string() : p;
  };
  eval::CrossvalSetup& s = run.setup;
  s.gt_dir = in_data(a.gt, "label_02", false);
  run.detections = in_data(a.detections, "detection", true);
  run.calib = in_data(a.calib, "calib", true);
  run.poses = in_data(a.poses, "poses", true);
  run.frame_rate = a.frame_rate;
  if (s.gt_dir.empty()) throw std::invalid_argument("--data or --gt is required");
  if (!fs::is_directory(s.gt_dir)) throw std::invalid_argument(s.gt_dir + ": no such ground-truth folder");
  if (!(a.frame_rate > 0)) throw std::invalid_argument("--frame-rate must be > 0");
  s.sequences = a.sequences.empty() ? io::list_sequences(s.gt_dir) : split_list(a.sequences);
  if (s.sequences.empty()) throw std::invalid_argument(s.gt_dir + ": no SSSS.txt ground-truth files");
  if (a.groups.empty()) {
    s.folds = eval::leave_one_sequence_out(s.sequences);
  } else {
    s.groups = true;
    s.folds = eval::leave_one_group_out(s.sequences, eval::read_groups_file(a.groups), a.groups);
  }
  if (a.cells.empty()) s.cells = eval::box_quality_cells();
  else
    for (const auto& c : split_list(a.cells)) s.cells.push_back(eval::parse_cell(c, "--cells"));
  if (a.resamples < 1 || a.resamples > 1000000) throw std::invalid_argument("--resamples must be in [1, 1000000]");
  s.bootstrap = {a.resamples, a.seed};
  for (const auto& c : a.candidates) run.candidates.push_back(candidate_of(c));
  if (run.candidates.empty()) throw std::invalid_argument("--candidate: at least one is required");
  s.base = 0;
  if (!a.base.empty()) {
    const auto it = std::find_if(run.candidates.begin(), run.candidates.end(),
                                 [&](const auto& c) { return c.label == a.base; });
    if (it == run.candidates.end()) throw std::invalid_argument("--base " + quoted_value(a.base) + ": no candidate has that label");
    s.base = static_cast<std::size_t>(it - run.candidates.begin());
  }
  for (auto& c : grid_candidates(run.candidates[s.base], a.grids)) run.candidates.push_back(std::move(c));
  for (std::size_t i = 0; i < run.candidates.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (run.candidates[i].label == run.candidates[j].label)
        throw std::invalid_argument("--candidate: label '" + run.candidates[i].label + "' given twice");
  const bool tracks = std::any_of(run.candidates.begin(), run.candidates.end(), [](const auto& c) { return !c.is_results(); });
  if (tracks && run.detections.empty()) throw std::invalid_argument("--data or --detections is required for tracker candidates");
  return run;
}

void score_and_write(const eval::CrossvalRun& run, const std::vector<std::string>& texts, const CrossvalArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto gt = eval::load_crossval_ground_truth(run.setup);
  const auto report = eval::score_crossval(run.setup, gt, eval::crossval_candidate_results(run, texts), a.jobs);
  if (!a.output.empty()) {
    if (fs::is_directory(a.output)) throw std::invalid_argument("--output " + a.output + ": a folder (the report is a file)");
    io::write_file_atomic(a.output, eval::crossval_report_json(report, eval::crossval_run_json(run)));
  }
  if (!a.quiet) std::cout << eval::format_crossval_table(report);
  std::fprintf(stderr, "mot3d crossval: %zu candidates, %zu folds, %zu cells scored in %.1f s%s%s\n", run.candidates.size(),
               run.setup.folds.size(), run.setup.cells.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               a.output.empty() ? "" : " -> ", a.output.c_str());
}

void run_crossval(const CrossvalArgs& a) {
  if (!a.merge.empty()) {
    if (!a.candidates.empty() || !a.grids.empty() || !a.data.empty() || !a.gt.empty() || !a.shard.empty())
      throw std::invalid_argument("--merge takes only --output, --jobs and --quiet: the run is described by its parts");
    std::vector<eval::CrossvalPart> parts;
    for (const auto& m : a.merge)
      for (const auto& f : eval::crossval_part_files(m)) parts.push_back(eval::read_crossval_part(f));
    const auto texts = eval::merge_crossval_parts(parts);
    return score_and_write(parts.front().run, texts, a);
  }
  const eval::CrossvalRun run = build_run(a);
  const Shard shard = a.shard.empty() ? Shard{} : parse_shard(a.shard, "--shard");
  if (!a.shard.empty() && a.output.empty()) throw std::invalid_argument("--shard needs --output PART_DIR");
  const auto t0 = std::chrono::steady_clock::now();
  auto results = pipeline::run_crossval_items(run, shard, a.jobs);
  std::fprintf(stderr, "mot3d crossval: %zu of %zu items (candidate x sequence) run in %.1f s\n", results.size(),
               eval::crossval_items(run).size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!a.shard.empty()) {
    eval::CrossvalPart part;
    part.shard = shard;
    part.run = run;
    part.fingerprint = eval::crossval_fingerprint(run);
    part.results = std::move(results);
    fs::create_directories(a.output);
    const std::string path = (fs::path(a.output) / eval::crossval_part_file_name(shard)).string();
    io::write_file_atomic(path, eval::crossval_part_json(part));
    std::fprintf(stderr, "mot3d crossval: part %s (fingerprint %s) -> %s\n", shard.text().c_str(), part.fingerprint.c_str(),
                 path.c_str());
    return;
  }
  std::vector<std::string> texts;
  for (auto& r : results) texts.push_back(std::move(r.second));
  score_and_write(run, texts, a);
}

}  // namespace

void add_crossval_command(CLI::App& app) {
  auto a = std::make_shared<CrossvalArgs>();
  auto* cmd = app.add_subcommand(
      "crossval", "Cross-validate tracker candidates: leave one sequence (or group) out, paired against a base");
  cmd->add_option("--data", a->data, "Dataset in the KITTI layout: label_02/, detection/, optional calib/ and poses/")
      ->check(kFolder);
  cmd->add_option("--gt", a->gt, "Ground-truth folder (default DATA/label_02)")->check(kFolder);
  cmd->add_option("--detections", a->detections, "Detection folder (default DATA/detection)")->check(kFolder);
  cmd->add_option("--calib", a->calib, "Calibration folder (default DATA/calib when it exists)")->check(kFolder);
  cmd->add_option("--poses", a->poses, "Ego pose folder (default DATA/poses when it exists)")->check(kFolder);
  cmd->add_option("--sequences", a->sequences, "Comma-separated sequences (default: every ground-truth file)");
  cmd->add_option("--groups", a->groups, "File of 'SEQUENCE GROUP' lines: leave one group out")->check(kFile);
  cmd->add_option("--candidate", a->candidates,
                  "LABEL=preset:NAME, [LABEL=]FILE.yaml (either with ;key=value overrides) or LABEL=@RESULTS_DIR");
  cmd->add_option("--grid", a->grids, "key=v1,v2,...: candidates of the base with every combination of the values");
  cmd->add_option("--base", a->base, "Label of the base candidate (default: the first)");
  cmd->add_option("--cells", a->cells,
                  "Comma-separated CLASS@IOU cells (default Car@0.25,Car@0.5,Car@0.7,Pedestrian@0.25,Pedestrian@0.5,"
                  "Cyclist@0.25,Cyclist@0.5)");
  cmd->add_option("--resamples", a->resamples, "Bootstrap resamples")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Bootstrap seed")->capture_default_str();
  cmd->add_option("--frame-rate", a->frame_rate, "Frames per second without pose timestamps")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "Items tracked and evaluations run in parallel (default: cores)");
  cmd->add_option("--shard", a->shard, "I/N: run only this part of the (candidate x sequence) items into --output PART_DIR");
  cmd->add_option("--merge", a->merge, "Part files or folders of crossval-part-*.json to combine into the report")
      ->expected(1, -1)
      ->check(kFileOrFolder);
  cmd->add_option("--output", a->output, "Report JSON file (with --shard: the folder for the part)");
  cmd->add_flag("--quiet", a->quiet, "No table on stdout");
  cmd->callback([a] { run_crossval(*a); });
}

}  // namespace mot3d::cli
