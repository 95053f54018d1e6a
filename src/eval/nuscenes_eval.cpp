// Per-class thresholds, AMOTA/AMOTP and the summary of the nuScenes tracking evaluation
// (devkit TrackingEvaluation.accumulate / compute_thresholds, TrackingEval.evaluate).
#include "mot3d/eval/nuscenes.hpp"

#include "nuscenes_clear.hpp"
#include "nuscenes_numpy.hpp"
#include "nuscenes_tracks.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace mot3d::eval::nuscenes {

namespace {

using detail::PassMetrics;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// tracking_nips_2019 metric_worst; -1 entries are resolved per class.
const std::map<std::string, double>& metric_worst() {
  static const std::map<std::string, double> w{
      {"amota", 0},  {"amotp", 2}, {"recall", 0}, {"motar", 0}, {"mota", 0}, {"motp", 2},  {"mt", 0},
      {"ml", -1},    {"faf", 500}, {"gt", -1},    {"tp", 0},    {"fp", -1},  {"fn", -1},   {"ids", -1},
      {"frag", -1},  {"tid", 20},  {"lgd", 20}};
  return w;
}

// MOT_METRIC_MAP values, in the devkit's order.
const std::vector<std::string>& mot_metrics() {
  static const std::vector<std::string> m{"gt", "tp", "motar", "mota", "motp", "faf", "mt", "ml", "fp",
                                          "fn", "ids", "frag", "recall", "tid", "lgd"};
  return m;
}

double pass_value(const PassMetrics& p, const std::string& name) {
  if (name == "gt") return p.gt;
  if (name == "tp") return p.tp;
  if (name == "motar") return p.motar;
  if (name == "mota") return p.mota;
  if (name == "motp") return p.motp;
  if (name == "faf") return p.faf;
  if (name == "mt") return p.mt;
  if (name == "ml") return p.ml;
  if (name == "fp") return p.fp;
  if (name == "fn") return p.fn;
  if (name == "ids") return p.ids;
  if (name == "frag") return p.frag;
  if (name == "recall") return p.recall;
  if (name == "tid") return p.tid;
  return p.lgd;
}

double& field(TrackingMetrics& m, const std::string& name) {
  static const auto& names = metric_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return (&m.amota)[i];
  throw std::logic_error("unknown metric " + name);
}

TrackingMetrics all_nan() {
  TrackingMetrics m;
  for (std::size_t i = 0; i < metric_names().size(); ++i) (&m.amota)[i] = kNaN;
  return m;
}

// One class: thresholds, the passes, the 40-entry details and the summary values.
void evaluate_class(const detail::Tracks& tracks, int cls, const TrackingEvalConfig& cfg, TrackingMetrics& out,
                    ClassDetails& details) {
  const int n = cfg.num_thresholds;
  out = all_nan();
  details = ClassDetails{};
  long gt_box_count = 0;
  std::set<int> gt_tracks;
  for (const auto& st : tracks.scenes)
    for (const auto& fr : st.gt)
      for (const auto& b : fr)
        if (b.cls == cls) {
          ++gt_box_count;
          gt_tracks.insert(st.gt_instance[static_cast<std::size_t>(b.id)]);
        }
  if (gt_box_count == 0) {
    details.confidence.assign(static_cast<std::size_t>(n), kNaN);
    details.recall_hypo.assign(static_cast<std::size_t>(n), kNaN);
    for (const auto& name : mot_metrics()) details.values[name].assign(static_cast<std::size_t>(n), kNaN);
    return;  // every metric NaN
  }
  const detail::ClassScenes frames = detail::class_frames(tracks, cls, cfg.dist_th_tp);

  // compute_thresholds
  std::vector<double> scores;
  detail::accumulate(frames, kNaN, &scores);
  std::vector<double> thresholds(static_cast<std::size_t>(n), kNaN), recalls(static_cast<std::size_t>(n), kNaN);
  if (!scores.empty()) {
    std::sort(scores.begin(), scores.end(), std::greater<double>());
    std::vector<double> rec(scores.size());
    for (std::size_t k = 0; k < scores.size(); ++k) rec[k] = static_cast<double>(k + 1) / static_cast<double>(gt_box_count);
    const double max_recall = rec.back();
    const std::vector<double> rec_interp = detail::np_linspace_rounded(cfg.min_recall, 1.0, n, 12);
    for (int i = 0; i < n; ++i) {
      const std::size_t r = static_cast<std::size_t>(n - 1 - i);  // reversed: R = 1.0 first
      recalls[static_cast<std::size_t>(i)] = rec_interp[r];
      thresholds[static_cast<std::size_t>(i)] =
          rec_interp[r] > max_recall ? kNaN : detail::np_interp(rec_interp[r], rec, scores, 0.0);
    }
  }
  details.confidence = thresholds;
  details.recall_hypo = recalls;

  // One pass per distinct threshold, repeated for duplicates, NaN for unreached recalls.
  std::vector<PassMetrics> passes;
  std::vector<int> pass_of(static_cast<std::size_t>(n), -1);
  for (int t = 0; t < n; ++t) {
    const double thr = thresholds[static_cast<std::size_t>(t)];
    if (std::isnan(thr)) continue;
    for (int u = 0; u < t; ++u)
      if (thresholds[static_cast<std::size_t>(u)] == thr) pass_of[static_cast<std::size_t>(t)] = pass_of[static_cast<std::size_t>(u)];
    if (pass_of[static_cast<std::size_t>(t)] >= 0) continue;
    pass_of[static_cast<std::size_t>(t)] = static_cast<int>(passes.size());
    passes.push_back(detail::accumulate(frames, thr, nullptr));
  }
  for (const auto& name : mot_metrics()) {
    std::vector<double>& v = details.values[name];
    v.assign(static_cast<std::size_t>(n), kNaN);
    if (passes.empty()) {
      double worst = metric_worst().at(name);
      if (worst == -1) {
        if (name == "ml") worst = static_cast<double>(gt_tracks.size());
        else if (name == "gt" || name == "fn") worst = static_cast<double>(gt_box_count);
        else worst = kNaN;  // fp, ids, frag
      }
      v.assign(static_cast<std::size_t>(n), worst);
      continue;
    }
    // Thresholds ascend along t, so pass order = np.unique order.
    for (int t = 0; t < n; ++t)
      if (pass_of[static_cast<std::size_t>(t)] >= 0)
        v[static_cast<std::size_t>(t)] = pass_value(passes[static_cast<std::size_t>(pass_of[static_cast<std::size_t>(t)])], name);
  }

  // TrackingEval.evaluate: traditional metrics at the first maximum of MOTA.
  const std::vector<double>& mota = details.values["mota"];
  int best = -1;
  for (int t = 0; t < n; ++t)
    if (!std::isnan(mota[static_cast<std::size_t>(t)]) && (best < 0 || mota[static_cast<std::size_t>(t)] > mota[static_cast<std::size_t>(best)]))
      best = t;
  if (best >= 0)
    for (const auto& name : mot_metrics()) field(out, name) = details.values[name][static_cast<std::size_t>(best)];
  for (const auto& [avg, src] : std::vector<std::pair<std::string, std::string>>{{"amota", "motar"}, {"amotp", "motp"}}) {
    std::vector<double> v = details.values[src];
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
      field(out, avg) = kNaN;
      continue;
    }
    for (double& x : v)
      if (std::isnan(x)) x = metric_worst().at(avg);
    field(out, avg) = detail::np_mean(v);
  }
}

void put(nlohmann::json& j, const std::string& key, double v) {
  if (std::isnan(v)) j[key] = nullptr;
  else j[key] = v;
}

}  // namespace

const std::array<const char*, 17>& metric_names() {
  static const std::array<const char*, 17> n{"amota", "amotp", "recall", "motar", "gt", "mota", "motp", "mt", "ml",
                                             "faf",   "tp",    "fp",     "fn",    "ids", "frag", "tid", "lgd"};
  return n;
}

double metric(const TrackingMetrics& m, std::size_t i) { return (&m.amota)[i]; }

TrackingEvalResult evaluate_tracking(const io::nuscenes::Database& db, const io::nuscenes::Submission& submission,
                                     const std::vector<int>& scenes, const TrackingEvalConfig& cfg,
                                     bool strict_sample_set) {
  const auto t0 = std::chrono::steady_clock::now();
  if (submission.kind != io::nuscenes::SubmissionKind::Tracking)
    throw std::invalid_argument("a detection submission cannot be evaluated as tracking");
  TrackingEvalResult r;
  const detail::Tracks tracks = detail::build_tracks(db, submission, scenes, cfg, strict_sample_set);
  r.gt_counts = tracks.gt_counts;
  r.pred_counts = tracks.pred_counts;
  for (const auto& st : tracks.scenes) r.scenes.push_back(st.name);
  r.classes = io::nuscenes::tracking_classes();
  r.per_class.resize(r.classes.size());
  r.details.resize(r.classes.size());
  for (std::size_t c = 0; c < r.classes.size(); ++c)
    evaluate_class(tracks, static_cast<int>(c), cfg, r.per_class[c], r.details[c]);
  // Overall: NaN-ignoring sums of the counts, NaN-ignoring means of the rest.
  for (std::size_t i = 0; i < metric_names().size(); ++i) {
    const std::string name = metric_names()[i];
    const bool sum = name == "mt" || name == "ml" || name == "tp" || name == "fp" || name == "fn" || name == "ids" ||
                     name == "frag";
    std::vector<double> vals;
    for (const auto& m : r.per_class)
      if (!std::isnan(metric(m, i))) vals.push_back(metric(m, i));
    double v = 0;
    if (sum) v = detail::pairwise_sum(vals.data(), vals.size()) + 0.0;
    else v = vals.empty() ? kNaN : detail::pairwise_sum(vals.data(), vals.size()) / static_cast<double>(vals.size());
    (&r.overall.amota)[i] = v;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string tracking_result_json(const TrackingEvalResult& r) {
  nlohmann::json j;
  auto metrics_obj = [](const TrackingMetrics& m) {
    nlohmann::json o = nlohmann::json::object();
    for (std::size_t i = 0; i < metric_names().size(); ++i) put(o, metric_names()[i], metric(m, i));
    return o;
  };
  j["overall"] = metrics_obj(r.overall);
  for (std::size_t c = 0; c < r.classes.size(); ++c) {
    j["per_class"][r.classes[c]] = metrics_obj(r.per_class[c]);
    nlohmann::json d;
    auto arr = [](const std::vector<double>& v) {
      nlohmann::json a = nlohmann::json::array();
      for (double x : v) a.push_back(std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x));
      return a;
    };
    d["confidence"] = arr(r.details[c].confidence);
    d["recall_hypo"] = arr(r.details[c].recall_hypo);
    for (const auto& [k, v] : r.details[c].values) d[k] = arr(v);
    j["metrics_details"][r.classes[c]] = d;
  }
  auto counts = [](const std::map<std::string, StageCounts>& m) {
    nlohmann::json o;
    for (const auto& [k, c] : m)
      o[k] = {{"loaded", c.loaded},
              {"after_range", c.after_range},
              {"after_points", c.after_points},
              {"after_bike_rack", c.after_bike_rack},
              {"after_interpolation", c.after_interpolation},
              {"tracks_after_filter", c.tracks_after_filter}};
    return o;
  };
  j["counts"]["gt"] = counts(r.gt_counts);
  j["counts"]["pred"] = counts(r.pred_counts);
  j["scenes"] = r.scenes;
  j["eval_seconds"] = r.seconds;
  return j.dump(1) + "\n";
}

std::string format_tracking_result(const TrackingEvalResult& r) {
  std::ostringstream os;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-11s %7s %7s %7s %7s %7s %7s %5s %5s %5s %5s %5s %5s %5s %8s %6s %6s\n", "class",
                "AMOTA", "AMOTP", "RECALL", "MOTAR", "MOTA", "MOTP", "MT", "ML", "TP", "FP", "FN", "IDS", "FRAG", "FAF",
                "TID", "LGD");
  os << buf;
  auto row = [&](const std::string& name, const TrackingMetrics& m) {
    auto f = [](double v, const char* fmt) {
      char b[32];
      if (std::isnan(v)) return std::string("nan");
      std::snprintf(b, sizeof b, fmt, v);
      return std::string(b);
    };
    std::snprintf(buf, sizeof buf, "%-11s %7s %7s %7s %7s %7s %7s %5s %5s %5s %5s %5s %5s %5s %8s %6s %6s\n", name.c_str(),
                  f(m.amota, "%.4f").c_str(), f(m.amotp, "%.4f").c_str(), f(m.recall, "%.4f").c_str(),
                  f(m.motar, "%.4f").c_str(), f(m.mota, "%.4f").c_str(), f(m.motp, "%.4f").c_str(),
                  f(m.mt, "%.0f").c_str(), f(m.ml, "%.0f").c_str(), f(m.tp, "%.0f").c_str(), f(m.fp, "%.0f").c_str(),
                  f(m.fn, "%.0f").c_str(), f(m.ids, "%.0f").c_str(), f(m.frag, "%.0f").c_str(),
                  f(m.faf, "%.2f").c_str(), f(m.tid, "%.3f").c_str(), f(m.lgd, "%.3f").c_str());
    os << buf;
  };
  for (std::size_t c = 0; c < r.classes.size(); ++c) row(r.classes[c], r.per_class[c]);
  row("overall", r.overall);
  return os.str();
}

}  // namespace mot3d::eval::nuscenes
