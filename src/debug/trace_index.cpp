// Replays the decisions of each traced frame (tracker.cpp's order: local matches,
// extensions, merges, terminations, misses, births) on the tracklets it started with.
#include "mot3d/debug/trace_index.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace mot3d::debug {

TraceIndex::TraceIndex(const std::vector<FrameTrace>& frames) {
  const FrameTrace* prev = nullptr;
  for (const FrameTrace& t : frames) {
    if (prev && t.frame <= prev->frame)
      throw std::invalid_argument("trace frames are not increasing: frame " + std::to_string(t.frame) +
                                  " after " + std::to_string(prev->frame));
    prev = &t;
    FrameState s;
    s.frame = t.frame;
    for (const TraceTracklet& k : t.tracklets) {
      s.before[k.id] = k.high;
      TrackAfter a;
      a.category = k.category;
      s.after[k.id] = a;
    }
    for (const TraceDecision& d : t.decisions) {
      switch (d.event) {
        case TraceEvent::LocalMatch:
        case TraceEvent::Extend: {
          TrackAfter& a = s.after[d.track_id];
          a.category = d.category;
          a.detection = d.detection;
          a.how = d.event;
          break;
        }
        case TraceEvent::Merge: {
          s.after.erase(d.other_id);
          TrackAfter& a = s.after[d.track_id];
          a.category = d.category;
          a.detection = d.detection;
          a.how = TraceEvent::Merge;
          a.merged_with = d.other_id;
          s.merges.emplace_back(d.track_id, d.other_id);
          end_[d.other_id] = {TrackEnd::Merged, t.frame, d.track_id};
          break;
        }
        case TraceEvent::Terminate:
          s.after.erase(d.track_id);
          s.terminated.push_back(d.track_id);
          end_[d.track_id] = {TrackEnd::Terminated, t.frame, -1};
          break;
        case TraceEvent::Missed: s.after[d.track_id].how = TraceEvent::Missed; break;
        case TraceEvent::Birth: {
          TrackAfter& a = s.after[d.track_id];
          a.category = d.category;
          a.detection = d.detection;
          a.how = TraceEvent::Birth;
          s.born.push_back(d.track_id);
          birth_[d.track_id] = t.frame;
          break;
        }
      }
    }
    frames_.emplace(t.frame, std::move(s));
  }
  // Tracklets alive after frame f but not entering frame f+1 were dropped by the cap.
  for (auto it = frames_.begin(); it != frames_.end(); ++it) {
    auto next = std::next(it);
    if (next == frames_.end() || next->first != it->first + 1) continue;
    FrameState& s = it->second;
    for (auto a = s.after.begin(); a != s.after.end();) {
      if (!next->second.before.count(a->first)) {
        s.dropped.push_back(a->first);
        end_[a->first] = {TrackEnd::Dropped, s.frame, -1};
        a = s.after.erase(a);
      } else {
        ++a;
      }
    }
  }
}

const FrameState* TraceIndex::at(std::int64_t frame) const {
  auto it = frames_.find(frame);
  return it == frames_.end() ? nullptr : &it->second;
}

std::optional<std::int64_t> TraceIndex::birth(std::int64_t id) const {
  auto it = birth_.find(id);
  if (it == birth_.end()) return std::nullopt;
  return it->second;
}

TrackEnd TraceIndex::end(std::int64_t id, std::int64_t frame) const {
  auto it = end_.find(id);
  if (it == end_.end() || it->second.frame > frame) return {};
  return it->second;
}

std::optional<std::int64_t> TraceIndex::last_associated(std::int64_t id, std::int64_t frame) const {
  for (auto it = frames_.upper_bound(frame); it != frames_.begin();) {
    --it;
    auto a = it->second.after.find(id);
    if (a != it->second.after.end() && a->second.detection >= 0) return it->first;
    if (auto b = birth(id); b && *b > it->first) break;
  }
  return std::nullopt;
}

std::vector<std::pair<std::int64_t, std::int64_t>> TraceIndex::merges_into(std::int64_t id, std::int64_t from,
                                                                           std::int64_t to) const {
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  for (auto it = frames_.upper_bound(from); it != frames_.end() && it->first <= to; ++it)
    for (const auto& [survivor, gone] : it->second.merges)
      if (survivor == id) out.emplace_back(it->first, gone);
  return out;
}

std::vector<ReportedTrack> reported_from_trace(const TraceIndex& trace, const OutputPolicy& policy) {
  if (policy.only_high)
    throw std::invalid_argument("reported_from_trace: only_high cannot be decided from the trace "
                                "(it keeps confidences before association only)");
  std::vector<ReportedTrack> out;
  for (const auto& [frame, s] : trace.frames())
    for (const auto& [id, a] : s.after) {
      if (policy.only_associated && a.detection < 0) continue;
      if (policy.skip_newborn && a.how == TraceEvent::Birth) continue;
      out.push_back({frame, id, a.category, a.detection});
    }
  return out;
}

std::string TraceCheck::summary(const std::string& sequence) const {
  std::ostringstream os;
  os << "sequence " << sequence << ": " << compared << " result boxes, " << missing_in_trace.size()
     << " not reproduced by the trace, " << missing_in_results.size() << " in the trace but not in the results";
  auto first = [&](const std::vector<std::pair<int, int>>& v, const char* what) {
    if (!v.empty()) os << "; first " << what << ": frame " << v.front().first << " id " << v.front().second;
  };
  first(missing_in_trace, "not reproduced");
  first(missing_in_results, "missing result");
  return os.str();
}

TraceCheck check_results_against_trace(const TraceIndex& trace, const std::vector<io::KittiObject>& results,
                                       Category category, const OutputPolicy& policy) {
  auto wanted = [&](Category c) { return category == Category::Unknown || c == category; };
  std::set<std::pair<int, int>> from_trace, from_results;
  for (const ReportedTrack& r : reported_from_trace(trace, policy))
    if (wanted(r.category)) from_trace.emplace(static_cast<int>(r.frame), static_cast<int>(r.id));
  TraceCheck c;
  for (const io::KittiObject& o : results) {
    const Category oc = category_from_string(o.type);
    if (oc == Category::Unknown || !wanted(oc)) continue;
    from_results.emplace(o.frame, o.track_id);
    ++c.compared;
  }
  std::set_difference(from_trace.begin(), from_trace.end(), from_results.begin(), from_results.end(),
                      std::back_inserter(c.missing_in_results));
  std::set_difference(from_results.begin(), from_results.end(), from_trace.begin(), from_trace.end(),
                      std::back_inserter(c.missing_in_trace));
  return c;
}

}  // namespace mot3d::debug
