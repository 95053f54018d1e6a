#include "hota.hpp"

#include "frame_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mot3d::eval::detail {

double hota_alpha(int i) { return 0.05 + 0.05 * i; }

namespace {

using Key = long long;  // (gt trajectory, result track)
Key key(int g, int t) { return (static_cast<Key>(g) << 32) | static_cast<unsigned>(t); }

// DetA, DetRe, DetPr and HOTA from TP/FN/FP and AssA, then the means over alpha.
void finalise(Hota& h) {
  h.hota = h.deta = h.assa = h.loca = h.detre = h.detpr = h.assre = h.asspr = 0;
  for (int a = 0; a < kHotaAlphas; ++a) {
    const double tp = static_cast<double>(h.tp_a[a]);
    h.alpha[a] = hota_alpha(a);
    h.detre_a[a] = tp / std::max(1.0, tp + static_cast<double>(h.fn_a[a]));
    h.detpr_a[a] = tp / std::max(1.0, tp + static_cast<double>(h.fp_a[a]));
    h.deta_a[a] = tp / std::max(1.0, tp + static_cast<double>(h.fn_a[a] + h.fp_a[a]));
    h.hota_a[a] = std::sqrt(h.deta_a[a] * h.assa_a[a]);
    h.hota += h.hota_a[a];
    h.deta += h.deta_a[a];
    h.assa += h.assa_a[a];
    h.loca += h.loca_a[a];
    h.detre += h.detre_a[a];
    h.detpr += h.detpr_a[a];
    h.assre += h.assre_a[a];
    h.asspr += h.asspr_a[a];
  }
  const double n = kHotaAlphas;
  h.hota /= n;
  h.deta /= n;
  h.assa /= n;
  h.loca /= n;
  h.detre /= n;
  h.detpr /= n;
  h.assre /= n;
  h.asspr /= n;
}

}  // namespace

Hota hota_sequence(const PreparedSequence& seq, int set) {
  Hota h;
  const std::size_t n_traj = seq.trajectory_ids.size(), n_tracks = seq.tracks.size();
  std::vector<double> gt_count(n_traj, 0), trk_count(n_tracks, 0);
  for (const auto& f : seq.frames) {
    for (const auto& g : f.gt)
      if (!g.ignored) {
        gt_count[static_cast<std::size_t>(g.trajectory)] += 1;
        ++h.gt_dets;
      }
    for (const auto& t : f.trk)
      if (!t.hota_excluded[set]) {
        trk_count[static_cast<std::size_t>(t.track)] += 1;
        ++h.tracker_dets;
      }
  }
  if (h.tracker_dets == 0 || h.gt_dets == 0) {
    for (int a = 0; a < kHotaAlphas; ++a) {
      h.fn_a[a] = h.gt_dets;
      h.fp_a[a] = h.tracker_dets;
      h.loca_a[a] = 1.0;
    }
    finalise(h);
    return h;
  }
  auto kept = [&](const Frame& f, const Pair& p) {
    return !f.gt[static_cast<std::size_t>(p.g)].ignored && !f.trk[static_cast<std::size_t>(p.t)].hota_excluded[set];
  };

  // Global alignment: per frame, sim / (row sum + column sum - sim) accumulated per
  // (trajectory, track), then divided by |gt| + |trk| - that sum.
  std::unordered_map<Key, double> potential;
  std::vector<double> row_sum, col_sum;
  for (const auto& f : seq.frames) {
    if (f.pairs.empty()) continue;
    row_sum.assign(f.gt.size(), 0);
    col_sum.assign(f.trk.size(), 0);
    for (const auto& p : f.pairs)
      if (kept(f, p)) {
        row_sum[static_cast<std::size_t>(p.g)] += p.iou;
        col_sum[static_cast<std::size_t>(p.t)] += p.iou;
      }
    for (const auto& p : f.pairs)
      if (kept(f, p)) {
        const double denom = row_sum[static_cast<std::size_t>(p.g)] + col_sum[static_cast<std::size_t>(p.t)] - p.iou;
        if (denom > std::numeric_limits<double>::epsilon())
          potential[key(f.gt[static_cast<std::size_t>(p.g)].trajectory, f.trk[static_cast<std::size_t>(p.t)].track)] += p.iou / denom;
      }
  }
  auto alignment = [&](int traj, int track) {
    auto it = potential.find(key(traj, track));
    if (it == potential.end()) return 0.0;
    return it->second / (gt_count[static_cast<std::size_t>(traj)] + trk_count[static_cast<std::size_t>(track)] - it->second);
  };

  // Per frame: maximise alignment x similarity, then count matches per alpha.
  std::vector<std::unordered_map<Key, double>> matches(kHotaAlphas);
  std::array<double, kHotaAlphas> loc{};
  MatchWorkspace ws;
  std::vector<int> candidates, pair_of_g;
  std::vector<double> score;
  const double eps = std::numeric_limits<double>::epsilon();
  for (const auto& f : seq.frames) {
    if (f.pairs.empty()) continue;
    candidates.clear();
    score.assign(f.pairs.size(), 0);
    for (int p = 0; p < static_cast<int>(f.pairs.size()); ++p) {
      const Pair& pr = f.pairs[static_cast<std::size_t>(p)];
      if (!kept(f, pr)) continue;
      score[static_cast<std::size_t>(p)] =
          alignment(f.gt[static_cast<std::size_t>(pr.g)].trajectory, f.trk[static_cast<std::size_t>(pr.t)].track) * pr.iou;
      candidates.push_back(p);
    }
    pair_of_g.assign(f.gt.size(), -1);
    match_pairs(f.pairs, candidates, static_cast<int>(f.gt.size()), static_cast<int>(f.trk.size()),
                false, [&](int p) { return score[static_cast<std::size_t>(p)]; }, ws, pair_of_g);
    for (int p : pair_of_g) {
      if (p < 0) continue;
      const Pair& pr = f.pairs[static_cast<std::size_t>(p)];
      const Key k = key(f.gt[static_cast<std::size_t>(pr.g)].trajectory, f.trk[static_cast<std::size_t>(pr.t)].track);
      for (int a = 0; a < kHotaAlphas; ++a) {
        if (!(pr.iou >= hota_alpha(a) - eps)) continue;
        ++h.tp_a[a];
        matches[a][k] += 1;
        loc[a] += pr.iou;
      }
    }
  }
  for (int a = 0; a < kHotaAlphas; ++a) {
    h.fn_a[a] = h.gt_dets - h.tp_a[a];
    h.fp_a[a] = h.tracker_dets - h.tp_a[a];
    double assa = 0, assre = 0, asspr = 0;
    for (const auto& [k, c] : matches[a]) {
      const double gc = gt_count[static_cast<std::size_t>(k >> 32)];
      const double tc = trk_count[static_cast<std::size_t>(k & 0xffffffff)];
      assa += c * (c / std::max(1.0, gc + tc - c));
      assre += c * (c / std::max(1.0, gc));
      asspr += c * (c / std::max(1.0, tc));
    }
    const double tp = std::max(1.0, static_cast<double>(h.tp_a[a]));
    h.assa_a[a] = assa / tp;
    h.assre_a[a] = assre / tp;
    h.asspr_a[a] = asspr / tp;
    h.loca_a[a] = std::max(1e-10, loc[a]) / std::max(1e-10, static_cast<double>(h.tp_a[a]));
  }
  finalise(h);
  return h;
}

Hota hota_combine(const std::vector<Hota>& seqs) {
  Hota h;
  std::array<double, kHotaAlphas> assa{}, assre{}, asspr{}, loca{};
  for (const auto& s : seqs) {
    h.gt_dets += s.gt_dets;
    h.tracker_dets += s.tracker_dets;
    for (int a = 0; a < kHotaAlphas; ++a) {
      h.tp_a[a] += s.tp_a[a];
      h.fn_a[a] += s.fn_a[a];
      h.fp_a[a] += s.fp_a[a];
      const double w = static_cast<double>(s.tp_a[a]);
      assa[a] += s.assa_a[a] * w;
      assre[a] += s.assre_a[a] * w;
      asspr[a] += s.asspr_a[a] * w;
      loca[a] += s.loca_a[a] * w;
    }
  }
  for (int a = 0; a < kHotaAlphas; ++a) {
    const double tp = static_cast<double>(h.tp_a[a]);
    h.assa_a[a] = assa[a] / std::max(1.0, tp);
    h.assre_a[a] = assre[a] / std::max(1.0, tp);
    h.asspr_a[a] = asspr[a] / std::max(1.0, tp);
    h.loca_a[a] = std::max(1e-10, loca[a]) / std::max(1e-10, tp);  // TrackEval: 0/0 -> 1
  }
  finalise(h);
  return h;
}

}  // namespace mot3d::eval::detail
