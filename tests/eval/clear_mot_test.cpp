// CLEAR MOT and the AB3DMOT integral metrics on tiny sequences worked out by hand.
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

using namespace mot3d;
using mot3d::test::kobj;

namespace {

// Two GT cars over 4 frames, 10 m apart; see the comments for the hand count.
eval::SequenceData two_cars() {
  auto s = test::make_sequence("0000", 4);
  for (int f = 0; f < 4; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    s.gt.push_back(kobj(f, 2, "Car", 10, 20));
  }
  // GT 1: track 100 in frames 0-1, missed in frame 2, track 101 in frame 3.
  // GT 2: track 200 in frames 0-1 (frame 0 shifted 1 m along its length: IoU 3/5),
  //       track 201 in frames 2-3.
  // Track 300: two boxes far from any GT (2 FP).
  s.results = {kobj(0, 100, "Car", 0, 20, 1.0), kobj(0, 200, "Car", 11, 20, 1.0), kobj(0, 300, "Car", 40, 20, 1.0),
               kobj(1, 100, "Car", 0, 20, 1.0), kobj(1, 200, "Car", 10, 20, 1.0), kobj(1, 300, "Car", 40, 20, 1.0),
               kobj(2, 201, "Car", 10, 20, 1.0),
               kobj(3, 101, "Car", 0, 20, 1.0), kobj(3, 201, "Car", 10, 20, 1.0)};
  return s;
}

}  // namespace

TEST(ClearMot, TwoCarsCountedByHand) {
  const auto r = eval::evaluate_class({two_cars()}, test::options(Category::Car, 0.5));
  const auto& b = r.best;
  // GT 1 m = [100, 100, -1, 101]: the change after the gap is no IDS (m[k-1] = -1) but
  // the final appearance counts a FRAG. GT 2 m = [200, 200, 201, 201]: IDS + FRAG at k = 2.
  EXPECT_EQ(b.tp, 7);
  EXPECT_EQ(b.fn, 1);
  EXPECT_EQ(b.fp, 2);
  EXPECT_EQ(b.ids, 1);
  EXPECT_EQ(b.frag, 2);
  EXPECT_EQ(b.gt_counted, 8);
  EXPECT_DOUBLE_EQ(b.mota, 1 - 4.0 / 8.0);
  EXPECT_NEAR(b.motp, (6 * 1.0 + 0.6) / 7, 1e-12);
  // GT 1 tracked 3/4 -> PT; GT 2 4/4 -> MT.
  EXPECT_DOUBLE_EQ(b.mt, 0.5);
  EXPECT_DOUBLE_EQ(b.pt, 0.5);
  EXPECT_DOUBLE_EQ(b.ml, 0.0);
  EXPECT_DOUBLE_EQ(b.recall, 7.0 / 8.0);
  EXPECT_DOUBLE_EQ(b.precision, 7.0 / 9.0);
  // All scores equal: all 7 matches give recall points 0, 0.025, ..., 0.15; the first is
  // dropped. Every pass is identical (MOTA 0.5; sMOTA clipped to 1 at r <= 0.15).
  ASSERT_EQ(r.recall_points.size(), 6u);
  EXPECT_DOUBLE_EQ(r.recall_points.back().recall_point, 0.15);
  EXPECT_NEAR(r.amota, 6 * 0.5 / 40, 1e-12);
  EXPECT_NEAR(r.samota, 6 * 1.0 / 40, 1e-12);
  EXPECT_NEAR(r.amotp, 6 * (6.6 / 7) / 40, 1e-12);
  // Four frame slots plus the empty fifth (the seqmap N is inclusive): FAR = 2 / 5.
  EXPECT_DOUBLE_EQ(b.far, 2.0 / 5.0);
}

TEST(ClearMot, RecallPointsFromDistinctTrackScores) {
  // Four GT in one frame, each matched by its own track (scores 0.9 .. 0.6), plus an
  // unmatched track with score 0.95. Ngt = 4, matched scores 0.9, 0.8, 0.7, 0.6:
  // recall points (0.9, 0) dropped, (0.8, 0.025), (0.7, 0.05), (0.6, 0.075).
  auto s = test::make_sequence("0001", 1);
  const double scores[4] = {0.9, 0.8, 0.7, 0.6};
  for (int i = 0; i < 4; ++i) {
    s.gt.push_back(kobj(0, i + 1, "Car", 10.0 * i, 20));
    s.results.push_back(kobj(0, 10 + i, "Car", 10.0 * i, 20, scores[i]));
  }
  s.results.push_back(kobj(0, 99, "Car", -30, 20, 0.95));
  const auto r = eval::evaluate_class({s}, test::options());
  ASSERT_EQ(r.recall_points.size(), 3u);
  EXPECT_DOUBLE_EQ(r.recall_points[0].threshold, 0.8);
  EXPECT_DOUBLE_EQ(r.recall_points[1].threshold, 0.7);
  EXPECT_DOUBLE_EQ(r.recall_points[2].threshold, 0.6);
  EXPECT_DOUBLE_EQ(r.recall_points[0].recall_point, 0.025);
  // Threshold 0.8 keeps tracks 0.95, 0.9, 0.8: TP 2, FP 1, FN 2 -> MOTA 1/4; 0.7 -> 1/2; 0.6 -> 3/4.
  EXPECT_EQ(r.recall_points[0].tp, 2);
  EXPECT_EQ(r.recall_points[0].fp, 1);
  EXPECT_EQ(r.recall_points[0].fn, 2);
  EXPECT_DOUBLE_EQ(r.recall_points[0].mota, 0.25);
  EXPECT_DOUBLE_EQ(r.recall_points[1].mota, 0.5);
  EXPECT_DOUBLE_EQ(r.recall_points[2].mota, 0.75);
  EXPECT_NEAR(r.amota, 1.5 / 40, 1e-12);
  EXPECT_NEAR(r.samota, 3.0 / 40, 1e-12);  // every sMOTA clips to 1 at these r
  EXPECT_DOUBLE_EQ(r.best_threshold, 0.6);
  EXPECT_DOUBLE_EQ(r.best.mota, 0.75);
  EXPECT_EQ(r.best.fp, 1);
}

TEST(ClearMot, SmotaBelowOneAtHighRecallPoint) {
  // 40 GT in 40 frames; one track matches 39 of them (frame 39 missed) and another puts
  // FPs in frames 38 and 39; all scores 1. Ngt = 40 and 39 matched scores: each is
  // recorded (c = 0, 0.025, ..., 0.95), the first dropped -> 38 points up to r = 0.95.
  // sMOTA(r) = 1 - (FN + FP + IDS - (1 - r) n) / (r n): at r = 0.95 it is
  // 1 - (3 - 2) / 38 = 37/38; at r = 0.925, 1 - (3 - 3) / 37 = 1.
  auto s = test::make_sequence("0002", 40);
  for (int f = 0; f < 40; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    if (f < 39) s.results.push_back(kobj(f, 7, "Car", 0, 20, 1.0));
    if (f >= 38) s.results.push_back(kobj(f, 8, "Car", 30, 20, 1.0));
  }
  const auto r = eval::evaluate_class({s}, test::options());
  ASSERT_EQ(r.recall_points.size(), 38u);
  EXPECT_NEAR(r.recall_points.back().recall_point, 0.95, 1e-12);
  EXPECT_NEAR(r.recall_points.back().smota, 37.0 / 38.0, 1e-9);
  EXPECT_NEAR(r.recall_points[36].smota, 1.0, 1e-9);
  EXPECT_NEAR(r.recall_points.front().smota, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.best.mota, 1 - 3.0 / 40);
  EXPECT_NEAR(r.samota, (37 + 37.0 / 38) / 40, 1e-9);
}

TEST(ClearMot, HungarianMaximisesMatchesThenIoU) {
  // Boxes 4 m long along x: a shift d gives IoU (4 - d) / (4 + d). GT A at x=0, GT B at
  // x=2. Track 1 at x=0.4: A 3.6/4.4, B 2.4/5.6 = 3/7. Track 2 at x=-1: A 3/5, B 1/7
  // (below 0.25). Greedy on IoU takes A-1 first and leaves B unmatched; the optimum
  // (most pairs) is A-2 + B-1.
  auto s = test::make_sequence("0003", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 2, 20)};
  s.results = {kobj(0, 10, "Car", 0.4, 20, 1.0), kobj(0, 20, "Car", -1, 20, 1.0)};
  const auto r = eval::evaluate_class({s}, test::options(Category::Car, 0.25));
  EXPECT_EQ(r.best.tp, 2);
  EXPECT_EQ(r.best.fp, 0);
  EXPECT_EQ(r.best.fn, 0);
  EXPECT_NEAR(r.best.motp, (3.0 / 5.0 + 3.0 / 7.0) / 2, 1e-12);
}

TEST(ClearMot, ThresholdIsInclusive) {
  // IoU exactly 1/3 (half-length shift) against thresholds on either side.
  auto s = test::make_sequence("0004", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20)};
  s.results = {kobj(0, 5, "Car", 2, 20, 1.0)};
  EXPECT_EQ(eval::evaluate_class({s}, test::options(Category::Car, 0.33)).best.tp, 1);
  EXPECT_EQ(eval::evaluate_class({s}, test::options(Category::Car, 0.34)).best.tp, 0);
}

TEST(ClearMot, RejectsBadOptionsAndDuplicateIds) {
  auto s = test::make_sequence("0005", 1);
  EXPECT_THROW(eval::evaluate_class({s}, test::options(Category::Car, 0.0)), std::invalid_argument);
  EXPECT_THROW(eval::evaluate_class({s}, test::options(Category::Car, 1.5)), std::invalid_argument);
  EXPECT_THROW(eval::evaluate_class({s}, test::options(Category::Unknown, 0.5)), std::invalid_argument);
  s.results = {kobj(0, 3, "Car", 0, 20, 1.0), kobj(0, 3, "Car", 10, 20, 1.0)};
  try {
    eval::evaluate_class({s}, test::options());
    FAIL() << "duplicate (frame, id) accepted";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("0005.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
  }
}

TEST(ClearMot, PreviousFrameMatchesKeptWithContinuityOption) {
  // GT car 1 in frames 0-2. Track 100 follows it shifted 1 m (IoU 3/5) in every frame;
  // track 101 sits exactly on it (IoU 1) from frame 1. Pure per-frame optimal matching
  // (the reference) switches to 101 at frame 1: one IDS. With CLEAR MOT continuity the
  // pair (1, 100) still passes the 0.5 threshold and is kept: no IDS, 101 is 2 FP.
  auto s = test::make_sequence("0009", 3);
  for (int f = 0; f < 3; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    s.results.push_back(kobj(f, 100, "Car", 1, 20, 1.0));
    if (f > 0) s.results.push_back(kobj(f, 101, "Car", 0, 20, 1.0));
  }
  auto opt = test::options(Category::Car, 0.5);
  const auto plain = eval::evaluate_class({s}, opt).best;
  EXPECT_EQ(plain.ids, 1);
  EXPECT_EQ(plain.fp, 2);  // 100 unmatched in frames 1 and 2
  EXPECT_NEAR(plain.motp, (0.6 + 1 + 1) / 3, 1e-12);
  opt.keep_previous_matches = true;
  const auto kept = eval::evaluate_class({s}, opt).best;
  EXPECT_EQ(kept.ids, 0);
  EXPECT_EQ(kept.fp, 2);
  EXPECT_EQ(kept.tp, 3);
  EXPECT_NEAR(kept.motp, 0.6, 1e-12);
}
