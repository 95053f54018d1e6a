// The opt-in region filter of `mot3d eval` (EvalOptions::max_range_m, max_occlusion):
// objects beyond it are don't care for both sides; off by default (the KITTI protocol).
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

using namespace mot3d;
using mot3d::test::kobj;

namespace {

eval::ClassResult run(const eval::SequenceData& s, double max_range_m, int max_occlusion = 2) {
  auto o = test::options(Category::Car, 0.5);
  o.max_range_m = max_range_m;
  o.max_occlusion = max_occlusion;
  return eval::evaluate_class({s}, o);
}

// One car found at 20 m, one missed at 50 m, a false positive at 60 m and a car found at
// 45 m: x right, z forward (camera axes), so (30, 30) is 42.4 m away horizontally.
eval::SequenceData near_and_far() {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 0, 50), kobj(0, 3, "Car", 30, 30)};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(0, 6, "Car", -10, 59.2, 1.0), kobj(0, 7, "Car", 30, 30, 1.0)};
  return s;
}

}  // namespace

TEST(RegionFilter, OffByDefaultCountsEveryObject) {
  EXPECT_EQ(eval::EvalOptions{}.max_range_m, 0);
  EXPECT_EQ(eval::KittiEvalRequest{}.max_range_m, 0);
  EXPECT_EQ(eval::KittiEvalRequest{}.max_occlusion, 2);
  const auto r = run(near_and_far(), 0);
  EXPECT_EQ(r.best.tp, 2);
  EXPECT_EQ(r.best.fn, 1);
  EXPECT_EQ(r.best.fp, 1);
  EXPECT_EQ(r.best.gt_counted, 3);
}

TEST(RegionFilter, ObjectsBeyondTheRangeAreNeitherTruePositiveNorFalsePositiveNorMissed) {
  const auto r = run(near_and_far(), 40);
  EXPECT_EQ(r.best.fn, 0);              // the car at 50 m is don't care
  EXPECT_EQ(r.best.fp, 0);              // so is the result at 60 m
  EXPECT_EQ(r.best.gt_counted, 1);
  EXPECT_EQ(r.best.ignored_tp, 1);      // the found car at 42.4 m: matched, but ignored
  EXPECT_EQ(r.best.tracker_ignored, 1);
  EXPECT_DOUBLE_EQ(r.best.mota, 1.0);
  // Horizontal distance: the height (camera y) does not count, so (30, 30) stays beyond 42 m
  // and inside 43 m.
  EXPECT_EQ(run(near_and_far(), 43).best.gt_counted, 2);
}

TEST(RegionFilter, AResultJustBeyondMatchedToACarJustInsideIsATruePositive) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 39.8)};
  s.results = {kobj(0, 5, "Car", 0, 40.3, 1.0)};
  const auto r = run(s, 40);
  EXPECT_EQ(r.best.tp, 1);
  EXPECT_EQ(r.best.ignored_tp, 0);
  EXPECT_EQ(r.best.fp, 0);
  EXPECT_EQ(r.best.fn, 0);
}

TEST(RegionFilter, MaxOcclusionMakesOccludedGroundTruthDontCare) {
  auto s = test::make_sequence("0000", 1);
  auto hidden = kobj(0, 2, "Car", 10, 20);
  hidden.occluded = 1;
  s.gt = {kobj(0, 1, "Car", 0, 20), hidden};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(0, 6, "Car", 10, 20, 1.0)};
  EXPECT_EQ(run(s, 0, 0).best.ignored_tp, 1);
  EXPECT_EQ(run(s, 0, 0).best.gt_counted, 1);
  s.results.pop_back();  // the partly hidden car missed: an ignored FN at 0, an FN at 1
  EXPECT_EQ(run(s, 0, 0).best.fn, 0);
  EXPECT_EQ(run(s, 0, 1).best.fn, 1);
}

TEST(RegionFilter, NegativeOrInfiniteRangeIsRefused) {
  EXPECT_THROW(run(near_and_far(), -1), std::invalid_argument);
  EXPECT_THROW(run(near_and_far(), std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(RegionFilter, MaxBearingLeavesResultsBesideAndBehindTheCameraOut) {
  // A car found ahead, a car 50 degrees to the right (missed), a result beside the camera
  // (x 10, z 2: 79 degrees) and one behind it: with a 45 degree bearing, only the first counts.
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 12, 10)};
  s.results = {kobj(0, 5, "Car", 0, 20, 1.0), kobj(0, 6, "Car", 10, 2, 1.0), kobj(0, 7, "Car", -3, -8, 1.0)};
  auto o = test::options(Category::Car, 0.5);
  auto r = eval::evaluate_class({s}, o);
  EXPECT_EQ(r.best.fp, 2);
  EXPECT_EQ(r.best.fn, 1);
  o.max_bearing_deg = 45;
  r = eval::evaluate_class({s}, o);
  EXPECT_EQ(r.best.tp, 1);
  EXPECT_EQ(r.best.fp, 0);
  EXPECT_EQ(r.best.fn, 0);
  EXPECT_EQ(r.best.gt_counted, 1);
  EXPECT_DOUBLE_EQ(r.best.mota, 1.0);
  o.max_bearing_deg = 181;
  EXPECT_THROW(eval::evaluate_class({s}, o), std::invalid_argument);
}
