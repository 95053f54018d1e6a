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
  moved += o.moved;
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

// One-to-one matching of two box lists on 3D IoU >= threshold with the evaluator's rule
// (most pairs, then largest total IoU). Buffers are kept between frames.
class BoxMatcher {
 public:
  /// partner[i]: index into b of a[i]'s match, or -1; iou[i] its IoU.
  void match(const std::vector<const PreparedBox*>& a, const std::vector<const PreparedBox*>& b, double threshold) {
    const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
    pairs_.clear();  // sorted by (a, b) index, as match_pairs expects
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) {
        if (!may_overlap(*a[i], *b[j])) continue;
        const double v = iou_3d(*a[i], *b[j]);
        if (v >= threshold) pairs_.push_back({i, j, v, 1.0 - v, true});
      }
    candidates_.resize(pairs_.size());
    std::iota(candidates_.begin(), candidates_.end(), 0);
    pair_of_a_.assign(static_cast<std::size_t>(na), -1);
    detail::match_pairs(pairs_, candidates_, na, nb, /*max_cardinality=*/true,
                        [&](int p) { return pairs_[static_cast<std::size_t>(p)].iou; }, ws_, pair_of_a_);
    partner.assign(static_cast<std::size_t>(na), -1);
    iou.assign(static_cast<std::size_t>(na), 0.0);
    for (int i = 0; i < na; ++i)
      if (const int p = pair_of_a_[static_cast<std::size_t>(i)]; p >= 0) {
        partner[static_cast<std::size_t>(i)] = pairs_[static_cast<std::size_t>(p)].t;
        iou[static_cast<std::size_t>(i)] = pairs_[static_cast<std::size_t>(p)].iou;
      }
  }
  std::vector<int> partner;
  std::vector<double> iou;

 private:
  std::vector<detail::Pair> pairs_;
  std::vector<int> candidates_, pair_of_a_;
  detail::MatchWorkspace ws_;
};

struct SequenceOutcome {
  CompareCounts counts;
  std::vector<FrameDifference> differences;  ///< the first `keep` of them
};

SequenceOutcome compare_sequence(const std::string& name, Category c, const std::vector<Box>& a,
                                 const std::vector<Box>& b, const CompareOptions& opt) {
  SequenceOutcome out;
  CompareCounts& n = out.counts;
  n.boxes_a = static_cast<long>(a.size());
  n.boxes_b = static_cast<long>(b.size());
  std::unordered_map<int, int> partner_of_a, partner_of_b;
  BoxMatcher matcher;
  std::vector<const PreparedBox*> fa, fb, la, lb;
  std::vector<int> left_a, left_b;
  std::vector<char> b_matched;
  std::size_t ia = 0, ib = 0;
  while (ia < a.size() || ib < b.size()) {
    const int frame = std::min(ia < a.size() ? a[ia].frame : b[ib].frame, ib < b.size() ? b[ib].frame : a[ia].frame);
    const std::size_t a0 = ia, b0 = ib;
    fa.clear();
    fb.clear();
    for (; ia < a.size() && a[ia].frame == frame; ++ia) fa.push_back(&a[ia].box);
    for (; ib < b.size() && b[ib].frame == frame; ++ib) fb.push_back(&b[ib].box);
    matcher.match(fa, fb, opt.iou_threshold);

    FrameDifference d;
    d.sequence = name;
    d.category = c;
    d.frame = frame;
    b_matched.assign(fb.size(), 0);
    left_a.clear();
    for (std::size_t i = 0; i < fa.size(); ++i) {
      const int j = matcher.partner[i];
      if (j < 0) {
        d.only_a.push_back(a[a0 + i].id);
        left_a.push_back(static_cast<int>(i));
        continue;
      }
      b_matched[static_cast<std::size_t>(j)] = 1;
      ++n.matched;
      n.iou_sum += matcher.iou[i];
      const int ida = a[a0 + i].id, idb = b[b0 + static_cast<std::size_t>(j)].id;
      note_partner(partner_of_a, ida, idb, d.id_changes_b);
      note_partner(partner_of_b, idb, ida, d.id_changes_a);
    }
    left_b.clear();
    for (std::size_t j = 0; j < fb.size(); ++j)
      if (!b_matched[j]) {
        d.only_b.push_back(b[b0 + j].id);
        left_b.push_back(static_cast<int>(j));
      }
    // The leftovers that are the same object with another box.
    if (opt.moved_iou > 0 && !left_a.empty() && !left_b.empty()) {
      la.clear();
      lb.clear();
      for (int i : left_a) la.push_back(fa[static_cast<std::size_t>(i)]);
      for (int j : left_b) lb.push_back(fb[static_cast<std::size_t>(j)]);
      matcher.match(la, lb, opt.moved_iou);
      for (std::size_t i = 0; i < la.size(); ++i)
        if (const int j = matcher.partner[i]; j >= 0)
          d.moved.push_back({a[a0 + static_cast<std::size_t>(left_a[i])].id,
                             b[b0 + static_cast<std::size_t>(left_b[static_cast<std::size_t>(j)])].id, matcher.iou[i]});
    }
    ++n.frames;
    n.only_a += static_cast<long>(d.only_a.size());
    n.only_b += static_cast<long>(d.only_b.size());
    n.moved += static_cast<long>(d.moved.size());
    n.id_changes_a += static_cast<long>(d.id_changes_a.size());
    n.id_changes_b += static_cast<long>(d.id_changes_b.size());
    if (d.only_a.empty() && d.only_b.empty() && d.id_changes_a.empty() && d.id_changes_b.empty()) continue;
    ++n.differing_frames;
    if (out.differences.size() < opt.max_listed_frames) out.differences.push_back(std::move(d));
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
  if (!(opt.moved_iou >= 0 && opt.moved_iou <= 1))
    throw std::invalid_argument("compare: the moved-box IoU must lie in [0, 1] (0: off)");
  if (opt.categories.empty()) throw std::invalid_argument("compare: no class to compare");
  for (Category c : opt.categories)
    if (c == Category::Unknown) throw std::invalid_argument("compare: class must be Car, Pedestrian or Cyclist");
  ComparisonReport rep;
  rep.label_a = a.label;
  rep.label_b = b.label;
  rep.iou_threshold = opt.iou_threshold;
  rep.moved_iou = opt.moved_iou;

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
      auto outcome =
          compare_sequence(name, c, boxes_of(find_sequence(a, name), c), boxes_of(find_sequence(b, name), c), opt);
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
