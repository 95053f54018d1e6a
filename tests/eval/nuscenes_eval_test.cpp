// The devkit's tracking-evaluation rules, each on a hand-made case, and every synthetic
// reference case against the devkit's own numbers (expected_metrics.json).
#include "eval/nuscenes_clear.hpp"
#include "eval/nuscenes_numpy.hpp"
#include "eval/nuscenes_tracks.hpp"
#include "mot3d/eval/nuscenes.hpp"
#include "mot3d/io/nuscenes_frames.hpp"
#include "nuscenes_tokens.hpp"
#include "shared_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

namespace ns = mot3d::io::nuscenes;
namespace ne = mot3d::eval::nuscenes;
namespace nd = mot3d::eval::nuscenes::detail;

namespace {

using mot3d::test::token;

// One scene of `n` samples at 2 Hz with the ego at the origin; categories car,
// pedestrian, bicycle, bicycle rack, barrier.
struct World {
  ns::Database db;
  ns::Submission sub;
  explicit World(int n) {
    for (const char* c : {"vehicle.car", "human.pedestrian.adult", "vehicle.bicycle", "static_object.bicycle_rack",
                          "movable_object.barrier"}) {
      ns::Category cat;
      cat.name = c;
      db.categories.push_back(cat);
    }
    ns::Scene s;
    s.name = "scene-t";
    for (int k = 0; k < n; ++k) {
      ns::Sample smp;
      smp.token = token(1, k);
      smp.timestamp_us = 1000000 + 500000LL * k;
      smp.scene = 0;
      smp.lidar_top = k;
      db.sample_by_token[smp.token] = k;
      db.samples.push_back(smp);
      ns::LidarKeyframe kf;
      kf.sample = k;
      db.keyframes.push_back(kf);
      s.samples.push_back(k);
      sub.add_sample(smp.token, {});
    }
    db.scenes.push_back(s);
  }
  // GT box of instance `inst` (category index `cat`) at (x, y) in sample k.
  void gt(int k, int inst, int cat, double x, double y, int pts = 10) {
    while (static_cast<int>(db.instances.size()) <= inst) db.instances.push_back({});
    db.instances[static_cast<std::size_t>(inst)].category = cat;
    ns::Annotation a;
    a.translation = {x, y, 0.5};
    a.size = {2, 4, 1.5};
    a.instance = inst;
    a.category = cat;
    a.num_lidar_pts = pts;
    a.sample = k;
    db.samples[static_cast<std::size_t>(k)].annotations.push_back(static_cast<int>(db.annotations.size()));
    db.annotations.push_back(a);
  }
  void rack(int k, double x, double y, double yaw, ns::Vec3 wlh) {
    gt(k, 1000 + static_cast<int>(db.annotations.size()), 3, x, y, 0);
    db.annotations.back().size = wlh;
    db.annotations.back().rotation = ns::quaternion_of_yaw(yaw);
  }
  void pred(int k, const std::string& id, const std::string& cls, double x, double y, double score) {
    ns::SubmissionBox b;
    b.translation = {x, y, 0.5};
    b.size = {2, 4, 1.5};
    b.name = cls;
    b.score = score;
    b.tracking_id = id;
    sub.boxes[static_cast<std::size_t>(k)].push_back(b);
  }
  ne::TrackingEvalResult eval() const { return ne::evaluate_tracking(db, sub, {0}); }
  const ne::TrackingMetrics& of(const ne::TrackingEvalResult& r, const std::string& cls) const {
    for (std::size_t i = 0; i < r.classes.size(); ++i)
      if (r.classes[i] == cls) return r.per_class[i];
    throw std::logic_error(cls);
  }
};

nd::EvalBox box(double x, int id, double score = -1) { return {x, 0, score, id, 2}; }

}  // namespace

TEST(NuScenesNumpy, PairwiseSumMeanInterpLinspace) {
  const std::vector<double> tenth(10, 0.1);
  EXPECT_EQ(nd::pairwise_sum(tenth.data(), tenth.size()), 1.0);  // numpy: 1.0; a plain loop: 0.9999999999999999
  double plain = 0;
  for (double x : tenth) plain += x;
  EXPECT_NE(plain, 1.0);
  EXPECT_EQ(nd::np_mean({0.25, 0.75}), 0.5);
  EXPECT_TRUE(std::isnan(nd::np_mean({})));
  const std::vector<double> xp{0.25, 0.5, 0.75}, fp{0.9, 0.6, 0.3};
  EXPECT_EQ(nd::np_interp(0.1, xp, fp, 0), 0.9);   // left of xp: fp[0]
  EXPECT_EQ(nd::np_interp(0.5, xp, fp, 0), 0.6);   // on a knot: exactly fp
  EXPECT_EQ(nd::np_interp(0.8, xp, fp, 0), 0.0);   // right
  EXPECT_NEAR(nd::np_interp(0.625, xp, fp, 0), 0.45, 1e-15);
  const auto r = nd::np_linspace_rounded(0.1, 1.0, 40, 12);
  ASSERT_EQ(r.size(), 40u);
  EXPECT_EQ(r[0], 0.1);
  EXPECT_EQ(r[1], 0.123076923077);
  EXPECT_EQ(r[39], 1.0);
}

TEST(NuScenesRules, DistanceIsTheExpandedFormAndZeroForEqualPoints) {
  EXPECT_EQ(nd::sklearn_distance(1234.5678, 987.654, 1234.5678, 987.654), 0.0);
  EXPECT_NEAR(nd::sklearn_distance(0, 0, 3, 4), 5.0, 1e-12);
  // Far from the origin the expanded form is not the plain difference (ulp-level).
  EXPECT_NEAR(nd::sklearn_distance(1000.1, 2000.2, 1001.3, 2000.7), std::hypot(1.2, 0.5), 1e-9);
}

TEST(NuScenesRules, InterpolationWeightsAreReversed) {
  std::vector<std::vector<nd::EvalBox>> frames(4);
  frames[0] = {box(0, 7, 0.2)};
  frames[3] = {box(3, 7, 0.8)};
  frames[3][0].cls = 4;
  nd::interpolate(frames, {0, 500000, 1000000, 1500000});
  ASSERT_EQ(frames[1].size(), 1u);
  ASSERT_EQ(frames[2].size(), 1u);
  EXPECT_EQ(frames[1][0].x, 2.0);  // w = (t_R - t)/(t_R - t_L) on the right box
  EXPECT_EQ(frames[2][0].x, 1.0);
  EXPECT_EQ(frames[1][0].cls, 4);  // class of the right box
  EXPECT_NEAR(frames[1][0].score, 0.6, 1e-15);
  // Uneven time: t = 0.25 s between 0 and 1 s -> w = 0.75 on the right box.
  std::vector<std::vector<nd::EvalBox>> g(3);
  g[0] = {box(0, 1)};
  g[2] = {box(4, 1)};
  nd::interpolate(g, {0, 250000, 1000000});
  EXPECT_EQ(g[1][0].x, 3.0);
}

TEST(NuScenesRules, ScoresAreAveragedPerTrackBeforeInterpolation) {
  std::vector<std::vector<nd::EvalBox>> frames{{box(0, 0, 0.2), box(5, 1, 0.9)}, {box(1, 0, 0.4)}};
  nd::average_track_scores(frames, 2);
  EXPECT_NEAR(frames[0][0].score, 0.3, 1e-15);
  EXPECT_EQ(frames[1][0].score, frames[0][0].score);
  EXPECT_EQ(frames[0][1].score, 0.9);
}

TEST(NuScenesRules, BicycleRackIsARotatedInclusiveBox) {
  const ns::Vec3 c{10, 5, 0.5}, wlh{2, 4, 1};
  const ns::Quat q = ns::quaternion_of_yaw(M_PI / 6);
  EXPECT_TRUE(nd::point_in_box({10, 5, 0.5}, c, wlh, q));
  EXPECT_TRUE(nd::point_in_box({10 + 1.9 * std::cos(M_PI / 6), 5 + 1.9 * std::sin(M_PI / 6), 0.5}, c, wlh, q));
  EXPECT_FALSE(nd::point_in_box({10 + 1.9, 5 + 0.95, 0.5}, c, wlh, q));  // in the axis-aligned hull only
  EXPECT_FALSE(nd::point_in_box({10, 5, 1.2}, c, wlh, q));                 // above
  EXPECT_TRUE(nd::point_in_box({12, 5, 0.5}, c, wlh, ns::Quat{1, 0, 0, 0}));  // on the face: inclusive
}

TEST(NuScenesRules, CarriedOverMatchBeatsACloserHypothesis) {
  // GT 0 at x=0; hypothesis "a" matched in frame 0; in frame 1 "b" is closer but "a" is
  // still within 2 m: motmetrics keeps "a" (no switch), "b" is a false positive.
  nd::ClassScenes scenes(1);
  auto frame = [](std::vector<double> dists, std::vector<int> hyps) {
    nd::ClassFrame f;
    f.gt_ids = {0};
    f.pred_ids = hyps;
    f.pred_scores.assign(hyps.size(), 0.5);
    f.dist = dists;
    return f;
  };
  scenes[0].push_back(frame({0.5}, {0}));
  scenes[0].push_back(frame({1.9, 0.1}, {0, 1}));
  scenes[0].push_back(frame({std::nan(""), 0.1}, {0, 1}));  // "a" beyond 2 m now: switch to "b"
  const nd::PassMetrics m = nd::accumulate(scenes, std::nan(""), nullptr);
  EXPECT_EQ(m.tp, 2);
  EXPECT_EQ(m.ids, 1);
  EXPECT_EQ(m.fp, 2);  // "b" in frame 1, "a" (too far) in frame 2
  EXPECT_EQ(m.fn, 0);
  EXPECT_EQ(m.gt, 3);
  EXPECT_NEAR(m.motp, (0.5 + 1.9 + 0.1) / 3, 1e-15);
  EXPECT_EQ(m.recall, 1.0);
  EXPECT_EQ(m.mota, 0.0);  // max(0, 1 - (0 + 1 + 2) / 3)
  EXPECT_NEAR(m.faf, 200.0 / 3, 1e-12);
}

TEST(NuScenesRules, EndToEndFiltersAndWorstValues) {
  World w(6);
  for (int k = 0; k < 6; ++k) {
    w.gt(k, 0, 0, 10 + k, 0);         // car, tracked
    w.gt(k, 1, 1, 40.0, 0);           // pedestrian at exactly 40 m: out of range (strict)
    w.gt(k, 2, 1, 39.0, 0);           // pedestrian at 39 m: kept, never predicted
    w.gt(k, 3, 2, 5, 5, k == 2 ? 0 : 10);  // bicycle, zero points in frame 2 (re-filled by interpolation)
    w.rack(k, 20, 20, 0.3, {3, 6, 2});
    w.gt(k, 4, 2, 20.5, 20.2);        // bicycle inside the rack: removed
    w.pred(k, "c", "car", 10 + k + 0.3, 0, 0.9);
    w.pred(k, "bk", "bicycle", 5, 5, 0.7);
    w.pred(k, "r", "bicycle", 20.5, 20.2, 0.8);  // predicted inside the rack: removed too
  }
  w.pred(1, "ghost", "car", 30, 0, 0.2);
  const auto r = w.eval();
  const auto& car = w.of(r, "car");
  EXPECT_EQ(car.tp, 6);
  EXPECT_EQ(car.fp, 0);  // the ghost's low averaged score is above the best-MOTA threshold
  EXPECT_EQ(car.amota, 1.0);
  EXPECT_NEAR(car.motp, 0.3, 1e-12);
  const auto& bike = w.of(r, "bicycle");
  EXPECT_EQ(bike.tp, 6);  // 5 real + 1 interpolated GT box; the rack bicycle is gone
  EXPECT_EQ(bike.fp, 0);
  EXPECT_EQ(r.gt_counts.at("bicycle").after_points, 11);
  EXPECT_EQ(r.gt_counts.at("bicycle").after_bike_rack, 5);
  EXPECT_EQ(r.gt_counts.at("bicycle").after_interpolation, 6);
  EXPECT_EQ(r.pred_counts.at("bicycle").after_bike_rack, 6);
  EXPECT_EQ(r.gt_counts.at("pedestrian").after_range, 6);
  // Pedestrian: GT and no prediction -> the devkit's worst values.
  const auto& ped = w.of(r, "pedestrian");
  EXPECT_EQ(ped.amota, 0);
  EXPECT_EQ(ped.amotp, 2);
  EXPECT_EQ(ped.mota, 0);
  EXPECT_EQ(ped.motp, 2);
  EXPECT_EQ(ped.faf, 500);
  EXPECT_EQ(ped.fn, 6);
  EXPECT_EQ(ped.gt, 6);
  EXPECT_EQ(ped.ml, 1);
  EXPECT_EQ(ped.tid, 20);
  EXPECT_TRUE(std::isnan(ped.fp));
  EXPECT_TRUE(std::isnan(ped.ids));
  // No GT: NaN everywhere, left out of the overall mean.
  const auto& bus = w.of(r, "bus");
  EXPECT_TRUE(std::isnan(bus.amota));
  EXPECT_TRUE(std::isnan(bus.tp));
  EXPECT_NEAR(r.overall.amota, (1.0 + 1.0 + 0.0) / 3, 1e-15);
  EXPECT_EQ(r.overall.tp, 12);
  EXPECT_EQ(r.overall.fn, 6);
}

TEST(NuScenesRules, MissingSamplesAndForeignSamplesAreErrors) {
  World w(2);
  w.sub = {};
  w.sub.add_sample(w.db.samples[0].token, {});
  EXPECT_THROW(w.eval(), std::invalid_argument);
  w.sub.add_sample(w.db.samples[1].token, {});
  EXPECT_NO_THROW(w.eval());
  w.sub.add_sample(token(9, 9), {});
  EXPECT_THROW(w.eval(), std::invalid_argument);
}

namespace {

void compare_case(const std::string& name) {
  const std::string dir = mot3d::test::shared_path("reference/nuscenes_synthetic/" + name);
  const ns::Database db = ns::load_database(dir, "v1.0-synthetic");
  const ns::Submission sub = ns::read_submission(dir + "/tracking_pred.json", ns::SubmissionKind::Tracking);
  std::vector<int> scenes;
  for (std::size_t i = 0; i < db.scenes.size(); ++i) scenes.push_back(static_cast<int>(i));
  const auto r = ne::evaluate_tracking(db, sub, scenes);
  const nlohmann::json mine = nlohmann::json::parse(ne::tracking_result_json(r));
  nlohmann::json ref;
  std::ifstream(dir + "/expected_metrics.json") >> ref;
  const std::set<std::string> counts{"tp", "fp", "fn", "ids", "frag", "mt", "ml", "gt"};
  int compared = 0;
  auto same = [&](const nlohmann::json& e, const nlohmann::json& m, const std::string& where, bool exact) {
    ++compared;
    if (e.is_null()) {
      EXPECT_TRUE(m.is_null()) << name << " " << where << ": expected null, got " << m;
      return;
    }
    ASSERT_FALSE(m.is_null()) << name << " " << where << ": expected " << e;
    const double a = e.get<double>(), b = m.get<double>();
    if (exact) EXPECT_EQ(a, b) << name << " " << where;
    else EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a))) << name << " " << where;
  };
  for (auto& [k, v] : ref["overall"].items()) same(v, mine["overall"][k], "overall." + k, k != "gt" && counts.count(k));
  for (auto& [cls, m] : ref["per_class"].items())
    for (auto& [k, v] : m.items()) same(v, mine["per_class"][cls][k], cls + "." + k, counts.count(k) > 0);
  for (auto& [cls, m] : ref["metrics_details"].items())
    for (auto& [k, v] : m.items())
      for (std::size_t i = 0; i < v.size(); ++i)
        same(v[i], mine["metrics_details"][cls][k][i], cls + "." + k + "[" + std::to_string(i) + "]", counts.count(k) > 0);
  for (const char* side : {"gt", "pred"})
    for (auto& [cls, m] : ref["counts"][side].items())
      for (auto& [k, v] : m.items())
        EXPECT_EQ(v.get<long>(), mine["counts"][side][cls][k].get<long>()) << name << " counts." << side << "." << cls << "." << k;
  EXPECT_GT(compared, 7 * 17 * 40);
}

}  // namespace

TEST(NuScenesReference, EveryCaseEqualsTheDevkit) {
  MOT3D_REQUIRE_SHARED("reference/nuscenes_synthetic/basic/expected_metrics.json");
  for (const char* c : {"basic", "dense", "edge", "perfect"}) compare_case(c);
}
