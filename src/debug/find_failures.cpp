// find_failures: read the trace and the KITTI folders, evaluate with per-frame
// matches, replay the trace, attribute every failure.
#include "mot3d/debug/attribution.hpp"
#include "mot3d/strings.hpp"
#include "mot3d/io/sequence.hpp"
#include "mot3d/io/trace_io.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mot3d::debug {

namespace {

// sequence -> frames, from a trace file or a folder of SSSS.trace.jsonl.
std::map<std::string, std::vector<FrameTrace>> load_traces(const std::string& path,
                                                           const std::vector<std::string>& wanted) {
  std::map<std::string, std::vector<FrameTrace>> out;
  auto add_file = [&](const std::string& file) {
    for (auto& f : io::read_trace(file)) out[f.sequence].push_back(std::move(f.trace));
  };
  if (fs::is_directory(path)) {
    if (!wanted.empty()) {
      for (const auto& s : wanted) {
        add_file(io::sequence_file_for(path, s, io::SequenceFile::Trace, "trace"));
      }
    } else {
      const auto names = io::sequences_with(path, io::SequenceFile::Trace);
      if (names.empty()) throw std::runtime_error(path + ": no *.trace.jsonl files");
      for (const auto& s : names) add_file(io::sequence_file_for(path, s, io::SequenceFile::Trace, "trace"));
    }
  } else if (fs::exists(path)) {
    add_file(path);
  } else {
    throw std::runtime_error(path + ": trace file or folder not found");
  }
  for (auto& [name, frames] : out)
    std::stable_sort(frames.begin(), frames.end(),
                     [](const FrameTrace& a, const FrameTrace& b) { return a.frame < b.frame; });
  return out;
}

}  // namespace

FailureReport find_failures(const InspectRequest& request) {
  if (request.category == Category::Unknown) throw std::invalid_argument("inspect: category must be Car, Pedestrian or Cyclist");
  if (!(request.iou > 0 && request.iou <= 1)) throw std::invalid_argument("inspect: IoU threshold must be in (0, 1]");
  const bool traced = !request.trace.empty();
  std::map<std::string, std::vector<FrameTrace>> traces;
  if (traced) traces = load_traces(request.trace, request.sequences);
  std::vector<std::string> names = request.sequences;
  if (names.empty() && traced)
    for (const auto& [name, frames] : traces) names.push_back(name);
  if (names.empty() && !traced) names = io::sequences_with(request.results_dir, io::SequenceFile::Text);
  for (const auto& n : names)
    if (traced && !traces.count(n)) throw std::runtime_error(request.trace + ": no trace of sequence " + n);
  if (names.empty())
    throw std::runtime_error((traced ? request.trace + ": the trace holds no frames" : request.results_dir + ": no SSSS.txt results"));

  eval::KittiEvalRequest er;
  er.gt_dir = request.gt_dir;
  er.results_dir = request.results_dir;
  er.categories = {request.category};
  er.iou_threshold = request.iou;
  er.sequences = names;
  FailureReport report;
  report.category = request.category;
  report.iou = request.iou;
  report.sequences = names;
  const auto data = eval::load_kitti_sequences(er, &report.warnings);
  eval::EvalOptions eo;
  eo.category = request.category;
  eo.iou_threshold = request.iou;
  eo.compute_hota = false;
  eo.record_matches = true;
  const eval::ClassResult cr = eval::evaluate_class(data, eo);
  report.score_threshold = cr.best_threshold;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const TraceIndex index = traced ? TraceIndex(traces.at(data[i].name)) : TraceIndex();
    if (traced) {
      const TraceCheck check = check_results_against_trace(index, data[i].results, request.category);
      if (!check.ok())
        report.warnings.push_back(check.summary(data[i].name) +
                                  " (were the results written by the run that wrote this trace?)");
    }
    const auto sr = std::find_if(cr.sequences.begin(), cr.sequences.end(),
                                 [&](const eval::SequenceResult& r) { return r.name == data[i].name; });
    if (sr == cr.sequences.end()) throw std::runtime_error("evaluator returned no result for " + data[i].name);
    auto events = analyse_sequence(data[i], *sr, index, request.iou);
    for (auto& e : events) {
      if (e.kind == FailureKind::IdSwitch) ++report.id_switches;
      if (e.kind == FailureKind::Fragmentation || e.also_fragmentation) ++report.fragmentations;
      if (e.kind == FailureKind::FalsePositive) ++report.false_positives;
      if (e.kind == FailureKind::Miss) ++report.misses;
      report.events.push_back(std::move(e));
    }
  }
  sort_events(report.events);
  return report;
}

}  // namespace mot3d::debug
