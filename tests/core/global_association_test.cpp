// The global LAP [[A, B], [inf, C]] on hand-built tracklets.
#include "association/association.hpp"

#include <gtest/gtest.h>

using namespace mot3d;

namespace {

Detection car(double x, double y) {
  Detection d;
  d.category = Category::Car;
  d.box = {x, y, 0.8, 4.2, 1.8, 1.6, 0.0};
  d.score = 1;
  return d;
}

// A tracklet that drove along +x at 10 m/s from frame f0 to f1 (10 Hz).
Tracklet driven(std::int64_t id, double x0, int f0, int f1, const ClassConfig& cfg) {
  Tracklet t(id, Category::Car, car(x0, 0), f0, f0 * 0.1, cfg, MotionModelKind::CTRV, 16);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  for (int f = f0 + 1; f <= f1; ++f) {
    t.tail.predict(0.1, cfg.process);
    t.tail.update({x0 + (f - f0) * 1.0, 0, 0.8, 0}, R);
    t.tail_frame = f;
    t.tail_time = f * 0.1;
    ++t.num_associated;
    t.sum_exp_affinity += 0.9;
  }
  return t;
}

}  // namespace

TEST(GlobalAssociation, LowFragmentMergesIntoTheHighTrackletItContinues) {
  TrackerConfig tc = ground_preset();
  const ClassConfig& cfg = tc.of(Category::Car);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  Tracklet old_high = driven(1, 0.0, 0, 30, cfg);    // coasting since frame 30
  old_high.confidence = 0.6;
  Tracklet fragment = driven(7, 33.0, 33, 34, cfg);  // where old_high would be at 33
  fragment.confidence = 0.3;
  Tracklet stranger = driven(9, 80.0, 33, 34, cfg);  // far away
  stranger.confidence = 0.3;
  for (Tracklet* t : {&old_high, &fragment, &stranger}) t->predicted = t->tail.predicted(3.5 - t->tail_time, cfg.process);
  std::vector<Tracklet*> low{&fragment, &stranger}, high{&old_high};
  TraceMatrix trace;
  const GlobalDecisions g = global_association(low, high, {}, cfg, R, tc, &trace);
  ASSERT_EQ(g.merges.size(), 1u);
  EXPECT_EQ(g.merges[0].a, 0);  // fragment
  EXPECT_EQ(g.merges[0].b, 0);  // old_high
  ASSERT_EQ(g.terminations.size(), 1u);
  EXPECT_EQ(g.terminations[0], 1);  // the stranger has nothing: terminated
  EXPECT_EQ(trace.row_labels.size(), 2u);
  EXPECT_EQ(trace.col_labels.size(), 3u);
}

TEST(GlobalAssociation, LeftOverDetectionExtendsALowTrackletInsteadOfTerminatingIt) {
  TrackerConfig tc = ground_preset();
  const ClassConfig& cfg = tc.of(Category::Car);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  Tracklet t = driven(3, 0.0, 0, 10, cfg);
  t.confidence = 0.4;
  t.predicted = t.tail.predicted(0.1, cfg.process);
  const Detection near = car(11.0, 0.05), far = car(40, 0);
  std::vector<Tracklet*> low{&t};
  for (LapSolverKind solver : {LapSolverKind::Greedy, LapSolverKind::Hungarian}) {
    tc.solver = solver;
    const GlobalDecisions g = global_association(low, {}, {&far, &near}, cfg, R, tc, nullptr);
    ASSERT_EQ(g.extensions.size(), 1u);
    EXPECT_EQ(g.extensions[0].b, 1);
    EXPECT_TRUE(g.terminations.empty());
    ASSERT_EQ(g.births.size(), 1u);
    EXPECT_EQ(g.births[0], 0);
  }
}

TEST(GlobalAssociation, NoReidentificationAblationNeverMerges) {
  TrackerConfig tc = ground_preset();
  tc.ablation.reidentification = false;
  const ClassConfig& cfg = tc.of(Category::Car);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  Tracklet old_high = driven(1, 0.0, 0, 30, cfg);
  Tracklet fragment = driven(7, 33.0, 33, 34, cfg);
  fragment.confidence = 0.3;
  std::vector<Tracklet*> low{&fragment}, high{&old_high};
  const GlobalDecisions g = global_association(low, high, {}, cfg, R, tc, nullptr);
  EXPECT_TRUE(g.merges.empty());
  EXPECT_EQ(g.terminations.size(), 1u);
}
