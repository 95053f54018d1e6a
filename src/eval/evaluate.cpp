// evaluate_class: pass 0, the recall-point passes, the best-MOTA pass (the reference's
// evaluate() for one class), then HOTA.
#include "mot3d/eval.hpp"

#include "clear_mot.hpp"
#include "hota.hpp"
#include "prepared.hpp"

#include <cmath>
#include <stdexcept>

namespace mot3d::eval {

ClassResult evaluate_class(const std::vector<SequenceData>& sequences, const EvalOptions& options) {
  if (!(options.iou_threshold > 0 && options.iou_threshold <= 1))
    throw std::invalid_argument("IoU threshold must be in (0, 1], got " + std::to_string(options.iou_threshold));
  if (!(options.max_range_m >= 0) || !std::isfinite(options.max_range_m))
    throw std::invalid_argument("maximum range must be a finite number of metres >= 0 (0: off), got " +
                                std::to_string(options.max_range_m));
  if (!(options.max_bearing_deg >= 0 && options.max_bearing_deg <= 180))
    throw std::invalid_argument("maximum bearing must be in [0, 180] degrees (0: off), got " +
                                std::to_string(options.max_bearing_deg));
  std::vector<detail::PreparedSequence> seqs;
  seqs.reserve(sequences.size());
  for (const auto& s : sequences) seqs.push_back(detail::prepare_sequence(s, options));

  ClassResult r;
  r.category = options.category;
  r.iou_threshold = options.iou_threshold;
  for (const auto& s : seqs) {
    r.gt_total += s.gt_total;
    r.gt_trajectories += static_cast<long>(s.trajectory_ids.size());
    r.tracker_total += s.tracker_total;
    r.tracker_trajectories += static_cast<long>(s.tracks.size());
  }

  // Pass 0 (no threshold) gives the recall points; its matching also defines HOTA's sets.
  const detail::PassResult pass0 = detail::run_pass(seqs, -10000, 1.0, options, true, 0, nullptr);

  const auto points = detail::recall_thresholds(pass0.matched_scores, pass0.total.tp + pass0.total.fn);
  double smota_sum = 0, mota_sum = 0, motp_sum = 0, best_mota = 0;
  for (const auto& [thr, rec] : points) {
    const detail::PassResult p = detail::run_pass(seqs, thr, rec, options, false, -1, nullptr);
    r.recall_points.push_back(p.total);
    smota_sum += p.total.smota;
    mota_sum += p.total.mota;
    motp_sum += p.total.motp;
    if (p.total.mota > best_mota) {
      best_mota = p.total.mota;
      r.best_threshold = thr;
      r.best_recall_point = rec;
    }
  }
  // The divisor stays 40 when there are fewer recall points (missing ones count as 0).
  r.samota = smota_sum / 40.0;
  r.amota = mota_sum / 40.0;
  r.amotp = motp_sum / 40.0;

  std::vector<std::vector<FrameMatches>> frames;
  const detail::PassResult final_pass = detail::run_pass(seqs, r.best_threshold, 1.0, options, false, 1,
                                                         options.record_matches ? &frames : nullptr);
  std::vector<Hota> seq_hota, seq_hota_best;
  if (options.compute_hota)
    for (const auto& s : seqs) {
      seq_hota.push_back(detail::hota_sequence(s, 0));
      seq_hota_best.push_back(detail::hota_sequence(s, 1));
    }
  r.best = final_pass.total;
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    SequenceResult sr;
    sr.name = seqs[i].name;
    sr.clear = final_pass.per_sequence[i];
    if (options.compute_hota) {
      sr.hota = seq_hota[i];
      sr.hota_at_best = seq_hota_best[i];
    }
    if (options.record_matches) sr.frames = std::move(frames[i]);
    r.sequences.push_back(std::move(sr));
  }
  if (options.compute_hota) {
    r.hota = detail::hota_combine(seq_hota);
    r.hota_at_best = detail::hota_combine(seq_hota_best);
  }
  return r;
}

OverallRow overall_row(const std::vector<ClassResult>& classes) {
  OverallRow o;
  if (classes.empty()) return o;
  for (const auto& c : classes) {
    o.samota += c.samota;
    o.amota += c.amota;
    o.amotp += c.amotp;
    o.mota += c.best.mota;
    o.motp += c.best.motp;
    o.hota += c.hota.hota;
    o.deta += c.hota.deta;
    o.assa += c.hota.assa;
    o.loca += c.hota.loca;
    o.ids += c.best.ids;
    o.frag += c.best.frag;
    o.fp += c.best.fp;
    o.fn += c.best.fn;
    o.tp += c.best.tp;
  }
  const double n = static_cast<double>(classes.size());
  o.samota /= n;
  o.amota /= n;
  o.amotp /= n;
  o.mota /= n;
  o.motp /= n;
  o.hota /= n;
  o.deta /= n;
  o.assa /= n;
  o.loca /= n;
  return o;
}

}  // namespace mot3d::eval
