// Classifies the evaluator's per-frame marks and blames identity errors on a stage of
// the association, following the rules of docs/debug.md ("Stage attribution").
#include "mot3d/debug/attribution.hpp"

#include "mot3d/eval/iou.hpp"

#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mot3d::debug {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// One evaluated sequence with lookups by track ID and by GT ID.
class Sequence {
 public:
  Sequence(const eval::SequenceData& data, const eval::SequenceResult& result, const TraceIndex& trace)
      : data_(data), frames_(result.frames), trace_(trace) {
    const std::size_t n = frames_.size();
    trk_.resize(n);
    obj_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
      const eval::FrameMatches& fm = frames_[s];
      for (std::size_t t = 0; t < fm.tracker.size(); ++t) {
        trk_[s][fm.tracker[t].track_id] = static_cast<int>(t);
        fp_runs_[fm.tracker[t].track_id].push_back({static_cast<int>(s), fm.tracker[t].false_positive});
      }
      for (std::size_t g = 0; g < fm.gt.size(); ++g)
        appearances_[fm.gt[g].track_id].push_back({static_cast<int>(s), static_cast<int>(g)});
      // The GT each result box overlaps most (any IoU > 0), matched or not.
      for (std::size_t t = 0; t < fm.tracker.size(); ++t) {
        const auto& tb = data_.results[static_cast<std::size_t>(fm.tracker[t].object)].box;
        int best = -1;
        double best_iou = 0;
        for (const auto& g : fm.gt) {
          const double v = eval::iou_3d(tb, data_.gt[static_cast<std::size_t>(g.object)].box);
          if (v > best_iou) best_iou = v, best = g.track_id;
        }
        obj_[s].push_back({best, best_iou});
      }
    }
  }

  int frame(int slot) const { return frames_[static_cast<std::size_t>(slot)].frame; }
  int slots() const { return static_cast<int>(frames_.size()); }
  const eval::FrameMatches& at(int slot) const { return frames_[static_cast<std::size_t>(slot)]; }
  /// Tracker index of a track's box in a slot, -1 if it reported none.
  int reported(std::int64_t id, int slot) const {
    const auto& m = trk_[static_cast<std::size_t>(slot)];
    auto it = m.find(static_cast<int>(id));
    return it == m.end() ? -1 : it->second;
  }
  /// GT ID a reported box overlaps most (-1: none) and that IoU.
  std::pair<int, double> object_of(int slot, int tracker) const {
    return obj_[static_cast<std::size_t>(slot)][static_cast<std::size_t>(tracker)];
  }
  int matched_id(int slot, int g) const {
    const eval::GtMatch& gm = at(slot).gt[static_cast<std::size_t>(g)];
    return gm.tracker < 0 ? -1 : at(slot).tracker[static_cast<std::size_t>(gm.tracker)].track_id;
  }
  const std::vector<std::pair<int, int>>& appearances(int gt_id) const { return appearances_.at(gt_id); }
  const std::vector<std::pair<int, bool>>& fp_run(int track_id) const { return fp_runs_.at(track_id); }
  const eval::SequenceData& data() const { return data_; }
  const TraceIndex& trace() const { return trace_; }

 private:
  const eval::SequenceData& data_;
  const std::vector<eval::FrameMatches>& frames_;
  const TraceIndex& trace_;
  std::vector<std::map<int, int>> trk_;
  std::vector<std::vector<std::pair<int, double>>> obj_;
  std::map<int, std::vector<std::pair<int, int>>> appearances_;  // GT ID -> (slot, gt index)
  std::map<int, std::vector<std::pair<int, bool>>> fp_runs_;     // track ID -> (slot, FP)
};

std::string object_name(int gt_id) { return gt_id < 0 ? "no GT object" : "GT " + std::to_string(gt_id); }

// What became of track `id` by frame `f`, for explanations.
std::string fate(const Sequence& s, std::int64_t id, int f) {
  const TrackEnd e = s.trace().end(id, f);
  const std::string t = "track " + std::to_string(id);
  switch (e.kind) {
    case TrackEnd::Terminated: return t + " was terminated at frame " + std::to_string(e.frame);
    case TrackEnd::Merged:
      return t + " was merged into " + std::to_string(e.into) + " at frame " + std::to_string(e.frame);
    case TrackEnd::Dropped: return t + " was dropped (max missed time) at frame " + std::to_string(e.frame);
    case TrackEnd::Alive: break;
  }
  if (const auto last = s.trace().last_associated(id, f))
    return t + " was alive, last associated at frame " + std::to_string(*last);
  return t + " was alive";
}

const char* stage_words(TraceEvent how) {
  switch (how) {
    case TraceEvent::LocalMatch: return "the local stage";
    case TraceEvent::Extend: return "a global extension";
    case TraceEvent::Merge: return "a global merge";
    case TraceEvent::Birth: return "a birth";
    default: return "no detection";
  }
}

// Latest reported box of `id` strictly before `frame`: (slot, GT overlapped) or slot -1.
std::pair<int, int> last_report_before(const Sequence& s, std::int64_t id, int slot) {
  for (int t = slot - 1; t >= 0; --t) {
    const int k = s.reported(id, t);
    if (k >= 0) return {t, s.object_of(t, k).first};
  }
  return {-1, -1};
}

struct Takeover {
  FailureStage stage = FailureStage::Unknown;
  int run_start = 0;        ///< first frame of the track's run on the GT
  int start_slot = 0;
  int decision_frame = -1;
  std::int64_t other = -1;  ///< merge partner, if a merge is blamed
  std::string explanation;
};

// How track `id` came onto GT `gt` in its run that includes slot `end - 1`: born on it,
// or moved over from another object (or from clutter) by a local match, an extension or
// a merge.
Takeover takeover(const Sequence& s, std::int64_t id, int gt, int end) {
  const TraceIndex& tr = s.trace();
  Takeover r;
  int start = end - 1, before = -1, before_obj = -1;
  const auto born = tr.birth(id);
  for (int t = end - 2; t >= 0; --t) {
    if (born && s.frame(t) < *born) break;
    const int k = s.reported(id, t);
    if (k < 0) continue;
    const int o = s.object_of(t, k).first;
    if (o == gt) {
      start = t;
    } else {
      before = t, before_obj = o;
      break;
    }
  }
  while (start < end - 1 && s.reported(id, start) < 0) ++start;
  const int fs = s.frame(start);
  r.run_start = fs;
  r.start_slot = start;
  const std::string I = std::to_string(id), G = std::to_string(gt);
  if (before < 0) {  // on this object since its first report
    r.stage = FailureStage::TerminationBirth;
    r.decision_frame = born ? static_cast<int>(*born) : fs;
    r.explanation = "track " + I + " was born" + (born ? " at frame " + std::to_string(*born) : std::string()) +
                    " on GT " + G;
    return r;
  }
  const auto bm = tr.merges_into(id, s.frame(before), fs);
  TraceEvent how = TraceEvent::Missed;
  if (const FrameState* st = tr.at(fs)) {
    auto it = st->after.find(id);
    if (it != st->after.end()) how = it->second.how;
  }
  r.decision_frame = bm.empty() ? fs : static_cast<int>(bm.back().first);
  if (!bm.empty()) r.other = bm.back().second;
  if (!bm.empty() || how == TraceEvent::Merge) r.stage = FailureStage::GlobalWrongMerge;
  else if (how == TraceEvent::LocalMatch) r.stage = FailureStage::LocalWrongMatch;
  else if (how == TraceEvent::Extend) r.stage = FailureStage::GlobalWrongExtend;
  r.explanation = "track " + I + " was on " + object_name(before_obj) + " at frame " +
                  std::to_string(s.frame(before)) + " and took GT " + G + "'s detection at frame " +
                  std::to_string(r.decision_frame) + " in " + stage_words(bm.empty() ? how : TraceEvent::Merge);
  return r;
}

void attribute(const Sequence& s, FailureEvent& e, int slot, int gt, std::int64_t prev, int prev_slot) {
  const std::int64_t cur = e.track_ids.back();
  const TraceIndex& tr = s.trace();
  const int f = s.frame(slot), fp = s.frame(prev_slot);
  const std::string P = std::to_string(prev), C = std::to_string(cur), G = std::to_string(gt);
  if (prev == cur) {  // a FRAG without identity change
    e.stage = FailureStage::Gap;
    int shown = 0;
    for (int t = prev_slot + 1; t < slot; ++t) shown += s.reported(cur, t) >= 0;
    e.explanation = "track " + C + " resumed GT " + G + " after frames " + std::to_string(fp + 1) + "-" +
                    std::to_string(f - 1) +
                    (shown == 0 ? " in which it had no associated detection (not reported)"
                                : " in which it was reported " + std::to_string(shown) +
                                      " times but not matched (IoU or score below threshold)");
    return;
  }
  if (tr.empty()) {
    e.stage = FailureStage::Unknown;
    e.explanation = "GT " + G + ": track " + P + " -> " + C + " (no trace)";
    return;
  }
  // 1. The current ID came from a merge since the previous match.
  const auto merges = tr.merges_into(cur, fp, f);
  if (!merges.empty()) {
    const auto [m, other] = merges.back();
    e.decision_frame = static_cast<int>(m);
    if (other != prev) e.track_ids.push_back(other);
    int mslot = slot;
    while (mslot > 0 && s.frame(mslot) > m) --mslot;
    const auto [t, obj] = last_report_before(s, cur, mslot);
    const std::string head = "frame " + std::to_string(m) + ": tracklet " + std::to_string(other) +
                             " was merged into " + C;
    if (t < 0) {
      e.stage = FailureStage::Unknown;
      e.explanation = head + ", whose earlier part was never reported";
    } else if (obj == gt) {
      e.stage = FailureStage::LateMerge;
      e.explanation = head + " (also GT " + G + " at frame " + std::to_string(s.frame(t)) +
                      "): a correct re-identification after " + P + " had been reported";
    } else {
      e.stage = FailureStage::GlobalWrongMerge;
      e.explanation = head + ", which was on " + object_name(obj) + " at frame " + std::to_string(s.frame(t)) +
                      ": two objects joined";
    }
    return;
  }
  // 2. How the current track came onto this GT; if it was there before the previous
  // track's run, the previous track intruded and its takeover is to blame.
  Takeover mine = takeover(s, cur, gt, slot + 1);
  const Takeover theirs = takeover(s, prev, gt, prev_slot + 1);
  if (theirs.run_start > mine.run_start && theirs.stage != FailureStage::TerminationBirth) {
    e.stage = theirs.stage;
    e.decision_frame = theirs.decision_frame;
    e.explanation = "track " + C + " (on GT " + G + " since frame " + std::to_string(mine.run_start) +
                    ") gets it back after an intrusion: " + theirs.explanation;
    return;
  }
  if (mine.stage == FailureStage::TerminationBirth) {
    const int pk = s.reported(prev, mine.start_slot);
    mine.explanation += pk >= 0 && s.object_of(mine.start_slot, pk).first == gt
                            ? "; track " + P + " was still on it (duplicate track)"
                            : "; " + fate(s, prev, mine.run_start);
  }
  e.stage = mine.stage;
  e.decision_frame = mine.decision_frame;
  e.explanation = mine.explanation;
  if (mine.other >= 0 && mine.other != prev) e.track_ids.push_back(mine.other);
}

void identity_errors(const Sequence& s, std::vector<FailureEvent>& out) {
  for (int slot = 0; slot < s.slots(); ++slot) {
    const auto& fm = s.at(slot);
    for (std::size_t g = 0; g < fm.gt.size(); ++g) {
      const eval::GtMatch& gm = fm.gt[g];
      if (!gm.id_switch && !gm.fragmentation) continue;
      FailureEvent e;
      e.sequence = s.data().name;
      e.frame = fm.frame;
      e.kind = gm.id_switch ? FailureKind::IdSwitch : FailureKind::Fragmentation;
      e.also_fragmentation = gm.id_switch && gm.fragmentation;
      e.gt_id = gm.track_id;
      const int cur = s.matched_id(slot, static_cast<int>(g));
      // The previous ID is the last one matched to this GT (the evaluator's last_id).
      const auto& app = s.appearances(gm.track_id);
      std::size_t k = 0;
      while (app[k].first != slot) ++k;
      int prev = -1, prev_slot = -1;
      for (std::size_t j = k; j-- > 0;) {
        const int m = s.matched_id(app[j].first, app[j].second);
        if (m >= 0) {
          prev = m, prev_slot = app[j].first;
          break;
        }
      }
      e.run = 0;
      for (std::size_t j = k; j < app.size() && s.matched_id(app[j].first, app[j].second) == cur; ++j) ++e.run;
      if (prev >= 0 && prev != cur) e.track_ids.push_back(prev);
      e.track_ids.push_back(cur);
      if (prev < 0) {
        e.stage = FailureStage::Unknown;
        e.explanation = "no earlier match of GT " + std::to_string(gm.track_id);
      } else {
        attribute(s, e, slot, gm.track_id, prev, prev_slot);
      }
      e.severity = severity_of(e.kind, e.run);
      out.push_back(std::move(e));
    }
  }
}

void false_positives(const Sequence& s, double iou, std::vector<FailureEvent>& out) {
  for (int slot = 0; slot < s.slots(); ++slot) {
    const auto& fm = s.at(slot);
    for (std::size_t t = 0; t < fm.tracker.size(); ++t) {
      const eval::TrackerMatch& tm = fm.tracker[t];
      if (!tm.false_positive) continue;
      FailureEvent e;
      e.sequence = s.data().name;
      e.frame = fm.frame;
      e.kind = FailureKind::FalsePositive;
      e.track_ids = {tm.track_id};
      const auto& runs = s.fp_run(tm.track_id);
      std::size_t k = 0;
      while (runs[k].first != slot) ++k;
      std::size_t a = k, b = k;
      while (a > 0 && runs[a - 1].second && runs[a - 1].first == runs[a].first - 1) --a;
      while (b + 1 < runs.size() && runs[b + 1].second && runs[b + 1].first == runs[b].first + 1) ++b;
      e.run = static_cast<int>(b - a + 1);
      const auto [obj, v] = s.object_of(slot, static_cast<int>(t));
      const std::string T = "track " + std::to_string(tm.track_id);
      if (obj < 0) {
        e.explanation = T + " overlaps no GT object (clutter or unlabelled object)";
      } else {
        std::string by;
        for (const auto& g : fm.gt)
          if (g.track_id == obj && g.tracker >= 0)
            by = std::to_string(fm.tracker[static_cast<std::size_t>(g.tracker)].track_id);
        e.explanation = by.empty() ? T + " has IoU " + fmt("%.2f", v) + " < " + fmt("%.2f", iou) + " with GT " +
                                         std::to_string(obj)
                                   : T + " duplicates track " + by + " on GT " + std::to_string(obj) + " (IoU " +
                                         fmt("%.2f", v) + ")";
      }
      if (const FrameState* st = s.trace().at(fm.frame)) {
        auto it = st->after.find(tm.track_id);
        if (it != st->after.end()) e.explanation += std::string("; detection from ") + stage_words(it->second.how);
      }
      if (const auto born = s.trace().birth(tm.track_id)) e.explanation += "; born at frame " + std::to_string(*born);
      e.severity = severity_of(e.kind, e.run);
      out.push_back(std::move(e));
    }
  }
}

void misses(const Sequence& s, double iou, std::vector<FailureEvent>& out) {
  for (int slot = 0; slot < s.slots(); ++slot) {
    const auto& fm = s.at(slot);
    for (std::size_t g = 0; g < fm.gt.size(); ++g) {
      const eval::GtMatch& gm = fm.gt[g];
      if (gm.tracker >= 0 || gm.ignored) continue;
      FailureEvent e;
      e.sequence = s.data().name;
      e.frame = fm.frame;
      e.kind = FailureKind::Miss;
      e.gt_id = gm.track_id;
      const auto& app = s.appearances(gm.track_id);
      std::size_t k = 0;
      while (app[k].first != slot) ++k;
      auto missed = [&](std::size_t j) {
        const auto& x = s.at(app[j].first).gt[static_cast<std::size_t>(app[j].second)];
        return x.tracker < 0 && !x.ignored;
      };
      std::size_t a = k, b = k;
      while (a > 0 && missed(a - 1)) --a;
      while (b + 1 < app.size() && missed(b + 1)) ++b;
      e.run = static_cast<int>(b - a + 1);
      // The result box overlapping this GT most.
      const auto& gb = s.data().gt[static_cast<std::size_t>(gm.object)].box;
      int best = -1;
      double best_iou = 0;
      for (std::size_t t = 0; t < fm.tracker.size(); ++t) {
        const double v = eval::iou_3d(gb, s.data().results[static_cast<std::size_t>(fm.tracker[t].object)].box);
        if (v > best_iou) best_iou = v, best = static_cast<int>(t);
      }
      const std::string G = "GT " + std::to_string(gm.track_id);
      if (best >= 0) {
        const eval::TrackerMatch& tm = fm.tracker[static_cast<std::size_t>(best)];
        e.track_ids = {tm.track_id};
        const std::string T = "track " + std::to_string(tm.track_id);
        if (best_iou >= iou && tm.below_threshold)
          e.explanation = T + " covers " + G + " but is below the score threshold (track score " +
                          fmt("%.3f", tm.score) + ")";
        else if (tm.gt >= 0)
          e.explanation = T + " (IoU " + fmt("%.2f", best_iou) + ") is matched to GT " +
                          std::to_string(fm.gt[static_cast<std::size_t>(tm.gt)].track_id) + " instead";
        else
          e.explanation = T + " is the nearest box, IoU " + fmt("%.2f", best_iou) + " < " + fmt("%.2f", iou);
      } else {
        int next_id = -1;
        if (k + 1 < app.size()) next_id = s.matched_id(app[k + 1].first, app[k + 1].second);
        const auto born = next_id >= 0 ? s.trace().birth(next_id) : std::nullopt;
        int prev = -1;
        for (std::size_t j = k; j-- > 0 && prev < 0;) prev = s.matched_id(app[j].first, app[j].second);
        if (born && *born == fm.frame) {
          e.track_ids = {next_id};
          e.explanation = "track " + std::to_string(next_id) + " was born here (newborn tracks are not reported)";
        } else if (prev >= 0 && !s.trace().empty()) {
          e.track_ids = {prev};
          const TrackEnd end = s.trace().end(prev, fm.frame);
          e.explanation = fate(s, prev, fm.frame) + (end.kind == TrackEnd::Alive ? " (not associated: not reported)" : "");
        } else {
          e.explanation = "no track on " + G;
        }
      }
      e.severity = severity_of(e.kind, e.run);
      out.push_back(std::move(e));
    }
  }
}

}  // namespace

std::vector<FailureEvent> analyse_sequence(const eval::SequenceData& data, const eval::SequenceResult& result,
                                           const TraceIndex& trace, double iou_threshold) {
  if (result.frames.empty())
    throw std::invalid_argument("analyse_sequence: sequence " + data.name +
                                " has no per-frame matches (evaluate with record_matches)");
  const Sequence s(data, result, trace);
  std::vector<FailureEvent> out;
  identity_errors(s, out);
  false_positives(s, iou_threshold, out);
  misses(s, iou_threshold, out);
  return out;
}

}  // namespace mot3d::debug
