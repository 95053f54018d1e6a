// HOTA on hand-computed cases (TrackEval's definition with 3D IoU similarity).
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mot3d;
using mot3d::test::kobj;

namespace {
eval::SequenceData perfect_two_frames() {
  auto s = test::make_sequence("0000", 2);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(1, 1, "Car", 0, 20)};
  s.results = {kobj(0, 10, "Car", 0, 20, 1.0), kobj(1, 10, "Car", 0, 20, 1.0)};
  return s;
}
// One GT trajectory over 4 frames, tracked by id 10 in frames 0-1 and id 11 in 2-3.
eval::SequenceData split_track() {
  auto s = test::make_sequence("0001", 4);
  for (int f = 0; f < 4; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    s.results.push_back(kobj(f, f < 2 ? 10 : 11, "Car", 0, 20, 1.0));
  }
  return s;
}
}  // namespace

TEST(Hota, PerfectTrackingIsOne) {
  const auto r = eval::evaluate_class({perfect_two_frames()}, test::options());
  EXPECT_NEAR(r.hota.hota, 1.0, 1e-12);
  EXPECT_NEAR(r.hota.deta, 1.0, 1e-12);
  EXPECT_NEAR(r.hota.assa, 1.0, 1e-12);
  EXPECT_NEAR(r.hota.loca, 1.0, 1e-12);
}

TEST(Hota, SplitTrackHalvesAssociation) {
  // Every alpha: TP 4, FN 0, FP 0 -> DetA 1. Matches (1,10): 2 and (1,11): 2 with
  // |gt| = 4 and |trk| = 2 each: AssA = (2 * 2/(4+2-2) + 2 * 2/(4+2-2)) / 4 = 1/2.
  // HOTA = sqrt(1/2).
  const auto r = eval::evaluate_class({split_track()}, test::options());
  EXPECT_NEAR(r.hota.deta, 1.0, 1e-12);
  EXPECT_NEAR(r.hota.assa, 0.5, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.hota.assre, 0.5, 1e-12);  // 2 * 2/4 twice, over 4
  EXPECT_NEAR(r.hota.asspr, 1.0, 1e-12);  // 2 * 2/2 twice, over 4
}

TEST(Hota, SimilarityBelowAlphaIsNotAMatch) {
  // One GT, one result with IoU exactly 1/3 (half-length shift). Alphas 0.05 .. 0.30
  // (6 of 19) match: HOTA_a = 1; the other 13: TP 0, FN 1, FP 1 -> 0. HOTA = 6/19.
  // LocA_a = 1/3 where matched and 1 (TrackEval's 0/0 convention) elsewhere.
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20)};
  s.results = {kobj(0, 10, "Car", 2, 20, 1.0)};
  const auto r = eval::evaluate_class({s}, test::options(Category::Car, 0.25));
  EXPECT_NEAR(r.hota.hota, 6.0 / 19, 1e-12);
  EXPECT_NEAR(r.hota.deta, 6.0 / 19, 1e-12);
  EXPECT_NEAR(r.hota.loca, (6.0 / 3 + 13.0) / 19, 1e-12);
  EXPECT_EQ(r.hota.tp_a[5], 1);
  EXPECT_EQ(r.hota.tp_a[6], 0);
  EXPECT_EQ(r.hota.fp_a[6], 1);
}

TEST(Hota, FalsePositivesLowerDetA) {
  // Perfect two frames plus one extra result box: every alpha TP 2, FP 1 -> DetA 2/3,
  // AssA 1 -> HOTA sqrt(2/3).
  auto s = perfect_two_frames();
  s.results.push_back(kobj(1, 99, "Car", 30, 20, 1.0));
  const auto r = eval::evaluate_class({s}, test::options());
  EXPECT_NEAR(r.hota.deta, 2.0 / 3, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(2.0 / 3), 1e-12);
}

TEST(Hota, SequencesCombineWeightedByTruePositives) {
  // TP 2 (AssA 1) + TP 4 (AssA 1/2): AssA = (2 + 2) / 6, DetA 1.
  const auto r = eval::evaluate_class({perfect_two_frames(), split_track()}, test::options());
  EXPECT_NEAR(r.hota.assa, 4.0 / 6, 1e-12);
  EXPECT_NEAR(r.hota.hota, std::sqrt(4.0 / 6), 1e-12);
  ASSERT_EQ(r.sequences.size(), 2u);
  EXPECT_NEAR(r.sequences[1].hota.hota, std::sqrt(0.5), 1e-12);
}

TEST(Hota, IgnoredBoxesAreLeftOut) {
  // A Van GT matched by a Car result and a result in a DontCare region change nothing.
  auto s = perfect_two_frames();
  s.gt.insert(s.gt.begin() + 1, kobj(0, 2, "Van", 10, 20));
  s.results.insert(s.results.begin() + 1, kobj(0, 20, "Car", 10, 20, 1.0));
  auto small = kobj(1, 30, "Car", 30, 20, 1.0);
  small.image_box = {0, 0, 10, 10};
  s.results.push_back(small);
  const auto r = eval::evaluate_class({s}, test::options());
  EXPECT_NEAR(r.hota.hota, 1.0, 1e-12);
  EXPECT_EQ(r.hota.gt_dets, 2);
  EXPECT_EQ(r.hota.tracker_dets, 2);
}

TEST(Hota, AtBestThresholdDropsLowScoreTracks) {
  // A low-score FP track: all-box HOTA pays for it, the best-MOTA threshold removes it.
  auto s = perfect_two_frames();
  s.results.push_back(kobj(1, 99, "Car", 30, 20, 0.1));
  const auto r = eval::evaluate_class({s}, test::options());
  EXPECT_NEAR(r.hota.hota, std::sqrt(2.0 / 3), 1e-12);
  EXPECT_NEAR(r.hota_at_best.hota, 1.0, 1e-12);
}
