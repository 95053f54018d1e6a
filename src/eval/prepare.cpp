#include "prepared.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace mot3d::eval::detail {

namespace {


// The reference keeps a line if any name of the family is a substring of its type.
std::vector<std::string> family(Category c) {
  switch (c) {
    case Category::Car: return {"car", "van", "dontcare"};
    case Category::Pedestrian: return {"pedestrian", "person_sitting", "dontcare"};
    case Category::Cyclist: return {"cyclist", "dontcare"};
    default: throw std::invalid_argument("evaluation category must be Car, Pedestrian or Cyclist");
  }
}

const char* neutral_type(Category c) {
  if (c == Category::Car) return "van";
  if (c == Category::Pedestrian) return "person_sitting";
  return nullptr;
}

bool in_family(const std::string& type_lower, const std::vector<std::string>& names) {
  for (const auto& n : names)
    if (type_lower.find(n) != std::string::npos) return true;
  return false;
}

// Share of the result's image box inside a DontCare box (no +1 pixel convention).
double overlap_of_a(const Box2D& a, const Box2D& b) {
  const double w = std::min(a.x2, b.x2) - std::max(a.x1, b.x1);
  const double h = std::min(a.y2, b.y2) - std::max(a.y1, b.y1);
  if (w <= 0. || h <= 0.) return 0.;
  return (w * h) / ((a.x2 - a.x1) * (a.y2 - a.y1));
}

// The region filter (EvalOptions::max_range_m, max_bearing_deg): outside it when farther
// horizontally, or farther to the side of the optical axis (or behind it).
bool outside_region(const io::CameraBox& b, const EvalOptions& opt) {
  if (opt.max_range_m > 0 && std::hypot(b.x, b.z) > opt.max_range_m) return true;
  return opt.max_bearing_deg > 0 && std::abs(std::atan2(b.x, b.z)) > opt.max_bearing_deg * kPi / 180;
}

}  // namespace

PreparedSequence prepare_sequence(const SequenceData& data, const EvalOptions& opt) {
  const auto names = family(opt.category);
  const char* neutral = neutral_type(opt.category);
  PreparedSequence seq;
  seq.name = data.name;
  seq.nominal_slots = std::max(0, data.last_frame - data.first_frame + 1);

  // Ground truth: class family boxes (ids -1 dropped) and DontCare regions per frame.
  long slots = seq.nominal_slots;
  for (const auto& o : data.gt) slots = std::max<long>(slots, o.frame + 1L);
  seq.frame_slots = slots;
  // Storage follows the frames that hold boxes (a lone line at frame 900000 costs one
  // entry, not 900000); empty slots are accounted for in run_pass.
  std::set<int> used;
  for (const auto& o : data.gt) {
    const std::string type = to_lower(o.type);
    if (in_family(type, names) && type != "dontcare" && o.track_id != -1) used.insert(o.frame);
  }
  for (const auto& o : data.results)
    if (o.frame < slots && o.track_id != -1 && in_family(to_lower(o.type), names)) used.insert(o.frame);
  std::unordered_map<int, std::size_t> index_of;
  seq.frames.resize(used.size());
  for (const int f : used) {
    seq.frames[index_of.size()].slot = f;
    index_of.emplace(f, index_of.size());
  }
  std::vector<std::vector<Box2D>> dontcare(used.size());
  std::unordered_map<int, int> trajectory_of;
  for (std::size_t i = 0; i < data.gt.size(); ++i) {
    const auto& o = data.gt[i];
    const std::string type = to_lower(o.type);
    if (!in_family(type, names)) continue;
    if (type == "dontcare") {
      const auto it = index_of.find(o.frame);
      if (it != index_of.end()) dontcare[it->second].push_back(o.image_box);
      continue;
    }
    if (o.track_id == -1) continue;
    GtBox g;
    g.object = static_cast<int>(i);
    g.track_id = o.track_id;
    auto [it, inserted] = trajectory_of.emplace(o.track_id, static_cast<int>(seq.trajectory_ids.size()));
    if (inserted) seq.trajectory_ids.push_back(o.track_id);
    g.trajectory = it->second;
    // The reference reads truncation with int(float(.)).
    const int truncation = static_cast<int>(o.truncated);
    g.ignored = truncation > opt.max_truncation || o.occluded > opt.max_occlusion ||
                (neutral && type == neutral) || outside_region(o.box, opt);
    g.box = prepare_box(o.box);
    seq.frames[index_of.at(o.frame)].gt.push_back(g);
    ++seq.gt_total;
  }

  // Results: DontCare lines are dropped (the reference harness removes them), id -1 too.
  std::unordered_map<int, int> track_of;
  std::set<std::pair<int, int>> seen;  // (frame, track id)
  for (std::size_t i = 0; i < data.results.size(); ++i) {
    const auto& o = data.results[i];
    const std::string type = to_lower(o.type);
    if (!in_family(type, names) || type == "dontcare") continue;
    if (o.track_id == -1) continue;
    if (o.track_id < -1)
      throw io::ParseError(data.results_source, 0,
                           "frame " + std::to_string(o.frame) + ": negative track id " +
                               std::to_string(o.track_id));
    if (!seen.emplace(o.frame, o.track_id).second)
      throw io::ParseError(data.results_source, 0,
                           "frame " + std::to_string(o.frame) + ": track id " +
                               std::to_string(o.track_id) +
                               " appears twice (track ids must be unique within a frame)");
    auto [it, inserted] = track_of.emplace(o.track_id, static_cast<int>(seq.tracks.size()));
    if (inserted) {
      Track t;
      t.id = o.track_id;
      seq.tracks.push_back(std::move(t));
    }
    // Score averaging covers every box of the track, evaluated frame or not.
    seq.tracks[static_cast<std::size_t>(it->second)].scores.push_back(o.score ? *o.score : -1.0);
    ++seq.tracker_total;
    if (o.frame >= slots) {
      ++seq.tracker_beyond;
      continue;
    }
    TrkBox t;
    t.object = static_cast<int>(i);
    t.track = it->second;
    t.track_id = o.track_id;
    const double height = std::fabs(o.image_box.y1 - o.image_box.y2);
    t.ignorable = (neutral && type == neutral) || height <= opt.min_height_px || outside_region(o.box, opt);
    if (!t.ignorable)
      for (const auto& d : dontcare[index_of.at(o.frame)])
        if (overlap_of_a(o.image_box, d) > 0.5) {
          t.ignorable = true;
          break;
        }
    t.box = prepare_box(o.box);
    seq.frames[index_of.at(o.frame)].trk.push_back(t);
  }

  // IoU once per pair; every pass reuses it with a subset of the result boxes.
  const double gate = 1 - opt.iou_threshold;
  for (auto& f : seq.frames) {
    for (std::size_t g = 0; g < f.gt.size(); ++g)
      for (std::size_t t = 0; t < f.trk.size(); ++t) {
        if (!may_overlap(f.gt[g].box, f.trk[t].box)) continue;
        const double iou = iou_3d(f.gt[g].box, f.trk[t].box);
        if (!(iou > 0)) continue;
        Pair p;
        p.g = static_cast<int>(g);
        p.t = static_cast<int>(t);
        p.iou = iou;
        p.cost = 1 - iou;
        p.gated = p.cost <= gate;
        f.pairs.push_back(p);
      }
  }
  return seq;
}

}  // namespace mot3d::eval::detail
