// The frame-by-frame comparison of two result sets (see mot3d/eval/compare.hpp).
#include "mot3d/eval/compare.hpp"

#include "frame_matching.hpp"
#include "mot3d/eval/iou.hpp"
#include "mot3d/io/errors.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

namespace mot3d::eval {

CompareCounts& CompareCounts::operator+=(const CompareCounts& o) {
  frames += o.frames;
  differing_frames += o.differing_frames;
  boxes_a += o.boxes_a;
  boxes_b += o.boxes_b;
  matched += o.matched;
  only_a += o.only_a;
  only_b += o.only_b;
  id_changes_a += o.id_changes_a;
  id_changes_b += o.id_changes_b;
  iou_sum += o.iou_sum;
  return *this;
}

namespace {

struct Box {
  int frame = 0;
  int id = -1;
  PreparedBox box;
};

// The boxes of one class, sorted by frame (file order within a frame). Throws when a
// track id appears twice in one frame: identities would be ambiguous.
std::vector<Box> boxes_of(const ResultSequence* s, Category c) {
  std::vector<Box> out;
  if (!s) return out;
  for (const auto& o : s->objects)
    if (category_from_string(o.type) == c) out.push_back({o.frame, o.track_id, prepare_box(o.box)});
  std::stable_sort(out.begin(), out.end(), [](const Box& x, const Box& y) { return x.frame < y.frame; });
  for (std::size_t i = 1; i < out.size(); ++i)
    for (std::size_t j = i; j-- > 0 && out[j].frame == out[i].frame;)
      if (out[j].id == out[i].id)
        throw io::ParseError(s->source, 0,
                             std::string(to_string(c)) + " track id " + std::to_string(out[i].id) +
                                 " appears twice in frame " + std::to_string(out[i].frame));
  return out;
}

// Partner of each track at its last matched frame; records a change when it differs.
void note_partner(std::unordered_map<int, int>& last, int kept, int partner, std::vector<IdChange>& changes) {
  auto [it, inserted] = last.emplace(kept, partner);
  if (!inserted && it->second != partner) {
    changes.push_back({kept, it->second, partner});
    it->second = partner;
  }
}

struct SequenceOutcome {
  CompareCounts counts;
  std::vector<FrameDifference> differences;  ///< the first `keep` of them
};

SequenceOutcome compare_sequence(const std::string& name, Category c, const std::vector<Box>& a,
                                 const std::vector<Box>& b, double threshold, std::size_t keep) {
  SequenceOutcome out;
  CompareCounts& n = out.counts;
  n.boxes_a = static_cast<long>(a.size());
  n.boxes_b = static_cast<long>(b.size());
  std::unordered_map<int, int> partner_of_a, partner_of_b;
  std::vector<detail::Pair> pairs;
  std::vector<int> candidates, pair_of_a;
  std::vector<char> b_matched;
  detail::MatchWorkspace ws;
  std::size_t ia = 0, ib = 0;
  while (ia < a.size() || ib < b.size()) {
    const int frame = std::min(ia < a.size() ? a[ia].frame : b[ib].frame, ib < b.size() ? b[ib].frame : a[ia].frame);
    const std::size_t a0 = ia, b0 = ib;
    while (ia < a.size() && a[ia].frame == frame) ++ia;
    while (ib < b.size() && b[ib].frame == frame) ++ib;
    const int na = static_cast<int>(ia - a0), nb = static_cast<int>(ib - b0);
    // Gated pairs, sorted by (A, B) index as match_pairs expects.
    pairs.clear();
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) {
        const PreparedBox& pa = a[a0 + i].box;
        const PreparedBox& pb = b[b0 + j].box;
        if (!may_overlap(pa, pb)) continue;
        const double iou = iou_3d(pa, pb);
        if (iou >= threshold) pairs.push_back({i, j, iou, 1.0 - iou, true});
      }
    candidates.resize(pairs.size());
    std::iota(candidates.begin(), candidates.end(), 0);
    pair_of_a.assign(static_cast<std::size_t>(na), -1);
    detail::match_pairs(pairs, candidates, na, nb, /*max_cardinality=*/true,
                        [&](int p) { return pairs[static_cast<std::size_t>(p)].iou; }, ws, pair_of_a);

    FrameDifference d;
    d.sequence = name;
    d.category = c;
    d.frame = frame;
    b_matched.assign(static_cast<std::size_t>(nb), 0);
    for (int i = 0; i < na; ++i) {
      const int p = pair_of_a[static_cast<std::size_t>(i)];
      if (p < 0) {
        d.only_a.push_back(a[a0 + i].id);
        continue;
      }
      const detail::Pair& pr = pairs[static_cast<std::size_t>(p)];
      b_matched[static_cast<std::size_t>(pr.t)] = 1;
      ++n.matched;
      n.iou_sum += pr.iou;
      const int ida = a[a0 + i].id, idb = b[b0 + pr.t].id;
      note_partner(partner_of_a, ida, idb, d.id_changes_b);
      note_partner(partner_of_b, idb, ida, d.id_changes_a);
    }
    for (int j = 0; j < nb; ++j)
      if (!b_matched[static_cast<std::size_t>(j)]) d.only_b.push_back(b[b0 + j].id);
    ++n.frames;
    n.only_a += static_cast<long>(d.only_a.size());
    n.only_b += static_cast<long>(d.only_b.size());
    n.id_changes_a += static_cast<long>(d.id_changes_a.size());
    n.id_changes_b += static_cast<long>(d.id_changes_b.size());
    if (d.only_a.empty() && d.only_b.empty() && d.id_changes_a.empty() && d.id_changes_b.empty()) continue;
    ++n.differing_frames;
    if (out.differences.size() < keep) out.differences.push_back(std::move(d));
  }
  return out;
}

const ResultSequence* find_sequence(const ResultSet& s, const std::string& name) {
  for (const auto& q : s.sequences)
    if (q.name == name) return &q;
  return nullptr;
}

}  // namespace

ComparisonReport compare_results(const ResultSet& a, const ResultSet& b, const CompareOptions& opt) {
  if (!(opt.iou_threshold > 0 && opt.iou_threshold <= 1))
    throw std::invalid_argument("compare: the IoU threshold must lie in (0, 1]");
  if (opt.categories.empty()) throw std::invalid_argument("compare: no class to compare");
  for (Category c : opt.categories)
    if (c == Category::Unknown) throw std::invalid_argument("compare: class must be Car, Pedestrian or Cyclist");
  ComparisonReport rep;
  rep.label_a = a.label;
  rep.label_b = b.label;
  rep.iou_threshold = opt.iou_threshold;

  std::vector<std::string> names = opt.sequences;
  if (names.empty()) {
    for (const auto& s : a.sequences) names.push_back(s.name);
    for (const auto& s : b.sequences) names.push_back(s.name);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
  }
  for (const auto& name : names) {
    const bool in_a = find_sequence(a, name) != nullptr, in_b = find_sequence(b, name) != nullptr;
    if (!in_a && !in_b) throw std::invalid_argument("compare: sequence " + name + " is in neither result set");
    if (!in_a) rep.warnings.push_back("sequence " + name + " missing from A (" + a.label + "): compared as empty");
    if (!in_b) rep.warnings.push_back("sequence " + name + " missing from B (" + b.label + "): compared as empty");
  }

  for (Category c : opt.categories) {
    ClassComparison cls{c, {}};
    for (const auto& name : names) {
      auto outcome = compare_sequence(name, c, boxes_of(find_sequence(a, name), c), boxes_of(find_sequence(b, name), c),
                                      opt.iou_threshold, opt.max_listed_frames);
      cls.counts += outcome.counts;
      rep.sequences.push_back({name, c, outcome.counts});
      for (auto& d : outcome.differences) rep.differences.push_back(std::move(d));
    }
    rep.total += cls.counts;
    rep.classes.push_back(cls);
  }
  // The first differing frames over every class: by sequence, frame, then class.
  std::stable_sort(rep.differences.begin(), rep.differences.end(), [](const FrameDifference& x, const FrameDifference& y) {
    return std::tie(x.sequence, x.frame, x.category) < std::tie(y.sequence, y.frame, y.category);
  });
  if (rep.differences.size() > opt.max_listed_frames) rep.differences.resize(opt.max_listed_frames);
  return rep;
}

ComparisonReport compare_result_folders(const std::string& a, const std::string& b, const CompareOptions& opt) {
  return compare_results(read_result_set(a, opt.categories, opt.sequences),
                         read_result_set(b, opt.categories, opt.sequences), opt);
}

}  // namespace mot3d::eval
