// Names, severity, ordering and the text / JSON forms of a FailureReport.
#include "mot3d/debug/failures.hpp"

#include "mot3d/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <tuple>

namespace mot3d::debug {

const char* to_string(FailureKind k) { return name_in(failure_kind_names(), k); }

const char* to_string(FailureStage s) {
  switch (s) {
    case FailureStage::LocalWrongMatch: return "local_wrong_match";
    case FailureStage::GlobalWrongMerge: return "global_wrong_merge";
    case FailureStage::GlobalWrongExtend: return "global_wrong_extend";
    case FailureStage::TerminationBirth: return "termination_birth";
    case FailureStage::Unknown: return "unknown";
    case FailureStage::None: return "none";
    case FailureStage::Gap: return "gap";
    case FailureStage::LateMerge: return "late_merge";
  }
  return "?";
}

double severity_of(FailureKind kind, int run) {
  double w = 1;
  if (kind == FailureKind::IdSwitch) w = 3;
  if (kind == FailureKind::Fragmentation) w = 2;
  return w + std::min(std::max(run, 0), 100) / 100.0;
}

void sort_events(std::vector<FailureEvent>& events) {
  std::stable_sort(events.begin(), events.end(), [](const FailureEvent& a, const FailureEvent& b) {
    if (a.severity != b.severity) return a.severity > b.severity;
    return std::tie(a.sequence, a.frame, a.gt_id, a.kind) < std::tie(b.sequence, b.frame, b.gt_id, b.kind);
  });
}

std::string format_failures(const FailureReport& r, std::size_t max_rows) {
  std::ostringstream os;
  os << "Failures (" << to_string(r.category) << ", IoU " << r.iou << ", track-score threshold "
     << r.score_threshold << "): " << r.id_switches << " IDS, " << r.fragmentations << " FRAG, "
     << r.false_positives << " FP, " << r.misses << " misses\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-8s %-5s %6s %-15s %-20s %5s %-14s %4s  %s\n", "severity", "seq", "frame",
                "event", "stage", "gt", "tracks", "run", "explanation");
  os << line;
  const std::size_t n = max_rows == 0 ? r.events.size() : std::min(max_rows, r.events.size());
  for (std::size_t i = 0; i < n; ++i) {
    const FailureEvent& e = r.events[i];
    std::string ids;
    for (std::size_t k = 0; k < e.track_ids.size(); ++k) ids += (k ? "," : "") + std::to_string(e.track_ids[k]);
    if (ids.empty()) ids = "-";
    const std::string gt = e.gt_id < 0 ? "-" : std::to_string(e.gt_id);
    std::snprintf(line, sizeof line, "%-8.2f %-5s %6d %-15s %-20s %5s %-14s %4d  ", e.severity, e.sequence.c_str(),
                  e.frame, to_string(e.kind), to_string(e.stage), gt.c_str(), ids.c_str(), e.run);
    os << line << e.explanation << "\n";
  }
  if (n < r.events.size()) os << "... " << r.events.size() - n << " more events (use --top 0 or --json)\n";
  for (const auto& w : r.warnings) os << "warning: " << w << "\n";
  return os.str();
}

std::string failures_to_json(const FailureReport& r) {
  using nlohmann::json;
  json events = json::array();
  for (const FailureEvent& e : r.events)
    events.push_back({{"sequence", e.sequence},
                      {"frame", e.frame},
                      {"kind", to_string(e.kind)},
                      {"stage", to_string(e.stage)},
                      {"gt_id", e.gt_id},
                      {"track_ids", e.track_ids},
                      {"severity", e.severity},
                      {"run", e.run},
                      {"also_fragmentation", e.also_fragmentation},
                      {"decision_frame", e.decision_frame},
                      {"explanation", e.explanation}});
  json j = {{"format", "mot3d-failures"},
            {"version", 1},
            {"category", to_string(r.category)},
            {"iou", r.iou},
            {"score_threshold", r.score_threshold},
            {"sequences", r.sequences},
            {"counts",
             {{"id_switches", r.id_switches},
              {"fragmentations", r.fragmentations},
              {"false_positives", r.false_positives},
              {"misses", r.misses}}},
            {"warnings", r.warnings},
            {"events", std::move(events)}};
  return j.dump(1) + "\n";
}

void write_failures_json(const std::string& path, const FailureReport& report) {
  io::write_file_atomic(path, failures_to_json(report));
}

}  // namespace mot3d::debug
