// Text and JSON forms of a ComparisonReport.
#include "mot3d/eval/compare.hpp"

#include "mot3d/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace mot3d::eval {

namespace {

std::string row(const std::string& cls, const std::string& seq, const CompareCounts& n) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-10s %-8s %7ld %7ld %8ld %8ld %8ld %7ld %7ld %6ld %6.1f %6.1f %6ld %6ld %6.3f\n",
                cls.c_str(), seq.c_str(), n.frames, n.differing_frames, n.boxes_a, n.boxes_b, n.matched, n.only_a,
                n.only_b, n.moved, 100 * n.matched_fraction_a(), 100 * n.matched_fraction_b(), n.id_changes_a,
                n.id_changes_b, n.mean_iou());
  return buf;
}

std::string ids(const std::vector<int>& v) {
  std::string s;
  for (int id : v) s += (s.empty() ? "" : " ") + std::to_string(id);
  return s;
}

std::string changes(const std::vector<IdChange>& v, const char* kept_side, const char* changing_side) {
  std::string s;
  for (const auto& c : v)
    s += std::string(s.empty() ? "" : ", ") + kept_side + " " + std::to_string(c.kept) + " kept, " + changing_side + " " +
         std::to_string(c.from) + " -> " + std::to_string(c.to);
  return s;
}

// IoU with 3 decimals: 2 would print 0.8996 (below a 0.9 threshold) as 0.90.
std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string moved(const std::vector<MovedBox>& v) {
  std::string s;
  for (const auto& m : v)
    s += (s.empty() ? "A " : ", A ") + std::to_string(m.a) + " ~ B " + std::to_string(m.b) + " (IoU " + fixed(m.iou) + ")";
  return s;
}

nlohmann::json counts_json(const CompareCounts& n) {
  return {{"frames", n.frames},
          {"differing_frames", n.differing_frames},
          {"boxes_a", n.boxes_a},
          {"boxes_b", n.boxes_b},
          {"matched", n.matched},
          {"only_a", n.only_a},
          {"only_b", n.only_b},
          {"moved", n.moved},
          {"id_changes_a", n.id_changes_a},
          {"id_changes_b", n.id_changes_b},
          {"matched_fraction_a", n.matched_fraction_a()},
          {"matched_fraction_b", n.matched_fraction_b()},
          {"mean_iou", n.mean_iou()}};
}

nlohmann::json changes_json(const std::vector<IdChange>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : v) out.push_back({{"kept", c.kept}, {"from", c.from}, {"to", c.to}});
  return out;
}

nlohmann::json moved_json(const std::vector<MovedBox>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& m : v) out.push_back({{"a", m.a}, {"b", m.b}, {"iou", m.iou}});
  return out;
}

}  // namespace

std::string format_comparison(const ComparisonReport& r, bool per_sequence) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "A: %s\nB: %s\nmatch: 3D IoU >= %.3g, one-to-one per frame and class\n\n",
                r.label_a.c_str(), r.label_b.c_str(), r.iou_threshold);
  std::string s = buf;
  s += "class      sequence  frames  differ  A boxes  B boxes  matched  only A  only B  moved  A% mt  B% mt    idA    idB"
       "    IoU\n";
  for (const auto& c : r.classes) {
    if (per_sequence)
      for (const auto& q : r.sequences)
        if (q.category == c.category) s += row(to_string(c.category), q.sequence, q.counts);
    s += row(to_string(c.category), "all", c.counts);
  }
  if (r.classes.size() > 1) s += row("total", "all", r.total);
  s += "(moved: only-A/only-B pairs on one object, IoU >= " + fixed(r.moved_iou) +
       "; A% mt, B% mt: share of A's and B's boxes matched;\n idA: B keeps an id where A changes; idB: the reverse)\n";
  if (!r.differences.empty()) {
    s += "\nfirst differing frames (sequence class frame: what differs):\n";
    for (const auto& d : r.differences) {
      std::snprintf(buf, sizeof buf, "  %s %-10s %6d:", d.sequence.c_str(), to_string(d.category), d.frame);
      s += buf;
      std::string what;
      auto add = [&](const std::string& part) { what += (what.empty() ? " " : "; ") + part; };
      if (!d.only_a.empty()) add("only in A: " + ids(d.only_a));
      if (!d.only_b.empty()) add("only in B: " + ids(d.only_b));
      if (!d.moved.empty()) add("moved: " + moved(d.moved));
      if (!d.id_changes_a.empty()) add("A changes id: " + changes(d.id_changes_a, "B", "A"));
      if (!d.id_changes_b.empty()) add("B changes id: " + changes(d.id_changes_b, "A", "B"));
      s += what + "\n";
    }
  } else if (r.total.identical()) {
    s += "\nno differences\n";
  }
  for (const auto& w : r.warnings) s += "warning: " + w + "\n";
  return s;
}

std::string comparison_to_json(const ComparisonReport& r) {
  nlohmann::json j;
  j["a"] = r.label_a;
  j["b"] = r.label_b;
  j["iou_threshold"] = r.iou_threshold;
  j["moved_iou"] = r.moved_iou;
  j["total"] = counts_json(r.total);
  j["classes"] = nlohmann::json::array();
  for (const auto& c : r.classes) {
    auto o = counts_json(c.counts);
    o["class"] = to_string(c.category);
    j["classes"].push_back(o);
  }
  j["sequences"] = nlohmann::json::array();
  for (const auto& q : r.sequences) {
    auto o = counts_json(q.counts);
    o["sequence"] = q.sequence;
    o["class"] = to_string(q.category);
    j["sequences"].push_back(o);
  }
  j["differences"] = nlohmann::json::array();
  for (const auto& d : r.differences)
    j["differences"].push_back({{"sequence", d.sequence},
                                {"class", to_string(d.category)},
                                {"frame", d.frame},
                                {"only_a", d.only_a},
                                {"only_b", d.only_b},
                                {"moved", moved_json(d.moved)},
                                {"id_changes_a", changes_json(d.id_changes_a)},
                                {"id_changes_b", changes_json(d.id_changes_b)}});
  j["warnings"] = r.warnings;
  return j.dump(2) + "\n";
}

void write_comparison_json(const std::string& path, const ComparisonReport& r) {
  io::write_file_atomic(path, comparison_to_json(r));
}

}  // namespace mot3d::eval
