// JSON and text renderings of an EvalReport.
#include "mot3d/eval.hpp"

#include "mot3d/io/atomic_file.hpp"

#include "mot3d/strings.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

namespace mot3d::eval {

namespace {

using nlohmann::json;

std::string class_name(Category c) { return to_lower(to_string(c)); }

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json clear_json(const ClearMot& m) {
  return json{{"threshold", num(m.threshold)}, {"recall_point", num(m.recall_point)},
              {"sMOTA", num(m.smota)}, {"MOTA", num(m.mota)}, {"MOTP", num(m.motp)},
              {"MODA", num(m.moda)}, {"MODP", num(m.modp)}, {"MOTAL", num(m.motal)},
              {"Recall", num(m.recall)}, {"Precision", num(m.precision)}, {"F1", num(m.f1)},
              {"FAR", num(m.far)}, {"MT", num(m.mt)}, {"PT", num(m.pt)}, {"ML", num(m.ml)},
              {"TP", m.tp}, {"FP", m.fp}, {"FN", m.fn}, {"IDS", m.ids}, {"FRAG", m.frag},
              {"ignored_TP", m.ignored_tp}, {"ignored_FN", m.ignored_fn},
              {"GT_counted", m.gt_counted}, {"GT_ignored", m.gt_ignored},
              {"TRK_total", m.tracker_boxes}, {"TRK_ignored", m.tracker_ignored},
              {"MT_count", m.mt_count}, {"PT_count", m.pt_count}, {"ML_count", m.ml_count},
              {"GT_trajectories", m.gt_trajectories},
              {"GT_trajectories_ignored", m.gt_trajectories_ignored}};
}

json hota_json(const Hota& h, bool per_alpha) {
  json j{{"HOTA", h.hota}, {"DetA", h.deta}, {"AssA", h.assa}, {"LocA", h.loca},
         {"DetRe", h.detre}, {"DetPr", h.detpr}, {"AssRe", h.assre}, {"AssPr", h.asspr},
         {"GT_dets", h.gt_dets}, {"TRK_dets", h.tracker_dets}};
  if (per_alpha) {
    j["alpha"] = h.alpha;
    j["HOTA_alpha"] = h.hota_a;
    j["DetA_alpha"] = h.deta_a;
    j["AssA_alpha"] = h.assa_a;
    j["LocA_alpha"] = h.loca_a;
    j["TP_alpha"] = h.tp_a;
    j["FN_alpha"] = h.fn_a;
    j["FP_alpha"] = h.fp_a;
  }
  return j;
}

json class_json(const ClassResult& c) {
  const ClearMot& b = c.best;
  json j{{"class", class_name(c.category)}, {"iou", c.iou_threshold},
         {"sAMOTA", c.samota}, {"AMOTA", c.amota}, {"AMOTP", c.amotp},
         {"MOTA", num(b.mota)}, {"MOTP", num(b.motp)}, {"IDS", b.ids}, {"FRAG", b.frag},
         {"FP", b.fp}, {"FN", b.fn}, {"TP", b.tp}, {"MT", b.mt}, {"ML", b.ml},
         {"Recall", b.recall}, {"Precision", b.precision}, {"F1", b.f1},
         {"GT", c.gt_total}, {"TRK", b.tracker_boxes},
         {"HOTA", c.hota.hota}, {"DetA", c.hota.deta}, {"AssA", c.hota.assa}, {"LocA", c.hota.loca}};
  j["details"] = json{{"MOTAL", num(b.motal)}, {"MODA", num(b.moda)}, {"MODP", num(b.modp)},
                      {"FAR", num(b.far)}, {"PT", b.pt}, {"ignored_TP", b.ignored_tp},
                      {"ignored_FN", b.ignored_fn}, {"GT_total", c.gt_total},
                      {"GT_ignored", b.gt_ignored}, {"GT_counted", b.gt_counted},
                      {"GT_trajectories", c.gt_trajectories}, {"TRK_total", b.tracker_boxes},
                      {"TRK_ignored", b.tracker_ignored}, {"TRK_loaded", c.tracker_total},
                      {"TRK_trajectories", c.tracker_trajectories},
                      {"n_recall_points", c.recall_points.size()},
                      {"best_mota_threshold", num(c.best_threshold)},
                      {"best_mota_recall_point", c.best_recall_point}};
  j["best"] = clear_json(b);
  j["hota"] = hota_json(c.hota, true);
  j["hota_at_best_threshold"] = hota_json(c.hota_at_best, true);
  json pts = json::array();
  for (const auto& p : c.recall_points) pts.push_back(clear_json(p));
  j["recall_points"] = pts;
  json seqs = json::array();
  for (const auto& s : c.sequences) {
    json sj = clear_json(s.clear);
    sj["sequence"] = s.name;
    sj["hota"] = hota_json(s.hota, false);
    sj["hota_at_best_threshold"] = hota_json(s.hota_at_best, false);
    seqs.push_back(sj);
  }
  j["per_sequence"] = seqs;
  return j;
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "   -inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string line(const std::string& title) {
  std::string t = " " + title + " ";
  const std::size_t w = 80;
  if (t.size() >= w) return t + "\n";
  const std::size_t left = (w - t.size()) / 2;
  return std::string(left, '=') + t + std::string(w - t.size() - left, '=') + "\n";
}

}  // namespace

std::string report_to_json(const EvalReport& r) {
  json j;
  j["iou"] = r.iou_threshold;
  j["sequences"] = r.sequences;
  j["warnings"] = r.warnings;
  json cls = json::array();
  for (const auto& c : r.classes) cls.push_back(class_json(c));
  j["classes"] = cls;
  if (r.overall) {
    const auto& o = *r.overall;
    j["overall"] = json{{"sAMOTA", o.samota}, {"AMOTA", o.amota}, {"AMOTP", o.amotp},
                        {"MOTA", num(o.mota)}, {"MOTP", o.motp}, {"HOTA", o.hota},
                        {"DetA", o.deta}, {"AssA", o.assa}, {"LocA", o.loca}, {"IDS", o.ids},
                        {"FRAG", o.frag}, {"FP", o.fp}, {"FN", o.fn}, {"TP", o.tp}};
  }
  return j.dump(1) + "\n";
}

void write_report_json(const std::string& path, const EvalReport& r) {
  io::write_file_atomic(path, report_to_json(r));
}

std::string format_markdown_rows(const EvalReport& r, const std::string& label, bool header) {
  std::string s;
  char buf[512];
  if (header) {
    s += "| setting | class | sAMOTA | AMOTA | AMOTP | MOTA | IDS | FRAG | FP | FN | HOTA |\n";
    s += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  }
  auto pct = [](double v) { return fmt("%.2f", 100 * v); };
  for (const auto& c : r.classes) {
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s | %s | %ld | %ld | %ld | %ld | %s |\n", label.c_str(),
                  to_string(c.category), pct(c.samota).c_str(), pct(c.amota).c_str(), pct(c.amotp).c_str(),
                  pct(c.best.mota).c_str(), c.best.ids, c.best.frag, c.best.fp, c.best.fn, pct(c.hota.hota).c_str());
    s += buf;
  }
  if (r.overall) {
    const auto& o = *r.overall;
    std::snprintf(buf, sizeof buf, "| %s | mean | %s | %s | %s | %s | %ld | %ld | %ld | %ld | %s |\n", label.c_str(),
                  pct(o.samota).c_str(), pct(o.amota).c_str(), pct(o.amotp).c_str(), pct(o.mota).c_str(), o.ids,
                  o.frag, o.fp, o.fn, pct(o.hota).c_str());
    s += buf;
  }
  return s;
}

std::string format_report(const EvalReport& r, bool per_sequence) {
  std::string s;
  char buf[256];
  for (const auto& c : r.classes) {
    std::snprintf(buf, sizeof buf, "%s, 3D IoU %.2f, %zu sequences", to_string(c.category), c.iou_threshold,
                  c.sequences.size());
    s += line(buf);
    s += " sAMOTA  AMOTA  AMOTP   HOTA   DetA   AssA   LocA   (HOTA at best threshold)\n";
    s += fmt("%.4f", c.samota) + " " + fmt("%.4f", c.amota) + " " + fmt("%.4f", c.amotp) + " " +
         fmt("%.4f", c.hota.hota) + " " + fmt("%.4f", c.hota.deta) + " " + fmt("%.4f", c.hota.assa) +
         " " + fmt("%.4f", c.hota.loca) + "   (" + fmt("%.4f", c.hota_at_best.hota) + ")\n";
    const ClearMot& b = c.best;
    std::snprintf(buf, sizeof buf, "best MOTA at confidence threshold %f, recall %f (%zu recall points)",
                  c.best_threshold, c.best_recall_point, c.recall_points.size());
    s += line(buf);
    s += " sMOTA   MOTA   MOTP    MT     ML     IDS  FRAG    F1   Prec  Recall  FAR     TP    FP    FN\n";
    std::snprintf(buf, sizeof buf, "%s %s %s %.4f %.4f %5ld %5ld %.4f %.4f %.4f %.4f %5ld %5ld %5ld\n",
                  fmt("%.4f", b.smota).c_str(), fmt("%.4f", b.mota).c_str(), fmt("%.4f", b.motp).c_str(),
                  b.mt, b.ml, b.ids, b.frag, b.f1, b.precision, b.recall, b.far, b.tp, b.fp, b.fn);
    s += buf;
    if (per_sequence && !c.sequences.empty()) {
      s += line("per sequence (best-MOTA threshold)");
      s += " seq      MOTA   MOTP   HOTA    IDS  FRAG     TP     FP     FN\n";
      for (const auto& q : c.sequences) {
        std::snprintf(buf, sizeof buf, " %-6s %s %s %.4f %6ld %5ld %6ld %6ld %6ld\n", q.name.c_str(),
                      fmt("%7.4f", q.clear.mota).c_str(), fmt("%.4f", q.clear.motp).c_str(), q.hota.hota,
                      q.clear.ids, q.clear.frag, q.clear.tp, q.clear.fp, q.clear.fn);
        s += buf;
      }
    }
    s += std::string(80, '=') + "\n";
  }
  if (r.overall) {
    const auto& o = *r.overall;
    s += line("overall (mean of the classes; counts summed)");
    s += " sAMOTA  AMOTA  AMOTP   MOTA   MOTP   HOTA   DetA   AssA   LocA    IDS  FRAG     FP     FN\n";
    std::snprintf(buf, sizeof buf, "%.4f %s %.4f %s %.4f %.4f %.4f %.4f %.4f %6ld %5ld %6ld %6ld\n",
                  o.samota, fmt("%.4f", o.amota).c_str(), o.amotp, fmt("%.4f", o.mota).c_str(), o.motp,
                  o.hota, o.deta, o.assa, o.loca, o.ids, o.frag, o.fp, o.fn);
    s += buf;
    s += std::string(80, '=') + "\n";
  }
  return s;
}

}  // namespace mot3d::eval
