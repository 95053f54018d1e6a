// The KITTI/AB3DMOT protocol rules one at a time: neutral classes, DontCare, minimum
// height, truncation/occlusion, the sticky matched flag and the score drift.
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

using namespace mot3d;
using mot3d::test::kobj;

namespace {
eval::ClassResult run(const eval::SequenceData& s, Category c = Category::Car, double iou = 0.5) {
  return eval::evaluate_class({s}, test::options(c, iou));
}
}  // namespace

TEST(Protocol, VanGtMatchedByCarIsAnIgnoredTruePositive) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Van", 10, 20)};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(0, 6, "Car", 10, 20, 1.0)};
  const auto r = run(s);
  EXPECT_EQ(r.best.tp, 2);  // the reference's TP includes ignored TPs
  EXPECT_EQ(r.best.ignored_tp, 1);
  EXPECT_EQ(r.best.fp, 0);
  EXPECT_EQ(r.best.fn, 0);
  EXPECT_EQ(r.best.gt_counted, 1);
  EXPECT_EQ(r.best.gt_ignored, 1);
  EXPECT_DOUBLE_EQ(r.best.mota, 1.0);
  EXPECT_EQ(r.gt_total, 2);
}

TEST(Protocol, UnmatchedNeutralResultIsIgnoredButTruckIsNotLoaded) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Truck", 20, 20)};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(0, 6, "Van", 40, 20, 1.0),
               kobj(0, 7, "Car", 20, 20, 1.0)};  // on the truck: an ordinary FP
  const auto r = run(s);
  EXPECT_EQ(r.best.tracker_ignored, 1);
  EXPECT_EQ(r.best.fp, 1);
  EXPECT_EQ(r.gt_total, 1);
}

TEST(Protocol, PersonSittingIsNeutralForPedestrianOnly) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Pedestrian", 0, 20, {}, 0.8, 0.6, 1.7), kobj(0, 2, "Person_sitting", 5, 20, {}, 0.8, 0.6, 1.2),
          kobj(0, 3, "Cyclist", 10, 20, {}, 1.8, 0.6, 1.7)};
  s.results = {kobj(0, 5, "Pedestrian", 0, 20, 1.0, 0.8, 0.6, 1.7)};
  const auto ped = run(s, Category::Pedestrian);
  EXPECT_EQ(ped.best.tp, 1);
  EXPECT_EQ(ped.best.gt_ignored, 1);  // Person_sitting unmatched: an ignored FN
  EXPECT_EQ(ped.best.ignored_fn, 1);
  EXPECT_EQ(ped.best.fn, 0);
  EXPECT_EQ(ped.gt_total, 2);
  const auto cyc = run(s, Category::Cyclist);
  EXPECT_EQ(cyc.best.fn, 1);
  EXPECT_EQ(cyc.best.fp, 0);  // pedestrian results are not loaded for cyclist
  EXPECT_EQ(cyc.tracker_total, 0);
}

TEST(Protocol, MinimumHeightIsInclusive) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20)};
  auto small = kobj(0, 5, "Car", 30, 20, 1.0);
  small.image_box = {10, 100, 60, 125};  // 25 px: ignored
  auto tall = kobj(0, 6, "Car", 40, 20, 1.0);
  tall.image_box = {10, 100, 60, 125.5};  // 25.5 px: FP
  s.results = {kobj(0, 4, "Car", 0, 20, 1.0), small, tall};
  const auto r = run(s);
  EXPECT_EQ(r.best.tracker_ignored, 1);
  EXPECT_EQ(r.best.fp, 1);
}

TEST(Protocol, DontCareRegionIgnoresResultsMoreThanHalfInside) {
  auto s = test::make_sequence("0000", 1);
  auto dc = kobj(0, -1, "DontCare", -1000, -1000);
  dc.image_box = {0, 0, 100, 100};
  dc.box = {-1, -1, -1, -1000, -1000, -1000, -10};
  s.gt = {kobj(0, 1, "Car", 0, 20), dc, kobj(0, -1, "Car", 50, 20)};  // id -1 Car: dropped
  auto inside = kobj(0, 5, "Car", 30, 20, 1.0);
  inside.image_box = {40, 0, 140, 100};  // 60% inside: ignored
  auto half = kobj(0, 6, "Car", 40, 20, 1.0);
  half.image_box = {50, 0, 150, 100};  // exactly 50%: not ignored (> 0.5 needed)
  s.results = {kobj(0, 4, "Car", 0, 20, 1.0), inside, half};
  const auto r = run(s);
  EXPECT_EQ(r.best.tracker_ignored, 1);
  EXPECT_EQ(r.best.fp, 1);
  EXPECT_EQ(r.gt_total, 1);
}

TEST(Protocol, TruncatedAndOccludedGtAreIgnored) {
  auto s = test::make_sequence("0000", 1);
  auto trunc = kobj(0, 1, "Car", 0, 20);
  trunc.truncated = 1;
  auto occ3 = kobj(0, 2, "Car", 10, 20);
  occ3.occluded = 3;
  auto occ2 = kobj(0, 3, "Car", 20, 20);
  occ2.occluded = 2;
  s.gt = {trunc, occ3, occ2};
  const auto r = run(s);
  EXPECT_EQ(r.best.ignored_fn, 2);
  EXPECT_EQ(r.best.fn, 1);
  EXPECT_EQ(r.best.gt_counted, 1);
  // A trajectory ignored in every appearance leaves the MT/ML denominator.
  EXPECT_EQ(r.best.gt_trajectories_ignored, 2);
  EXPECT_DOUBLE_EQ(r.best.ml, 1.0);
}

TEST(Protocol, MissingScoreFieldReadsAsMinusOne) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 10, 20)};
  s.results = {kobj(0, 5, "Car", 0, 20), kobj(0, 6, "Car", 10, 20, 0.5)};  // 17 fields: -1
  eval::EvalOptions o = test::options();
  o.record_matches = true;
  const auto r = eval::evaluate_class({s}, o);
  ASSERT_EQ(r.sequences[0].frames[0].tracker.size(), 2u);
  EXPECT_DOUBLE_EQ(r.sequences[0].frames[0].tracker[0].score, -1.0);
}

TEST(Protocol, ResultsBeyondTheFrameSlotsStillEnterTheTrackScore) {
  auto s = test::make_sequence("0000", 1);  // slots 0..1
  s.gt = {kobj(0, 1, "Car", 0, 20)};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(7, 5, "Car", 0, 20, 0.0)};
  eval::EvalOptions o = test::options();
  o.record_matches = true;
  const auto r = eval::evaluate_class({s}, o);
  EXPECT_EQ(r.best.tp, 1);
  EXPECT_EQ(r.best.tracker_boxes, 1);
  EXPECT_DOUBLE_EQ(r.sequences[0].frames[0].tracker[0].score, 0.5);
}

TEST(Protocol, MatchedFlagIsStickyAcrossPasses) {
  // G1 at x=0: track A (score 0.5) at x=0 (IoU 1) and track B (0.9) at x=0.2 with a
  // 20 px image box. G2, G3 matched by tracks C (0.95) and D (0.85).
  // Pass 0: G1-A; B is unmatched and small -> ignored. Matched scores 0.95, 0.85, 0.5,
  // Ngt 3 -> recall points (0.85, 0.025), (0.5, 0.05).
  // Pass 1 (>= 0.85): A is removed, G1-B matched -> B is flagged as matched.
  // Pass 2 (>= 0.5): G1-A again; B unmatched, small, but flagged -> an FP.
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 20, 20), kobj(0, 3, "Car", 40, 20)};
  auto b = kobj(0, 11, "Car", 0.2, 20, 0.9);
  b.image_box = {100, 100, 140, 120};
  s.results = {kobj(0, 10, "Car", 0, 20, 0.5), b, kobj(0, 12, "Car", 20, 20, 0.95), kobj(0, 13, "Car", 40, 20, 0.85)};
  const auto r = run(s);
  ASSERT_EQ(r.recall_points.size(), 2u);
  EXPECT_DOUBLE_EQ(r.recall_points[0].threshold, 0.85);
  EXPECT_EQ(r.recall_points[0].fp, 0);
  EXPECT_DOUBLE_EQ(r.recall_points[0].mota, 1.0);
  EXPECT_EQ(r.recall_points[1].fp, 1);
  EXPECT_EQ(r.recall_points[1].tracker_ignored, 0);
  EXPECT_NEAR(r.recall_points[1].mota, 1 - 1.0 / 3, 1e-12);
  EXPECT_NEAR(r.amota, (1 + (1 - 1.0 / 3)) / 40, 1e-12);
  EXPECT_DOUBLE_EQ(r.best_threshold, 0.85);
  EXPECT_EQ(r.best.fp, 0);
}

TEST(Protocol, ScoreReaveragingDriftRemovesTheTopTrack) {
  // Find (in plain double arithmetic here, independent of the evaluator) a score v for
  // which averaging 10 copies twice drifts down: a1 < a0.
  const int n = 10;
  double v = 0, a0 = 0;
  for (int k = 1; k < 200000 && v == 0; ++k) {
    const double c = 1.0 + k * 1e-3;
    double s = 0;
    for (int i = 0; i < n; ++i) s += c;
    const double x0 = s / n;
    s = 0;
    for (int i = 0; i < n; ++i) s += x0;
    if (s / n < x0) {
      v = c;
      a0 = x0;
    }
  }
  ASSERT_GT(v, 0) << "no drifting value found";
  // Track T (score v) matches GT 1 in frames 0-9; track U (0.5) matches GT 2 in frame 0.
  // Matched scores 10 x a0 and 0.5 with Ngt 11 -> every one is recorded: recall points
  // (a0, .025) ... (a0, .225), (0.5, .25). In pass 1 T re-averages below a0 and removes
  // itself: TP 0.
  auto s = test::make_sequence("0000", n);
  for (int f = 0; f < n; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    s.results.push_back(kobj(f, 7, "Car", 0, 20, v));
  }
  s.gt.push_back(kobj(0, 2, "Car", 20, 20));
  s.results.insert(s.results.begin() + 1, kobj(0, 8, "Car", 20, 20, 0.5));
  eval::EvalOptions o = test::options();
  const auto drift = eval::evaluate_class({s}, o);
  ASSERT_EQ(drift.recall_points.size(), 10u);
  EXPECT_DOUBLE_EQ(drift.recall_points[0].threshold, a0);
  EXPECT_EQ(drift.recall_points[0].tp, 0);
  o.reproduce_score_drift = false;
  const auto exact = eval::evaluate_class({s}, o);
  ASSERT_EQ(exact.recall_points.size(), 10u);
  EXPECT_EQ(exact.recall_points[0].tp, n);
}
