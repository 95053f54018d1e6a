// Scoring of a cross-validation: every (candidate, cell, fold side) evaluation, run in parallel,
// then the summaries, paired comparisons, decisions and the `selected` rows.
#include "mot3d/eval/crossval.hpp"
#include "mot3d/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace mot3d::eval {

namespace {

double percent_or_zero(double v) { return std::isfinite(v) ? v * 100 : 0.0; }

// The sides of a fold that are evaluated: the held-out fold, the other folds, all sequences.
enum class Side { Held, Train, Pooled };

struct Scorer {
  const CrossvalSetup& setup;
  const std::vector<SequenceData>& gt;

  // The sequences of one side of fold k (indices into setup.sequences).
  std::vector<std::size_t> sequences_of(Side side, std::size_t k) const {
    std::vector<std::size_t> out;
    for (std::size_t s = 0; s < setup.sequences.size(); ++s) {
      if (side == Side::Pooled) {
        out.push_back(s);
        continue;
      }
      const auto& held = setup.folds[k].sequences;
      const bool in = std::find(held.begin(), held.end(), setup.sequences[s]) != held.end();
      if (in == (side == Side::Held)) out.push_back(s);
    }
    return out;
  }

  // `results_of(s)`: the result lines of sequence s.
  FoldScore evaluate(const std::vector<std::size_t>& seqs, const CrossvalCell& cell, bool hota,
                     const std::function<const std::vector<io::KittiObject>&(std::size_t)>& results_of) const {
    std::vector<SequenceData> data;
    data.reserve(seqs.size());
    for (std::size_t s : seqs) {
      SequenceData d = gt[s];
      d.results = results_of(s);
      data.push_back(std::move(d));
    }
    EvalOptions o;
    o.category = cell.category;
    o.iou_threshold = cell.iou;
    o.compute_hota = hota;
    const ClassResult r = evaluate_class(data, o);
    FoldScore f;
    f.samota = r.samota * 100;
    f.mota = percent_or_zero(r.best.mota);
    f.ids = static_cast<double>(r.best.ids);
    f.gt_counted = r.best.gt_counted;
    if (hota) {
      f.hota = percent_or_zero(r.hota.hota);
      f.loca = percent_or_zero(r.hota.loca);
    }
    return f;
  }
};

Summary summarise(const std::vector<double>& v, bool worst_is_highest) {
  Summary s;
  if (v.empty()) return s;
  double sum = 0, lo = v[0], hi = v[0];
  for (double x : v) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  s.mean = sum / static_cast<double>(v.size());
  s.worst = worst_is_highest ? hi : lo;
  s.spread = hi - lo;
  return s;
}

template <class F>
std::vector<double> column(const std::vector<FoldScore>& scores, F f) {
  std::vector<double> out;
  for (const auto& s : scores) out.push_back(f(s));
  return out;
}

void fill_summaries(CellReport& c) {
  c.samota = summarise(column(c.held_out, [](const FoldScore& f) { return f.samota; }), false);
  c.mota = summarise(column(c.held_out, [](const FoldScore& f) { return f.mota; }), false);
  c.ids = summarise(column(c.held_out, [](const FoldScore& f) { return f.ids; }), true);
  c.hota = summarise(column(c.held_out, [](const FoldScore& f) { return f.hota; }), false);
  c.loca = summarise(column(c.held_out, [](const FoldScore& f) { return f.loca; }), false);
}

void fill_versus(CellReport& c, const CellReport& base, const BootstrapOptions& b) {
  c.has_versus = true;
  auto get = [](const CellReport& r, double FoldScore::*m) {
    std::vector<double> out;
    for (const auto& f : r.held_out) out.push_back(f.*m);
    return out;
  };
  if (c.held_out.empty()) return;
  c.samota_vs_base = paired_stats(get(c, &FoldScore::samota), get(base, &FoldScore::samota), b);
  c.hota_vs_base = paired_stats(get(c, &FoldScore::hota), get(base, &FoldScore::hota), b);
  c.loca_vs_base = paired_stats(get(c, &FoldScore::loca), get(base, &FoldScore::loca), b);
}

}  // namespace

CrossvalReport score_crossval(const CrossvalSetup& setup, const std::vector<SequenceData>& ground_truth,
                              const std::vector<CandidateResults>& candidates, int jobs) {
  const std::size_t n = candidates.size(), nf = setup.folds.size(), nc = setup.cells.size();
  if (n == 0) throw std::invalid_argument("crossval: no candidate");
  if (setup.base >= n) throw std::invalid_argument("crossval: base candidate out of range");
  if (nf == 0 || nc == 0) throw std::invalid_argument("crossval: no fold or no cell");
  if (ground_truth.size() != setup.sequences.size()) throw std::invalid_argument("crossval: ground truth of other sequences");
  for (const auto& c : candidates)
    if (c.per_sequence.size() != setup.sequences.size())
      throw std::invalid_argument("crossval: candidate '" + c.label + "' lacks results of some sequences");
  const Scorer scorer{setup, ground_truth};
  // HOTA and LocA at each class's first cell only.
  std::vector<std::size_t> first_of_class(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    first_of_class[i] = i;
    for (std::size_t j = 0; j < i; ++j)
      if (setup.cells[j].category == setup.cells[i].category) {
        first_of_class[i] = j;
        break;
      }
  }

  // Phase 1: every candidate x cell x (pooled, held-out k, and with n > 1 the rest of k).
  const std::size_t per_cell = 1 + nf + (n > 1 ? nf : 0);
  std::vector<FoldScore> scores(n * nc * per_cell);
  auto slot = [&](std::size_t c, std::size_t cell, std::size_t j) -> FoldScore& {
    return scores[(c * nc + cell) * per_cell + j];
  };
  parallel_for(scores.size(), jobs, [&](std::size_t t) {
    const std::size_t j = t % per_cell, cell = (t / per_cell) % nc, c = t / per_cell / nc;
    const Side side = j == 0 ? Side::Pooled : j <= nf ? Side::Held : Side::Train;
    const std::size_t k = j == 0 ? 0 : j <= nf ? j - 1 : j - 1 - nf;
    slot(c, cell, j) = scorer.evaluate(scorer.sequences_of(side, k), setup.cells[cell], first_of_class[cell] == cell,
                                       [&](std::size_t s) -> const std::vector<io::KittiObject>& {
                                         return candidates[c].per_sequence[s];
                                       });
  });
  for (std::size_t c = 0; c < n; ++c)
    for (std::size_t cell = 0; cell < nc; ++cell)
      if (first_of_class[cell] != cell)
        for (std::size_t j = 0; j < per_cell; ++j) {
          slot(c, cell, j).hota = slot(c, first_of_class[cell], j).hota;
          slot(c, cell, j).loca = slot(c, first_of_class[cell], j).loca;
        }

  CrossvalReport rep;
  rep.setup = setup;
  // The folds of a cell: those where the base has counted ground truth of the class.
  std::vector<std::vector<int>> folds_of(nc);
  for (std::size_t cell = 0; cell < nc; ++cell)
    for (std::size_t k = 0; k < nf; ++k)
      if (slot(setup.base, cell, 1 + k).gt_counted > 0) folds_of[cell].push_back(static_cast<int>(k));
  auto cell_report = [&](std::size_t cell, const std::function<const FoldScore&(int)>& held, const FoldScore& pooled) {
    CellReport r;
    r.cell = setup.cells[cell];
    r.folds = folds_of[cell];
    for (int k : r.folds) r.held_out.push_back(held(k));
    r.pooled = pooled;
    fill_summaries(r);
    return r;
  };
  for (std::size_t c = 0; c < n; ++c) {
    CandidateReport cr;
    cr.label = candidates[c].label;
    for (std::size_t cell = 0; cell < nc; ++cell)
      cr.cells.push_back(cell_report(
          cell, [&](int k) -> const FoldScore& { return slot(c, cell, 1 + static_cast<std::size_t>(k)); },
          slot(c, cell, 0)));
    rep.candidates.push_back(std::move(cr));
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (c == setup.base) continue;
    CandidateReport& cr = rep.candidates[c];
    std::vector<std::vector<std::optional<double>>> diffs(nc, std::vector<std::optional<double>>(nf));
    std::vector<std::string> names;
    std::vector<PairedStats> stats;
    for (std::size_t cell = 0; cell < nc; ++cell) {
      fill_versus(cr.cells[cell], rep.candidates[setup.base].cells[cell], setup.bootstrap);
      for (int k : folds_of[cell])
        diffs[cell][static_cast<std::size_t>(k)] =
            slot(c, cell, 1 + static_cast<std::size_t>(k)).samota - slot(setup.base, cell, 1 + static_cast<std::size_t>(k)).samota;
      if (!folds_of[cell].empty()) {
        names.push_back(cell_name(setup.cells[cell]));
        stats.push_back(cr.cells[cell].samota_vs_base);
      }
    }
    cr.has_decision = true;
    cr.averaged = averaged_difference(diffs, setup.bootstrap);
    cr.decision = decide(cr.averaged, names, stats);
  }
  if (n < 2) return rep;

  // Phase 2: per cell and fold, the candidate best on the other folds; its held-out score, and
  // every fold's pick put together for one pooled evaluation.
  std::vector<std::vector<std::size_t>> pick(nc, std::vector<std::size_t>(nf, 0));
  for (std::size_t cell = 0; cell < nc; ++cell)
    for (std::size_t k = 0; k < nf; ++k)
      for (std::size_t c = 1; c < n; ++c)
        if (slot(c, cell, 1 + nf + k).samota > slot(pick[cell][k], cell, 1 + nf + k).samota) pick[cell][k] = c;
  std::vector<std::size_t> fold_of_sequence(setup.sequences.size(), 0);
  for (std::size_t k = 0; k < nf; ++k)
    for (std::size_t s : scorer.sequences_of(Side::Held, k)) fold_of_sequence[s] = k;
  std::vector<FoldScore> pooled(nc);
  parallel_for(nc, jobs, [&](std::size_t cell) {
    pooled[cell] = scorer.evaluate(scorer.sequences_of(Side::Pooled, 0), setup.cells[cell], first_of_class[cell] == cell,
                                   [&](std::size_t s) -> const std::vector<io::KittiObject>& {
                                     return candidates[pick[cell][fold_of_sequence[s]]].per_sequence[s];
                                   });
  });
  for (std::size_t cell = 0; cell < nc; ++cell)
    if (first_of_class[cell] != cell) {
      pooled[cell].hota = pooled[first_of_class[cell]].hota;
      pooled[cell].loca = pooled[first_of_class[cell]].loca;
    }
  for (std::size_t cell = 0; cell < nc; ++cell) {
    SelectedReport sr;
    sr.cell = cell_report(
        cell,
        [&](int k) -> const FoldScore& {
          return slot(pick[cell][static_cast<std::size_t>(k)], cell, 1 + static_cast<std::size_t>(k));
        },
        pooled[cell]);
    for (int k : folds_of[cell]) sr.picks.push_back(candidates[pick[cell][static_cast<std::size_t>(k)]].label);
    fill_versus(sr.cell, rep.candidates[setup.base].cells[cell], setup.bootstrap);
    rep.selected.push_back(std::move(sr));
  }
  return rep;
}

}  // namespace mot3d::eval
