// The point-cloud detector measured stage by stage on the simulator scenes
// (examples/scenarios/*.yaml): precision and recall per class, range band and occlusion
// level (centre distance: 1.0 m Car, 0.5 m Pedestrian and Cyclist), what ground removal and
// clustering lose, box errors and the confusion matrix with its clutter row. The scoring is
// mot3d::eval's (eval/detection_score.hpp); this program only runs the scenes and prints.
//
// Usage: detect_stages_bench [--scenes a,b,...] [--frames N] [--step K] [--variants v,w,...] [--loso]
//                            [--explain SCENE:FRAME]
//   --frames: first N frames of each scene (default 80), every K-th (default 4).
//   --variants: detector settings to compare (default: every one below); --loso: for each
//   scene, the variant with the best mean F1 on the other scenes, reported on the held-out one;
//   --explain: one frame's objects, their clusters and what those became (first variant).
#include "mot3d/detect/detector.hpp"
#include "mot3d/eval/detection_score.hpp"
#include "mot3d/pointcloud/interleaved.hpp"
#include "mot3d/sim/scenario_yaml.hpp"
#include "mot3d/sim/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace mot3d;

struct Variant {
  std::string name;
  std::function<void(detect::DetectorConfig&)> apply;
};

// The settings compared. "before" is the hdl64 preset without the stages added since the
// benchmark exists (the detector as it was); each "+" row adds one on top of the row before,
// and the others try a different value of one setting on the last "+" row. "preset" is
// detector_preset_64(), which must equal the last "+" row.
void before(detect::DetectorConfig& c) { detect::without_scene_rules(c); }
void fragments(detect::DetectorConfig& c) { before(c), c.cluster.fragment_gap_m = 0.8; }
void top_cut(detect::DetectorConfig& c) { fragments(c), c.classify.top_cut_margin_m = 0.03; }
void sight(detect::DetectorConfig& c) { top_cut(c), c.classify.car_length_along_sight = true; }
void thin_cyclist(detect::DetectorConfig& c) { sight(c), c.classify.cyclist.width_m = {0.0, 1.0}; }
void flat_top(detect::DetectorConfig& c) { thin_cyclist(c), c.classify.car_min_top_step_m = 0.35; }
void stacked(detect::DetectorConfig& c) { flat_top(c), c.cluster.fragment_stacked_gap_m = 1.5; }
void thin_pedestrian(detect::DetectorConfig& c) { stacked(c), c.classify.pedestrian.width_m = {0.0, 0.9}; }
void narrow(detect::DetectorConfig& c) { thin_pedestrian(c), c.classify.car_narrow_along_sight_deg = 45; }
void wheel_ahead(detect::DetectorConfig& c) { narrow(c), c.classify.cyclist_min_depth_step_m = 0.25; }
void wheels(detect::DetectorConfig& c) { wheel_ahead(c), c.cluster.wheel_max_width_m = 0.08; }
void rider_step(detect::DetectorConfig& c) { wheels(c), c.classify.cyclist_min_top_step_m = 0.9; }
void short_cyclist(detect::DetectorConfig& c) { rider_step(c), c.classify.cyclist.length_m = {1.1, 2.2}; }
void wide_fragments(detect::DetectorConfig& c) { short_cyclist(c), c.cluster.fragment_gap_m = 1.0; }
void narrow_15(detect::DetectorConfig& c) { wide_fragments(c), c.classify.car_narrow_along_sight_deg = 15; }
void roof_step(detect::DetectorConfig& c) { narrow_15(c), c.classify.car_length_by_profile_m = 0.15; }
void small_pieces(detect::DetectorConfig& c) { roof_step(c), c.cluster.min_fragment_points = 3; }
void overlap(detect::DetectorConfig& c) { small_pieces(c), c.classify.car_overlap_min_points = 6; }
using Apply = std::function<void(detect::DetectorConfig&)>;
Apply after(Apply change) {
  return [change](detect::DetectorConfig& c) { overlap(c), change(c); };
}

const std::vector<Variant>& all_variants() {
  static const std::vector<Variant> v = {
      {"before", before},
      {"+fragments", fragments},
      {"+top_cut", top_cut},
      {"+sight", sight},
      {"+thin_cyclist", thin_cyclist},
      {"+flat_top", flat_top},
      {"+stacked", stacked},
      {"+thin_pedestrian", thin_pedestrian},
      {"+narrow", narrow},
      {"+wheel_ahead", wheel_ahead},
      {"+wheels", wheels},
      {"+rider_step", rider_step},
      {"+short_cyclist", short_cyclist},
      {"+wide_fragments", wide_fragments},
      {"+narrow_15", narrow_15},
      {"+roof_step", roof_step},
      {"+small_pieces", small_pieces},
      {"+overlap", overlap},
      {"pieces from 2 points", after([](detect::DetectorConfig& c) { c.cluster.min_fragment_points = 2; })},
      {"pieces from 4 points", after([](detect::DetectorConfig& c) { c.cluster.min_fragment_points = 4; })},
      {"roof step by 0.1 m", after([](detect::DetectorConfig& c) { c.classify.car_length_by_profile_m = 0.1; })},
      {"roof step by 0.3 m", after([](detect::DetectorConfig& c) { c.classify.car_length_by_profile_m = 0.3; })},
      {"wheels up to 0.05 m", after([](detect::DetectorConfig& c) { c.cluster.wheel_max_width_m = 0.05; })},
      {"wheels up to 0.12 m", after([](detect::DetectorConfig& c) { c.cluster.wheel_max_width_m = 0.12; })},
      {"rider step 0.7 m", after([](detect::DetectorConfig& c) { c.classify.cyclist_min_top_step_m = 0.7; })},
      {"rider step 1.1 m", after([](detect::DetectorConfig& c) { c.classify.cyclist_min_top_step_m = 1.1; })},
      {"cyclist from 1.0 m", after([](detect::DetectorConfig& c) { c.classify.cyclist.length_m = {1.0, 2.2}; })},
      {"wheel ahead by 0.15 m", after([](detect::DetectorConfig& c) { c.classify.cyclist_min_depth_step_m = 0.15; })},
      {"wheel ahead by 0.35 m", after([](detect::DetectorConfig& c) { c.classify.cyclist_min_depth_step_m = 0.35; })},
      {"narrow within 45 deg", after([](detect::DetectorConfig& c) { c.classify.car_narrow_along_sight_deg = 45; })},
      {"narrow within 30 deg", after([](detect::DetectorConfig& c) { c.classify.car_narrow_along_sight_deg = 30; })},
      {"fragment gap 0.8", after([](detect::DetectorConfig& c) { c.cluster.fragment_gap_m = 0.8; })},
      {"fragment gap 1.2", after([](detect::DetectorConfig& c) { c.cluster.fragment_gap_m = 1.2; })},
      {"no radial join", after([](detect::DetectorConfig& c) { c.cluster.fragment_radial_deg = 0; })},
      {"stacked gap 1.0", after([](detect::DetectorConfig& c) { c.cluster.fragment_stacked_gap_m = 1.0; })},
      {"stacked gap 2.0", after([](detect::DetectorConfig& c) { c.cluster.fragment_stacked_gap_m = 2.0; })},
      {"top margin 0.1", after([](detect::DetectorConfig& c) { c.classify.top_cut_margin_m = 0.1; })},
      {"step 0.2", after([](detect::DetectorConfig& c) { c.classify.car_min_top_step_m = 0.2; })},
      {"car height from 0.8 m", after([](detect::DetectorConfig& c) { c.classify.car.height_m = {0.8, 2.3}; })},
      {"pedestrian width from 0.05 m", after([](detect::DetectorConfig& c) { c.classify.pedestrian.width_m = {0.05, 0.9}; })},
      {"overlap from 3 points", after([](detect::DetectorConfig& c) { c.classify.car_overlap_min_points = 3; })},
      {"overlap shrink 0.2 m", after([](detect::DetectorConfig& c) { c.classify.car_overlap_shrink_m = 0.2; })},
      {"preset", [](detect::DetectorConfig&) {}},
  };
  return v;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}


// Truth of one frame: the actors (trucks as clutter), then the static objects (clutter).
std::vector<eval::DetTruth> truth_of(const sim::Scenario& s, const sim::SimFrame& f) {
  std::vector<eval::DetTruth> t;
  for (const auto& o : f.objects) {
    eval::DetTruth d;
    d.box = o.box;
    d.category = sim::detected_category(s.actors[static_cast<std::size_t>(o.actor)].type).value_or(Category::Unknown);
    d.occlusion = sim::occlusion_level(o.first_hits, o.potential_hits);
    t.push_back(d);
  }
  for (const Box3D& b : f.statics) t.push_back({b, Category::Unknown, 0});
  return t;
}

struct Result {
  eval::DetectionScore headline;  // occlusion <= 1
  eval::DetectionScore all;       // occlusion <= 2
  eval::GroundScore ground;
  eval::ClusterScore clusters;
  eval::LossCounts losses;  // within 40 m, occlusion <= 1
  std::array<std::array<long, 8>, kNumCategories> dropped{};  // [class][kDropReasons]: objects whose main cluster was dropped
  std::vector<double> ms;
};

// The detector's rule that dropped a cluster (detect::DropRule), the size window split by the
// side of the truth class's window the seen box falls outside.
const char* kDropReasons[] = {"no class size (before the box fit)", "top cut", "footprint", "length window", "width window",
                              "height window", "car shape rule", "low score"};

int drop_reason(detect::DropRule rule, const pointcloud::PointCloud& obstacles, const std::vector<int>& c, Category truth_class,
                const detect::DetectorConfig& cfg) {
  switch (rule) {
    case detect::DropRule::NoClassSize: return 0;
    case detect::DropRule::TopCut: return 1;
    case detect::DropRule::Footprint: return 2;
    case detect::DropRule::CarShape: return 6;
    case detect::DropRule::LowScore: return 7;
    case detect::DropRule::SizeWindow:
    case detect::DropRule::None: break;
  }
  const detect::ClusterBox fit = detect::fit_box(obstacles, c, cfg.ground.distance_threshold_m);
  const detect::ClassShape& w = truth_class == Category::Car          ? cfg.classify.car
                                : truth_class == Category::Pedestrian ? cfg.classify.pedestrian
                                                                      : cfg.classify.cyclist;
  auto out = [](double v, const std::array<double, 2>& r) { return v < r[0] || v > r[1]; };
  if (out(fit.box.l, w.length_m)) return 3;
  if (out(fit.box.w, w.width_m)) return 4;
  return 5;
}

eval::DetScoreConfig score_config(int max_occlusion) {
  eval::DetScoreConfig c;
  c.max_occlusion = max_occlusion;
  return c;
}

Result empty_result() { return {eval::empty_score(score_config(1)), eval::empty_score(score_config(2)), {}, {}, {}, {}, {}}; }

void add(Result& a, const Result& b) {
  a.headline += b.headline;
  a.all += b.all;
  a.ground += b.ground;
  a.clusters += b.clusters;
  a.losses += b.losses;
  for (std::size_t c = 0; c < a.dropped.size(); ++c)
    for (std::size_t k = 0; k < a.dropped[c].size(); ++k) a.dropped[c][k] += b.dropped[c][k];
  a.ms.insert(a.ms.end(), b.ms.begin(), b.ms.end());
}

const char* kClass[] = {"Car", "Pedestrian", "Cyclist"};
const std::vector<double> kEdges = {0, 20, 40, 60};

double f1(const eval::PrCounts& c) {
  const double p = c.precision(), r = c.recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0;
}

// Mean F1 over the classes that have objects, within 40 m and occlusion <= 1.
double objective(const Result& r) {
  double sum = 0;
  int n = 0;
  for (int k = 0; k < kNumCategories; ++k) {
    const auto c = r.headline.total(static_cast<Category>(k), kEdges, 40);
    if (c.tp + c.fn == 0) continue;
    sum += f1(c), ++n;
  }
  return n ? sum / n : 0;
}

std::string rp(const eval::PrCounts& c) {
  char b[64];
  if (c.tp + c.fn == 0 && c.fp == 0) return "–";
  if (c.tp + c.fn == 0) std::snprintf(b, sizeof b, "– / 0 (%ld FP)", c.fp);
  else std::snprintf(b, sizeof b, "%.2f / %.2f", c.recall(), c.precision());
  return b;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void print_headline_row(const std::string& label, const Result& r) {
  std::printf("| %s", label.c_str());
  for (int k = 0; k < kNumCategories; ++k) std::printf(" | %s", rp(r.headline.total(static_cast<Category>(k), kEdges, 40)).c_str());
  std::printf(" | %.3f | %.1f |\n", objective(r), median(r.ms));
}

void print_details(const std::string& variant, const Result& r) {
  std::printf("\n#### `%s`, every scene pooled\n\nRecall / precision per range band (occlusion <= 2):\n\n", variant.c_str());
  std::printf("| class | 0–20 m | 20–40 m | 40–60 m |\n|---|---|---|---|\n");
  for (int k = 0; k < kNumCategories; ++k) {
    std::printf("| %s", kClass[k]);
    for (const auto& b : r.all.by_range[static_cast<std::size_t>(k)]) std::printf(" | %s", rp(b).c_str());
    std::printf(" |\n");
  }
  std::printf("\nRecall per occlusion level (within 60 m):\n\n| class | 0 | 1 | 2 |\n|---|---|---|---|\n");
  for (int k = 0; k < kNumCategories; ++k) {
    std::printf("| %s", kClass[k]);
    for (const auto& b : r.all.by_occlusion[static_cast<std::size_t>(k)])
      std::printf(b.tp + b.fn ? " | %.2f (%ld)" : " | –", b.recall(), b.tp + b.fn);
    std::printf(" |\n");
  }
  const auto& g = r.ground;
  const auto& c = r.clusters;
  auto pct = [](long a, long b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  std::printf("\nStages: ground removal keeps %.1f %% of the object points and leaves %.2f %% of the ground points; "
              "of %ld objects (occlusion <= 2, within 60 m, >= 5 points left), clustering splits %.1f %%, merges %.1f %% "
              "and leaves %.1f %% unclustered.\n",
              pct(g.object_points_kept, g.object_points), pct(g.ground_points_left, g.ground_points), c.objects,
              pct(c.split, c.objects), pct(c.merged, c.objects), pct(c.unclustered, c.objects));
  std::printf("\nBox errors of the matched detections (mean):\n\n| class | matched | centre m | length m | width m | height m | heading deg |\n|---|---:|---:|---:|---:|---:|---:|\n");
  for (int k = 0; k < kNumCategories; ++k) {
    const auto& e = r.all.box[static_cast<std::size_t>(k)];
    const double n = std::max<double>(1, static_cast<double>(e.count));
    std::printf("| %s | %ld | %.2f | %.2f | %.2f | %.2f | %.1f |\n", kClass[k], e.count, e.centre_m / n, e.length_m / n,
                e.width_m / n, e.height_m / n, e.heading_rad / n * 180 / 3.14159265358979323846);
  }
  std::printf("\nWhy objects were missed and what the false positives were (within 40 m, occlusion <= 1; an object's "
              "main cluster holds most of its points):\n\n| class | missed | few points | split | merged | dropped | wrong class | "
              "misplaced | taken | false positives | on its class | on another class | on clutter | on nothing | on ground |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int k = 0; k < kNumCategories; ++k) {
    const auto& m = r.losses.missed[static_cast<std::size_t>(k)];
    const auto& f = r.losses.false_positives[static_cast<std::size_t>(k)];
    long nm = 0, nf = 0;
    for (long v : m) nm += v;
    for (long v : f) nf += v;
    std::printf("| %s | %ld", kClass[k], nm);
    for (long v : m) std::printf(" | %ld", v);
    std::printf(" | %ld", nf);
    for (long v : f) std::printf(" | %ld", v);
    std::printf(" |\n");
  }
  std::printf("\nDropped main clusters by the detector's rule that dropped them (the size window: the side of the "
              "truth class's window the seen box falls outside):\n\n| class");
  for (const char* d : kDropReasons) std::printf(" | %s", d);
  std::printf(" |\n|---");
  for (std::size_t d = 0; d < std::size(kDropReasons); ++d) std::printf("|---:");
  std::printf("|\n");
  for (int k = 0; k < kNumCategories; ++k) {
    std::printf("| %s", kClass[k]);
    for (long v : r.dropped[static_cast<std::size_t>(k)]) std::printf(" | %ld", v);
    std::printf(" |\n");
  }
  std::printf("\nConfusion (rows: truth; detections on clutter and on nothing; columns: detected class, missed):\n\n"
              "| truth | Car | Pedestrian | Cyclist | missed |\n|---|---:|---:|---:|---:|\n");
  const char* rows[] = {"Car", "Pedestrian", "Cyclist", "clutter", "nothing"};
  for (int row = 0; row < eval::kConfusionRows; ++row) {
    std::printf("| %s", rows[row]);
    for (int col = 0; col < eval::kConfusionCols; ++col) {
      if (row >= kNumCategories && col == eval::kConfusionMissed) std::printf(" | –");
      else std::printf(" | %ld", r.all.confusion[static_cast<std::size_t>(row)][static_cast<std::size_t>(col)]);
    }
    std::printf(" |\n");
  }
}

// One frame in detail: for each counted object, its points, the clusters they fall in and
// what the largest one became; then the detections on clutter or on nothing.
void explain(const sim::Scenario& s, const sim::SimFrame& fr, const detect::DetectorConfig& cfg) {
  const auto truth = truth_of(s, fr);
  const detect::DetectStages st = detect::detect_stages(pointcloud::from_xyzi(fr.scan.points), cfg);
  const auto labels = eval::label_points(st.kept.x, st.kept.y, st.kept.z, truth, -s.lidar.height);
  std::vector<int> ol;
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (!st.ground[p]) ol.push_back(labels[p]);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& t = truth[i];
    const double r = std::hypot(t.box.x, t.box.y);
    if (t.category == Category::Unknown || r > 40) continue;
    long total = 0;
    for (int l : ol) total += l == static_cast<int>(i);
    std::printf("%-10s %-22s r %5.1f occ %d  at (%6.2f, %6.2f) %4.2fx%4.2fx%4.2f yaw %5.1f  points %ld:", kClass[static_cast<int>(t.category)],
                i < fr.objects.size() ? s.actors[static_cast<std::size_t>(fr.objects[i].actor)].name.c_str() : "", r, t.occlusion,
                t.box.x, t.box.y, t.box.l, t.box.w, t.box.h, t.box.yaw * 57.3, total);
    for (std::size_t k = 0; k < st.clusters.size(); ++k) {
      long n = 0;
      for (int p : st.clusters[k]) n += ol[static_cast<std::size_t>(p)] == static_cast<int>(i);
      if (n == 0) continue;
      const auto& d = st.per_cluster[k];
      const detect::ClusterBox fit = detect::fit_box(st.obstacles, st.clusters[k], cfg.ground.distance_threshold_m);
      std::printf("  [c%zu %ld/%zu -> %s (%.2f, %.2f) %.2fx%.2fx%.2f s %.2f; seen %.2fx%.2fx%.2f top %.2f]", k, n, st.clusters[k].size(),
                  d.category == Category::Unknown ? "-" : kClass[static_cast<int>(d.category)], d.box.x, d.box.y, d.box.l,
                  d.box.w, d.box.h, d.score, fit.box.l, fit.box.w, fit.box.h, fit.box.z + 0.5 * fit.box.h);
    }
    std::printf("\n");
  }
  // Detections on clutter, with the clutter's name.
  for (std::size_t k = 0; k < st.per_cluster.size(); ++k) {
    const auto& d = st.per_cluster[k];
    if (d.category == Category::Unknown) continue;
    std::map<int, long> on;
    for (int p : st.clusters[k]) on[ol[static_cast<std::size_t>(p)]] += 1;
    const auto top = std::max_element(on.begin(), on.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    const int l = top->first;
    if (l >= 0 && truth[static_cast<std::size_t>(l)].category != Category::Unknown) {
      // On an object: report it when the box lies beyond the match gate (misplaced or of the wrong class).
      const auto& t = truth[static_cast<std::size_t>(l)];
      const double off = std::hypot(d.box.x - t.box.x, d.box.y - t.box.y);
      if (t.category != d.category || off >= eval::DetScoreConfig{}.gate(t.category))
        std::printf("OFF %-10s on a %-10s %.2f m from its centre (%.2f, %.2f) %.2fx%.2f yaw %.0f, truth yaw %.0f, %zu points\n",
                    kClass[static_cast<int>(d.category)], kClass[static_cast<int>(t.category)], off, d.box.x, d.box.y, d.box.l,
                    d.box.w, d.box.yaw * 57.3, t.box.yaw * 57.3, st.clusters[k].size());
      continue;
    }
    const std::string name = l < 0 ? (l == eval::kGroundPoint ? "ground" : "nothing")
                             : static_cast<std::size_t>(l) < fr.objects.size()
                                 ? s.actors[static_cast<std::size_t>(fr.objects[static_cast<std::size_t>(l)].actor)].name
                                 : s.statics[static_cast<std::size_t>(l) - fr.objects.size()].name;
    std::printf("FP %-10s on %-20s (%.2f, %.2f) %.2fx%.2fx%.2f s %.2f, %zu points\n", kClass[static_cast<int>(d.category)],
                name.c_str(), d.box.x, d.box.y, d.box.l, d.box.w, d.box.h, d.score, st.clusters[k].size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenes, variants;
  int frames = 80, step = 4;
  bool loso = false;
  std::string explain_at;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "detect_stages_bench: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--scenes") scenes = split(next());
    else if (a == "--variants") variants = split(next());
    else if (a == "--frames") frames = std::stoi(next());
    else if (a == "--step") step = std::max(1, std::stoi(next()));
    else if (a == "--loso") loso = true;
    else if (a == "--explain") explain_at = next();
    else {
      std::fprintf(stderr, "usage: detect_stages_bench [--scenes a,b] [--frames N] [--step K] [--variants v,w] [--loso]\n");
      return 2;
    }
  }
  const std::string dir = std::string(MOT3D_SOURCE_DIR) + "/examples/scenarios/";
  if (scenes.empty()) {
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".yaml") scenes.push_back(e.path().stem().string());
    std::sort(scenes.begin(), scenes.end());
  }
  std::vector<Variant> chosen;
  for (const auto& v : all_variants())
    if (variants.empty() || std::find(variants.begin(), variants.end(), v.name) != variants.end()) chosen.push_back(v);
  if (chosen.empty()) {
    std::fprintf(stderr, "detect_stages_bench: no such variant\n");
    return 2;
  }
  std::vector<detect::DetectorConfig> configs;
  for (const auto& v : chosen) {
    configs.push_back(detect::detector_preset_64());
    v.apply(configs.back());
  }

  if (!explain_at.empty()) {  // SCENE:FRAME, with the first variant
    const auto colon = explain_at.rfind(':');
    const sim::Scenario s = sim::load_scenario(dir + explain_at.substr(0, colon) + ".yaml");
    explain(s, sim::Simulator(s, s.seed).frame(std::stoi(explain_at.substr(colon + 1)), true), configs.front());
    return 0;
  }

  // results[scene][variant]
  std::vector<std::vector<Result>> results(scenes.size(), std::vector<Result>(chosen.size(), empty_result()));
  for (std::size_t si = 0; si < scenes.size(); ++si) {
    const sim::Scenario s = sim::load_scenario(dir + scenes[si] + ".yaml");
    const sim::Simulator simulator(s, s.seed);
    const int n = std::min(frames, simulator.num_frames());
    for (int f = 0; f < n; f += step) {
      const sim::SimFrame fr = simulator.frame(f, true);
      const pointcloud::PointCloud cloud = pointcloud::from_xyzi(fr.scan.points);
      const auto truth = truth_of(s, fr);
      for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
        Result& r = results[si][vi];
        const auto t0 = std::chrono::steady_clock::now();
        detect::DetectStages st = detect::detect_stages(cloud, configs[vi]);
        r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        std::vector<Detection> dets;
        for (const auto& d : st.per_cluster)
          if (d.category != Category::Unknown) dets.push_back(d);
        eval::score_frame(truth, dets, score_config(1), r.headline);
        eval::score_frame(truth, dets, score_config(2), r.all);
        const auto labels = eval::label_points(st.kept.x, st.kept.y, st.kept.z, truth, -s.lidar.height);
        r.ground += eval::score_ground(labels, st.ground);
        std::vector<int> obstacle_labels;
        for (std::size_t p = 0; p < labels.size(); ++p)
          if (!st.ground[p]) obstacle_labels.push_back(labels[p]);
        r.clusters += eval::score_clusters(obstacle_labels, st.clusters, truth, score_config(2));
        eval::DetScoreConfig within40 = score_config(1);
        within40.range_edges_m = {0, 40};
        std::vector<int> dropped;
        r.losses += eval::attribute_losses(truth, obstacle_labels, st.clusters, st.per_cluster, within40, &dropped);
        for (std::size_t i = 0; i < truth.size(); ++i) {
          if (dropped[i] < 0) continue;
          const auto k = static_cast<std::size_t>(dropped[i]);
          r.dropped[static_cast<std::size_t>(truth[i].category)]
                   [static_cast<std::size_t>(drop_reason(st.dropped_by[k], st.obstacles, st.clusters[k], truth[i].category, configs[vi]))] += 1;
        }
      }
    }
  }

  std::printf("Recall / precision within 40 m, occlusion <= 1 (frames 0..%d, every %d-th), mean F1 of the classes "
              "present, median detection ms per frame:\n\n| scene | variant | Car | Pedestrian | Cyclist | mean F1 | ms |\n"
              "|---|---|---|---|---|---:|---:|\n", frames - 1, step);
  for (std::size_t si = 0; si < scenes.size(); ++si)
    for (std::size_t vi = 0; vi < chosen.size(); ++vi) print_headline_row(scenes[si] + " | " + chosen[vi].name, results[si][vi]);
  for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
    Result pooled = empty_result();
    for (std::size_t si = 0; si < scenes.size(); ++si) add(pooled, results[si][vi]);
    print_headline_row("all | " + chosen[vi].name, pooled);
  }

  if (loso) {
    std::printf("\nLeave one scene out: the variant with the best mean F1 on the other scenes, on the held-out scene:\n\n"
                "| held-out scene | chosen | Car | Pedestrian | Cyclist | mean F1 | ms |\n|---|---|---|---|---|---:|---:|\n");
    Result held = empty_result();
    for (std::size_t si = 0; si < scenes.size(); ++si) {
      std::size_t best = 0;
      double best_f = -1;
      for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
        Result train = empty_result();
        for (std::size_t sj = 0; sj < scenes.size(); ++sj)
          if (sj != si) add(train, results[sj][vi]);
        const double f = objective(train);
        if (f > best_f + 1e-12) best_f = f, best = vi;
      }
      print_headline_row(scenes[si] + " | " + chosen[best].name, results[si][best]);
      add(held, results[si][best]);
    }
    print_headline_row("all held out | –", held);
    std::printf("\nHeld out, counts (found / missed / false): ");
    for (int k = 0; k < kNumCategories; ++k) {
      const eval::PrCounts c = held.headline.total(static_cast<Category>(k), kEdges, 40);
      std::printf("%s%s recall %.3f precision %.3f (%ld / %ld / %ld)", k ? "; " : "", kClass[k], c.recall(), c.precision(), c.tp, c.fn, c.fp);
    }
    std::printf("\n");
  }

  for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
    Result pooled = empty_result();
    for (std::size_t si = 0; si < scenes.size(); ++si) add(pooled, results[si][vi]);
    print_details(chosen[vi].name, pooled);
  }
  return 0;
}
