#include "association/association.hpp"
#include "association/candidate_pairs.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <cmath>

namespace mot3d {

namespace {

// Filter estimates propagated by dt, computed once per (tracklet, dt).
class PropagationCache {
 public:
  explicit PropagationCache(const ProcessNoise& q) : q_(q) {}
  const motion::Ekf& get(const Tracklet& owner, const motion::Ekf& from, double dt) {
    auto& list = by_owner_[&owner];
    for (const auto& e : list)
      if (e.first == dt) return e.second;
    list.emplace_back(dt, from.predicted(dt, q_));
    return list.back().second;
  }

 private:
  const ProcessNoise& q_;
  std::unordered_map<const Tracklet*, std::deque<std::pair<double, motion::Ekf>>> by_owner_;  // stable refs
};

}  // namespace

double termination_cost(double conf, const ClassConfig& cfg, TerminationCost kind) {
  if (kind == TerminationCost::Paper) return -std::log(std::max(1.0 - conf, 1e-20));
  return -std::log(std::max(cfg.termination_constant - conf, 1e-20));
}

GlobalDecisions global_association(const std::vector<Tracklet*>& low, const std::vector<Tracklet*>& high,
                                   const std::vector<const Detection*>& leftovers,
                                   const ClassConfig& cfg, const motion::MeasMat& R,
                                   const TrackerConfig& tc, TraceMatrix* trace) {
  const int l = static_cast<int>(low.size()), h = static_cast<int>(high.size());
  const int d = static_cast<int>(leftovers.size());
  lap::SparseCost cost;
  cost.clear(l + d, h + l);
  std::vector<AffinityTerms> terms;
  std::vector<TraceBlock> blocks;
  auto add = [&](int r, int c, AffinityTerms a, double value, TraceBlock block) {
    cost.add(r, c, value);
    terms.push_back(a);
    blocks.push_back(block);
  };
  // A: low tracklet i <-> high tracklet j (re-identification / merge). Propagations are
  // cached per (tracklet, gap): most low tracklets are young and share their head time.
  if (tc.ablation.reidentification) {
    PropagationCache forward(cfg.process), backward(cfg.process);
    for (int i = 0; i < l; ++i)
      for (int j = 0; j < h; ++j) {
        const Tracklet& a = *low[static_cast<std::size_t>(i)];
        const Tracklet& b = *high[static_cast<std::size_t>(j)];
        if (!time_compatible(a, b)) continue;  // overlapping in time: infinite cost
        const Tracklet& first = a.tail_frame < b.head_frame ? a : b;
        const Tracklet& later = a.tail_frame < b.head_frame ? b : a;
        if (cfg.tracklet_affinity == TrackletAffinity::MeanVelocity) {
          const AffinityTerms t =
              mean_velocity_affinity(first, later, cfg.process, tc.ablation.size_affinity, cfg.size_form,
                                     cfg.gate_log_affinity);
          if (t.total() > cfg.gate_log_affinity) add(i, j, t, -t.total(), TraceBlock::Merge);
          continue;
        }
        const double gap = later.head_time - first.tail_time;
        const motion::Ekf& fwd = forward.get(first, first.tail, gap);
        if (!forward_may_pass_gate(later, fwd, cfg.gate_log_affinity)) continue;
        const motion::Ekf& bwd = backward.get(later, later.head, -gap);
        const AffinityTerms t = tracklet_affinity_from(first, later, fwd, bwd, tc.ablation.size_affinity, cfg.size_form);
        if (t.total() > cfg.gate_log_affinity) add(i, j, t, -t.total(), TraceBlock::Merge);
      }
  }
  // B: terminate low tracklet i (diagonal only).
  for (int i = 0; i < l; ++i)
    add(i, h + i, {}, termination_cost(low[static_cast<std::size_t>(i)]->confidence, cfg, tc.termination), TraceBlock::Terminate);
  // C: left-over detection k extends low tracklet i.
  for_each_candidate(low, leftovers, R, cfg, [&](int i, int k) {
    const AffinityTerms t = detection_affinity(*low[static_cast<std::size_t>(i)],
                                               *leftovers[static_cast<std::size_t>(k)], R,
                                               tc.ablation.size_affinity, cfg);
    if (t.total() > cfg.gate_log_affinity) add(l + k, h + i, t, -t.total(), TraceBlock::Extend);
  });

  const lap::Assignment asg = lap::solve(tc.solver, cost, -cfg.gate_log_affinity);

  GlobalDecisions out;
  for (std::size_t e = 0; e < cost.entries.size(); ++e) {
    const auto& ce = cost.entries[e];
    if (asg.row_to_col[static_cast<std::size_t>(ce.row)] != ce.col) continue;
    if (blocks[e] == TraceBlock::Merge) out.merges.push_back({ce.row, ce.col, terms[e]});
    else if (blocks[e] == TraceBlock::Terminate) out.terminations.push_back(ce.row);
    else out.extensions.push_back({ce.col - h, ce.row - l, terms[e]});
  }
  for (int k = 0; k < d; ++k)
    if (asg.row_to_col[static_cast<std::size_t>(l + k)] < 0) out.births.push_back(k);

  if (trace) {
    trace->row_labels.clear();
    trace->col_labels.clear();
    for (const Tracklet* t : low) trace->row_labels.push_back(TraceLabel::tracklet(t->id));
    for (int k = 0; k < d; ++k) trace->row_labels.push_back(TraceLabel::detection(k));  // index into leftovers
    for (const Tracklet* t : high) trace->col_labels.push_back(TraceLabel::tracklet(t->id));
    for (const Tracklet* t : low) trace->col_labels.push_back(TraceLabel::tracklet(t->id));
    for (std::size_t e = 0; e < cost.entries.size(); ++e) {
      const auto& ce = cost.entries[e];
      trace->entries.push_back({ce.row, ce.col, terms[e].position, terms[e].size, ce.cost, blocks[e]});
      if (asg.row_to_col[static_cast<std::size_t>(ce.row)] == ce.col) trace->assignment.emplace_back(ce.row, ce.col);
    }
    const long full = static_cast<long>(l) * h + static_cast<long>(d) * l;  // A and C blocks
    trace->gated_out = static_cast<int>(full - static_cast<long>(cost.entries.size()) + l);
  }
  return out;
}

}  // namespace mot3d
