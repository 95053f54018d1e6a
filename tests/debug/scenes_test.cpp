// Scripted scenes whose failures are known in advance, run through the real tracker,
// the evaluator and the failure finder: exactly those events, at those frames, with
// the right stage.
#include "scene.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/debug/trace_index.hpp"
#include "mot3d/eval.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace mot3d;
using namespace mot3d::test;

namespace {

// The reported track nearest (< 1 m) to each object, per frame, from the tracker's own
// FrameResults: an independent view of what happened.
std::map<int, std::map<int, std::int64_t>> nearest_ids(const Scene& sc, const SceneRun& r) {
  std::map<int, std::map<int, std::int64_t>> out;  // gt -> frame -> id
  for (std::size_t f = 0; f < sc.frames.size(); ++f)
    for (const SceneObject& o : sc.frames[f]) {
      double best = 1.0;
      for (const TrackReport& t : r.frames[f].tracks)
        if (t.reported && std::hypot(t.box.x - o.box.x, t.box.y - o.box.y) < best) {
          best = std::hypot(t.box.x - o.box.x, t.box.y - o.box.y);
          out[o.gt_id][static_cast<int>(f)] = t.id;
        }
    }
  return out;
}

std::vector<const debug::FailureEvent*> of_kind(const debug::FailureReport& rep, debug::FailureKind k) {
  std::vector<const debug::FailureEvent*> out;
  for (const auto& e : rep.events)
    if (e.kind == k) out.push_back(&e);
  return out;
}

// The evaluator's own totals, to compare with the report's.
eval::ClearMot evaluator_counts(const SceneRun& r, Category c, double iou) {
  eval::KittiEvalRequest q;
  q.gt_dir = r.gt;
  q.results_dir = r.results;
  q.categories = {c};
  q.iou_threshold = iou;
  q.compute_hota = false;
  return eval::evaluate_kitti(q).classes.at(0).best;
}

void expect_counts_match(const debug::FailureReport& rep, const SceneRun& r, Category c, double iou) {
  const eval::ClearMot m = evaluator_counts(r, c, iou);
  EXPECT_EQ(rep.id_switches, m.ids);
  EXPECT_EQ(rep.fragmentations, m.frag);
  EXPECT_EQ(rep.false_positives, m.fp);
  EXPECT_EQ(rep.misses, m.fn);
  EXPECT_TRUE(rep.warnings.empty()) << rep.warnings.front();
}

}  // namespace

TEST(FailureScenes, PedestriansThatTurnBackSwapIdsInTheLocalStage) {
  // Two pedestrians run towards each other (4 m/s, 0.6 m apart sideways), meet at
  // t = 2 s and both turn back. The constant-velocity tracks carry on across, so each
  // track takes the other pedestrian's detection: a swap decided in the local stage.
  Scene sc;
  for (int f = 0; f < 40; ++f) {
    const double t = f * 0.1, tb = 2.0, v = 4.0;
    const double x = t < tb ? -8 + v * t : -8 + v * tb - v * (t - tb);
    sc.frames.push_back({{1, Category::Pedestrian, box_at(Category::Pedestrian, x, 0.3, t < tb ? 0 : kPi)},
                         {2, Category::Pedestrian, box_at(Category::Pedestrian, -x, -0.3, t < tb ? kPi : 0)}});
  }
  const SceneRun r = run_scene(sc, "swap");
  // The scene does swap: find the frame where each pedestrian's nearest track changes.
  const auto ids = nearest_ids(sc, r);
  const std::int64_t a = ids.at(1).at(10), b = ids.at(2).at(10);
  ASSERT_NE(a, b);
  int swap = -1;
  for (int f = 11; f < 40 && swap < 0; ++f)
    if (ids.at(1).count(f) && ids.at(1).at(f) == b) swap = f;
  ASSERT_GT(swap, 15) << "the scene no longer makes the tracker swap";
  ASSERT_EQ(ids.at(2).at(swap), a);
  ASSERT_EQ(ids.at(1).at(39), b);

  const double iou = 0.1;  // pedestrians: the filtered boxes lag the turn by ~0.2 m
  const auto rep = inspect_scene(r, Category::Pedestrian, iou);
  expect_counts_match(rep, r, Category::Pedestrian, iou);
  // Exactly: both pedestrians missed in frame 0 (newborn tracks are not reported), and
  // one ID switch each at the swap frame, blamed on the local stage.
  ASSERT_EQ(rep.events.size(), 4u) << debug::format_failures(rep);
  const auto ids_events = of_kind(rep, debug::FailureKind::IdSwitch);
  ASSERT_EQ(ids_events.size(), 2u);
  for (const auto* e : ids_events) {
    EXPECT_EQ(e->frame, swap);
    EXPECT_EQ(e->stage, debug::FailureStage::LocalWrongMatch) << e->explanation;
    EXPECT_EQ(e->decision_frame, swap);
    const std::int64_t before = e->gt_id == 1 ? a : b, after = e->gt_id == 1 ? b : a;
    EXPECT_EQ(e->track_ids, (std::vector<std::int64_t>{before, after}));
    EXPECT_EQ(e->run, 40 - swap);
  }
  for (const auto* e : of_kind(rep, debug::FailureKind::Miss)) EXPECT_EQ(e->frame, 0);
  // Identity errors come first.
  EXPECT_EQ(rep.events[0].kind, debug::FailureKind::IdSwitch);
}

TEST(FailureScenes, LongOcclusionTerminatesTheTrackAndANewOneFragmentsTheObject) {
  // A car is not detected in frames 20..34 (labelled, occlusion 2, so it counts). The
  // young track is terminated during the gap; frame 35's detection starts a new track,
  // reported from frame 36 on (newborn tracks are not reported).
  Scene sc;
  const int gap0 = 20, gap1 = 35;
  for (int f = 0; f < 60; ++f) {
    SceneObject o{1, Category::Car, box_at(Category::Car, 5 + 0.8 * f, 3.0)};
    o.detected = f < gap0 || f >= gap1;
    o.occluded = o.detected ? 0 : 2;
    sc.frames.push_back({o});
  }
  const SceneRun r = run_scene(sc, "occlusion");
  const auto ids = nearest_ids(sc, r);
  const std::int64_t first = ids.at(1).at(gap0 - 1), second = ids.at(1).at(59);
  ASSERT_NE(first, second);
  bool terminated = false;
  for (const auto& t : r.traces)
    for (const auto& d : t.decisions)
      terminated |= d.event == TraceEvent::Terminate && d.track_id == first && t.frame >= gap0 && t.frame < gap1;
  ASSERT_TRUE(terminated) << "the scene no longer makes the tracker terminate the track";

  const auto rep = inspect_scene(r, Category::Car);
  expect_counts_match(rep, r, Category::Car, 0.25);
  const auto frag = of_kind(rep, debug::FailureKind::Fragmentation);
  ASSERT_EQ(frag.size(), 1u) << debug::format_failures(rep);
  EXPECT_EQ(frag[0]->frame, gap1 + 1);
  EXPECT_EQ(frag[0]->stage, debug::FailureStage::TerminationBirth) << frag[0]->explanation;
  EXPECT_EQ(frag[0]->decision_frame, gap1);  // the birth
  EXPECT_EQ(frag[0]->track_ids, (std::vector<std::int64_t>{first, second}));
  EXPECT_TRUE(of_kind(rep, debug::FailureKind::IdSwitch).empty());
  EXPECT_TRUE(of_kind(rep, debug::FailureKind::FalsePositive).empty());
  // Misses: frame 0, the gap, and the new track's birth frame.
  const auto miss = of_kind(rep, debug::FailureKind::Miss);
  std::vector<int> frames;
  for (const auto* e : miss) frames.push_back(e->frame);
  std::sort(frames.begin(), frames.end());
  std::vector<int> expected = {0};
  for (int f = gap0; f <= gap1; ++f) expected.push_back(f);
  EXPECT_EQ(frames, expected);
  for (const auto* e : miss)
    if (e->frame > 0) {
      EXPECT_EQ(e->run, gap1 - gap0 + 1);
    }
  EXPECT_EQ(rep.events.size(), 1u + expected.size());
}

TEST(FailureScenes, CorrectGlobalExtensionAcrossAShortOcclusionIsNoFailure) {
  // Three undetected frames (labelled fully occluded: ignored); the track drops to low
  // confidence and the global stage extends it on reappearance. Same ID: nothing to
  // report but the frame-0 miss.
  Scene sc;
  for (int f = 0; f < 60; ++f) {
    SceneObject o{1, Category::Car, box_at(Category::Car, 5 + 0.8 * f, 3.0)};
    o.detected = f < 20 || f >= 23;
    o.occluded = o.detected ? 0 : 3;
    sc.frames.push_back({o});
  }
  const SceneRun r = run_scene(sc, "extension");
  bool extended = false;
  for (const auto& t : r.traces)
    for (const auto& d : t.decisions) extended |= t.frame == 23 && d.event == TraceEvent::Extend;
  ASSERT_TRUE(extended) << "the scene no longer exercises the global extension";
  const auto ids = nearest_ids(sc, r);
  ASSERT_EQ(ids.at(1).at(19), ids.at(1).at(59));

  const auto rep = inspect_scene(r, Category::Car);
  expect_counts_match(rep, r, Category::Car, 0.25);
  ASSERT_EQ(rep.events.size(), 1u) << debug::format_failures(rep);
  EXPECT_EQ(rep.events[0].kind, debug::FailureKind::Miss);
  EXPECT_EQ(rep.events[0].frame, 0);
}

TEST(FailureScenes, SameIdAfterCountedMissesIsAGapFragmentation) {
  // The same three-frame hole, but labelled as visible (counted): the evaluator counts
  // a FRAG although the ID is kept; the finder calls it a gap, not an identity error.
  Scene sc;
  for (int f = 0; f < 60; ++f) {
    SceneObject o{1, Category::Car, box_at(Category::Car, 5 + 0.8 * f, 3.0)};
    o.detected = f < 20 || f >= 23;
    sc.frames.push_back({o});
  }
  const SceneRun r = run_scene(sc, "gap");
  const auto rep = inspect_scene(r, Category::Car);
  expect_counts_match(rep, r, Category::Car, 0.25);
  const auto frag = of_kind(rep, debug::FailureKind::Fragmentation);
  ASSERT_EQ(frag.size(), 1u) << debug::format_failures(rep);
  EXPECT_EQ(frag[0]->frame, 23);
  EXPECT_EQ(frag[0]->stage, debug::FailureStage::Gap);
  EXPECT_EQ(of_kind(rep, debug::FailureKind::Miss).size(), 4u);  // frame 0 and 20..22
}
