// The reference's compute3rdPartyMetrics, on prepared sequences. Accumulation order of
// every floating-point sum follows the reference (frame order, row order), so that the
// 4-decimal values agree.
#include <algorithm>
#include <unordered_map>
#include "clear_mot.hpp"

#include "frame_matching.hpp"
#include "trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace mot3d::eval::detail {

namespace {

struct Sums {
  long tp = 0, fp = 0, fn = 0, itp = 0, ifn = 0, n_gt = 0, n_igt = 0, n_tr = 0, n_itr = 0;
  long frame_slots = 0;
  double total_cost = 0;  // sum of (1 - cost) over matches
  double modp_sum = 0;    // sum of per-frame MODP_t
  TrajectoryStats traj;
};

void add(Sums& a, const Sums& b) {
  a.tp += b.tp;
  a.fp += b.fp;
  a.fn += b.fn;
  a.itp += b.itp;
  a.ifn += b.ifn;
  a.n_gt += b.n_gt;
  a.n_igt += b.n_igt;
  a.n_tr += b.n_tr;
  a.n_itr += b.n_itr;
  a.frame_slots += b.frame_slots;
  a.traj.ids += b.traj.ids;
  a.traj.frag += b.traj.frag;
  a.traj.mt += b.traj.mt;
  a.traj.pt += b.traj.pt;
  a.traj.ml += b.traj.ml;
  a.traj.trajectories += b.traj.trajectories;
  a.traj.ignored_trajectories += b.traj.ignored_trajectories;
}

// Derived metrics, with the reference's formulas and zero-division conventions.
ClearMot finish(const Sums& s, double total_cost, double modp_sum, double threshold, double r) {
  ClearMot m;
  m.threshold = threshold;
  m.recall_point = r;
  m.tp = s.tp;
  m.fp = s.fp;
  m.fn = s.fn;
  m.ids = s.traj.ids;
  m.frag = s.traj.frag;
  m.ignored_tp = s.itp;
  m.ignored_fn = s.ifn;
  m.gt_counted = s.n_gt;
  m.gt_ignored = s.n_igt;
  m.tracker_boxes = s.n_tr;
  m.tracker_ignored = s.n_itr;
  m.mt_count = s.traj.mt;
  m.pt_count = s.traj.pt;
  m.ml_count = s.traj.ml;
  m.gt_trajectories = s.traj.trajectories;
  m.gt_trajectories_ignored = s.traj.ignored_trajectories;
  const long counted = s.traj.trajectories - s.traj.ignored_trajectories;
  if (counted > 0) {
    m.mt = s.traj.mt / static_cast<double>(counted);
    m.pt = s.traj.pt / static_cast<double>(counted);
    m.ml = s.traj.ml / static_cast<double>(counted);
  }
  if (s.fp + s.tp != 0 && s.tp + s.fn != 0) {
    m.recall = s.tp / static_cast<double>(s.tp + s.fn);
    m.precision = s.tp / static_cast<double>(s.fp + s.tp);
  }
  if (m.recall + m.precision != 0) m.f1 = 2. * (m.precision * m.recall) / (m.precision + m.recall);
  if (s.frame_slots != 0) {
    m.far = s.fp / static_cast<double>(s.frame_slots);
    m.modp = modp_sum / static_cast<double>(s.frame_slots);
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (s.n_gt == 0) {
    m.mota = m.moda = m.smota = m.motal = -inf;
  } else {
    const double n_gt = static_cast<double>(s.n_gt);
    m.mota = 1 - static_cast<double>(s.fn + s.fp + s.traj.ids) / n_gt;
    m.moda = 1 - static_cast<double>(s.fn + s.fp) / n_gt;
    m.smota = std::min(1.0, std::max(0.0, 1 - (static_cast<double>(s.fn + s.fp + s.traj.ids) -
                                                (1 - r) * n_gt) /
                                                   (r * n_gt)));
    if (s.traj.ids == 0)
      m.motal = m.mota;
    else
      m.motal = 1 - (static_cast<double>(s.fn + s.fp) + std::log10(static_cast<double>(s.traj.ids))) / n_gt;
  }
  m.motp = s.tp == 0 ? 0 : total_cost / static_cast<double>(s.tp);
  return m;
}

// Track averages for this pass: from the per-box scores the first time, then from the
// stored averages (n copies summed left to right: the reference's drift).
void update_tracks(PreparedSequence& seq, double threshold, bool drift) {
  for (auto& t : seq.tracks) {
    double avg;
    if (!t.averaged) {
      double sum = 0;
      for (double s : t.scores) sum += s;
      avg = sum / static_cast<double>(t.scores.size());
      t.averaged = true;
    } else if (drift) {
      double sum = 0;
      for (std::size_t i = 0; i < t.scores.size(); ++i) sum += t.score;
      avg = sum / static_cast<double>(t.scores.size());
    } else {
      avg = t.score;
    }
    t.score = avg;
    t.active = !(avg < threshold);
  }
}

}  // namespace

PassResult run_pass(std::vector<PreparedSequence>& seqs, double threshold, double recall_point,
                    const EvalOptions& options, bool first, int hota_set,
                    std::vector<std::vector<FrameMatches>>* record) {
  PassResult out;
  Sums all;
  double total_cost = 0, modp_sum = 0;  // running sums across sequences, reference order
  MatchWorkspace ws;
  std::vector<int> candidates, pair_of_g, g_of_t, active, kept_t;
  if (record) record->assign(seqs.size(), {});
  for (std::size_t si = 0; si < seqs.size(); ++si) {
    PreparedSequence& seq = seqs[si];
    update_tracks(seq, threshold, options.reproduce_score_drift);
    Sums s;
    s.frame_slots = seq.nominal_slots;
    double seq_cost = 0, seq_modp = 0;
    TrajectoryBuilder traj(seq.trajectory_ids.size());
    std::vector<FrameMatches>* rec = record ? &(*record)[si] : nullptr;
    std::unordered_map<int, int> previous;  // GT track id -> result track id, last frame
    long next_slot = 0;
    // A slot without boxes adds MODP 1 and ends continuity, in slot order as the reference.
    auto empty_slots_until = [&](long end) {
      for (; next_slot < end; ++next_slot) {
        modp_sum += 1.0;
        seq_modp += 1.0;
        previous.clear();
        if (rec) rec->push_back(FrameMatches{static_cast<int>(next_slot), {}, {}});
      }
    };
    for (std::size_t fi = 0; fi < seq.frames.size(); ++fi) {
      Frame& f = seq.frames[fi];
      empty_slots_until(f.slot);
      ++next_slot;
      const int G = static_cast<int>(f.gt.size()), T = static_cast<int>(f.trk.size());
      active.assign(static_cast<std::size_t>(T), 0);
      int n_active = 0;
      for (int t = 0; t < T; ++t)
        if (seq.tracks[static_cast<std::size_t>(f.trk[t].track)].active) {
          active[t] = 1;
          ++n_active;
        }
      s.n_gt += G;
      s.n_tr += n_active;

      candidates.clear();
      for (int p = 0; p < static_cast<int>(f.pairs.size()); ++p)
        if (f.pairs[p].gated && active[f.pairs[p].t]) candidates.push_back(p);
      pair_of_g.assign(static_cast<std::size_t>(G), -1);
      if (options.keep_previous_matches && !previous.empty()) {
        // Pairs that continue last frame's correspondence are fixed first.
        kept_t.assign(static_cast<std::size_t>(T), 0);
        for (int p : candidates) {
          const Pair& pr = f.pairs[p];
          const auto it = previous.find(f.gt[pr.g].track_id);
          if (it != previous.end() && it->second == f.trk[pr.t].track_id && pair_of_g[pr.g] < 0 && !kept_t[pr.t]) {
            pair_of_g[pr.g] = p;
            kept_t[pr.t] = 1;
          }
        }
        candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                        [&](int p) { return pair_of_g[f.pairs[p].g] >= 0 || kept_t[f.pairs[p].t]; }),
                         candidates.end());
      }
      match_pairs(f.pairs, candidates, G, T, true, [&](int p) { return f.pairs[p].iou; }, ws,
                  pair_of_g);
      if (options.keep_previous_matches) {
        previous.clear();
        for (int g = 0; g < G; ++g)
          if (pair_of_g[g] >= 0) previous[f.gt[g].track_id] = f.trk[f.pairs[pair_of_g[g]].t].track_id;
      }
      g_of_t.assign(static_cast<std::size_t>(T), -1);

      long matched = 0;
      double tmpc = 0;
      for (int g = 0; g < G; ++g) {
        const int p = pair_of_g[g];
        if (p < 0) continue;
        const Pair& pr = f.pairs[p];
        g_of_t[pr.t] = g;
        f.trk[pr.t].valid = true;
        total_cost += 1 - pr.cost;
        seq_cost += 1 - pr.cost;
        tmpc += 1 - pr.cost;
        ++matched;
        if (first) out.matched_scores.push_back(seq.tracks[static_cast<std::size_t>(f.trk[pr.t].track)].score);
      }
      // Unmatched results: ignored when neutral/small/DontCare and never matched before.
      long ignored_trk = 0;
      for (int t = 0; t < T; ++t)
        if (active[t] && g_of_t[t] < 0 && f.trk[t].ignorable && !f.trk[t].valid) ++ignored_trk;
      long itp = 0, ifn = 0, fn = 0;
      for (int g = 0; g < G; ++g) {
        const bool m = pair_of_g[g] >= 0;
        if (f.gt[g].ignored) {
          if (m) {
            ++itp;
            tmpc -= 1 - f.pairs[pair_of_g[g]].cost;
          } else {
            ++ifn;
          }
        } else if (!m) {
          ++fn;
        }
      }
      if (hota_set >= 0) {
        // HOTA drops what CLEAR MOT ignores: results below the threshold, results
        // matched to ignored GT, unmatched neutral/small/DontCare results.
        for (int t = 0; t < T; ++t) {
          const int g = g_of_t[t];
          f.trk[t].hota_excluded[hota_set] = !active[t] || (g >= 0 ? f.gt[g].ignored : f.trk[t].ignorable);
        }
      }
      const long tmptp = matched - itp;
      s.tp += matched;
      s.itp += itp;
      s.ifn += ifn;
      s.fn += fn;
      s.n_gt -= itp + ifn;
      s.n_igt += itp + ifn;
      s.n_itr += ignored_trk;
      s.fp += n_active - matched - ignored_trk;
      const double modp_t = tmptp != 0 ? tmpc / static_cast<double>(tmptp) : 1.0;
      modp_sum += modp_t;
      seq_modp += modp_t;

      traj.add_frame(f.slot, f, pair_of_g);

      if (rec) {
        FrameMatches fm;
        fm.frame = f.slot;
        for (int t = 0; t < T; ++t) {
          TrackerMatch tm;
          tm.object = f.trk[t].object;
          tm.track_id = f.trk[t].track_id;
          tm.score = seq.tracks[static_cast<std::size_t>(f.trk[t].track)].score;
          tm.below_threshold = !active[t];
          tm.gt = g_of_t[t];
          tm.ignored = active[t] && g_of_t[t] < 0 && f.trk[t].ignorable && !f.trk[t].valid;
          tm.false_positive = active[t] && g_of_t[t] < 0 && !tm.ignored;
          fm.tracker.push_back(tm);
        }
        for (int g = 0; g < G; ++g) {
          GtMatch gm;
          gm.object = f.gt[g].object;
          gm.track_id = f.gt[g].track_id;
          gm.ignored = f.gt[g].ignored;
          if (pair_of_g[g] >= 0) {
            gm.tracker = f.pairs[pair_of_g[g]].t;
            gm.iou = f.pairs[pair_of_g[g]].iou;
          }
          fm.gt.push_back(gm);
        }
        rec->push_back(std::move(fm));
      }
    }
    empty_slots_until(seq.frame_slots);
    s.traj = traj.finish(rec);
    out.per_sequence.push_back(finish(s, seq_cost, seq_modp, threshold, recall_point));
    add(all, s);
  }
  out.total = finish(all, total_cost, modp_sum, threshold, recall_point);
  return out;
}

std::vector<std::pair<double, double>> recall_thresholds(std::vector<double> scores, long num_gt) {
  std::vector<std::pair<double, double>> out;
  if (scores.empty() || num_gt <= 0) return out;
  std::sort(scores.begin(), scores.end(), std::greater<double>());
  const double step = 1 / (41.0 - 1.0);
  const double n = static_cast<double>(num_gt);
  double current = 0;
  const std::size_t last = scores.size() - 1;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const double lo = static_cast<double>(i + 1) / n;
    const double hi = i < last ? static_cast<double>(i + 2) / n : lo;
    if ((hi - current) < (current - lo) && i < last) continue;
    out.emplace_back(scores[i], current);
    current += step;
  }
  out.erase(out.begin());  // the point at recall 0
  return out;
}

}  // namespace mot3d::eval::detail
