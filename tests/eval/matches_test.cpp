// The per-frame matches exposed for debuggers: who matched whom, IDS/FRAG/FP/miss marks.
#include "eval_test_util.hpp"

#include <gtest/gtest.h>

using namespace mot3d;
using mot3d::test::kobj;

TEST(FrameMatches, MarksSwitchesFragmentationsMissesAndFalsePositives) {
  // GT 1: tracks 100, 100, (miss), 101. GT 2: 200, 200, 201, 201. Track 300: FP in frame 0.
  auto s = test::make_sequence("0000", 4);
  for (int f = 0; f < 4; ++f) {
    s.gt.push_back(kobj(f, 1, "Car", 0, 20));
    s.gt.push_back(kobj(f, 2, "Car", 10, 20));
  }
  s.results = {kobj(0, 100, "Car", 0, 20, 1.0), kobj(0, 200, "Car", 10, 20, 1.0), kobj(0, 300, "Car", 40, 20, 1.0),
               kobj(1, 100, "Car", 0, 20, 1.0), kobj(1, 200, "Car", 10, 20, 1.0),
               kobj(2, 201, "Car", 10, 20, 1.0),
               kobj(3, 101, "Car", 0, 20, 1.0), kobj(3, 201, "Car", 10, 20, 1.0)};
  eval::EvalOptions o = test::options();
  o.record_matches = true;
  const auto r = eval::evaluate_class({s}, o);
  const auto& frames = r.sequences.at(0).frames;
  ASSERT_EQ(frames.size(), 5u);  // slots 0..4, the last empty
  // Frame 0: three results, 300 is a FP; GT objects index into SequenceData::gt.
  ASSERT_EQ(frames[0].tracker.size(), 3u);
  EXPECT_TRUE(frames[0].tracker[2].false_positive);
  EXPECT_EQ(frames[0].tracker[2].track_id, 300);
  EXPECT_EQ(frames[0].tracker[2].object, 2);
  ASSERT_EQ(frames[0].gt.size(), 2u);
  EXPECT_EQ(frames[0].gt[1].object, 1);
  EXPECT_EQ(frames[0].tracker[frames[0].gt[1].tracker].track_id, 200);
  EXPECT_EQ(frames[0].tracker[0].gt, 0);
  // Frame 2: GT 1 missed, GT 2 switches to 201 (IDS and FRAG).
  EXPECT_EQ(frames[2].gt[0].tracker, -1);
  EXPECT_FALSE(frames[2].gt[0].ignored);
  EXPECT_TRUE(frames[2].gt[1].id_switch);
  EXPECT_TRUE(frames[2].gt[1].fragmentation);
  // Frame 3: GT 1 resumes with another id after the gap: FRAG, no IDS.
  EXPECT_TRUE(frames[3].gt[0].fragmentation);
  EXPECT_FALSE(frames[3].gt[0].id_switch);
  EXPECT_NEAR(frames[3].gt[0].iou, 1.0, 1e-12);
  // Nothing else is marked.
  int ids = 0, frag = 0, fp = 0;
  for (const auto& f : frames) {
    for (const auto& g : f.gt) ids += g.id_switch, frag += g.fragmentation;
    for (const auto& t : f.tracker) fp += t.false_positive;
  }
  EXPECT_EQ(ids, r.best.ids);
  EXPECT_EQ(frag, r.best.frag);
  EXPECT_EQ(fp, r.best.fp);
}

TEST(FrameMatches, BelowThresholdAndIgnoredFlags) {
  auto s = test::make_sequence("0000", 1);
  s.gt = {kobj(0, 1, "Car", 0, 20), kobj(0, 2, "Car", 10, 20), kobj(0, 3, "Car", 20, 20)};
  auto small = kobj(0, 7, "Car", 40, 20, 0.9);
  small.image_box = {0, 0, 10, 10};
  // Matched scores 0.95, 0.9, 0.1 (Ngt 3): recall points (0.9, .025) and (0.1, .05).
  // At 0.9: TP 2, FN 1 -> MOTA 2/3; at 0.1: TP 3, FP 2 (tracks 9, 10) -> 1/3. The best
  // threshold 0.9 removes track 6, which sits on GT 2.
  s.results = {kobj(0, 5, "Car", 0, 20, 0.9), kobj(0, 6, "Car", 10, 20, 0.1), small,
               kobj(0, 8, "Car", 20, 20, 0.95), kobj(0, 9, "Car", 60, 20, 0.1), kobj(0, 10, "Car", 80, 20, 0.1)};
  eval::EvalOptions o = test::options();
  o.record_matches = true;
  const auto r = eval::evaluate_class({s}, o);
  const auto& t = r.sequences[0].frames[0].tracker;
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(r.best_threshold, 0.9);
  EXPECT_TRUE(t[1].below_threshold);
  EXPECT_FALSE(t[1].false_positive);
  EXPECT_TRUE(t[2].ignored);
  EXPECT_FALSE(t[2].false_positive);
  EXPECT_EQ(r.sequences[0].frames[0].gt[1].tracker, -1);
}
