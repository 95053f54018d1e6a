#include "association/association.hpp"
#include "association/candidate_pairs.hpp"

namespace mot3d {

std::vector<Pair> local_association(const std::vector<Tracklet*>& high,
                                    const std::vector<const Detection*>& detections,
                                    const ClassConfig& cfg, const motion::MeasMat& R,
                                    const TrackerConfig& tc, TraceMatrix* trace) {
  lap::SparseCost cost;
  cost.clear(static_cast<int>(high.size()), static_cast<int>(detections.size()));
  std::vector<AffinityTerms> terms;
  int considered = 0;
  for_each_candidate(high, detections, R, cfg, [&](int t, int d) {
    ++considered;
    const AffinityTerms a = detection_affinity(*high[static_cast<std::size_t>(t)],
                                               *detections[static_cast<std::size_t>(d)], R,
                                               tc.ablation.size_affinity, cfg);
    if (a.total() <= cfg.gate_log_affinity) return;
    cost.add(t, d, -a.total());
    terms.push_back(a);
  });
  const lap::Assignment asg = lap::solve(tc.solver, cost, -cfg.gate_log_affinity);

  std::vector<Pair> out;
  for (std::size_t e = 0; e < cost.entries.size(); ++e) {
    const auto& ce = cost.entries[e];
    if (asg.row_to_col[static_cast<std::size_t>(ce.row)] == ce.col) out.push_back({ce.row, ce.col, terms[e]});
  }
  if (trace) {
    trace->row_labels.clear();
    trace->col_labels.clear();
    for (const Tracklet* t : high) trace->row_labels.push_back(TraceLabel::tracklet(t->id));
    for (std::size_t d = 0; d < detections.size(); ++d)  // index into `detections`
      trace->col_labels.push_back(TraceLabel::detection(static_cast<std::int64_t>(d)));
    for (std::size_t e = 0; e < cost.entries.size(); ++e) {
      const auto& ce = cost.entries[e];
      trace->entries.push_back({ce.row, ce.col, terms[e].position, terms[e].size, ce.cost, TraceBlock::Local});
    }
    for (const Pair& p : out) trace->assignment.emplace_back(p.a, p.b);
    trace->gated_out = static_cast<int>(high.size() * detections.size()) - static_cast<int>(cost.entries.size());
  }
  return out;
}

}  // namespace mot3d
