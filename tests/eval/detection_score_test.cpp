// Detection scoring on hand-made frames: gates per class, bands, occlusion, the confusion
// matrix with its clutter and background rows, box errors, and the stage scores from point
// labels.
#include "mot3d/eval/detection_score.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;

DetTruth obj(Category c, double x, double y, double l = 4, double w = 1.8, double h = 1.5, int occ = 0, double yaw = 0) {
  DetTruth t;
  t.category = c;
  t.box = {x, y, -1.0, l, w, h, yaw};
  t.occlusion = occ;
  return t;
}

Detection det(Category c, double x, double y, double l = 4, double w = 1.8, double h = 1.5, double yaw = 0) {
  Detection d;
  d.category = c;
  d.box = {x, y, -1.0, l, w, h, yaw};
  d.score = 0.5;
  return d;
}

TEST(DetectionScore, GatesPerClassAndBands) {
  const DetScoreConfig cfg;
  DetectionScore s = empty_score(cfg);
  // A car found 0.9 m off (inside 1.0 m), a pedestrian 0.6 m off (outside 0.5 m): one TP,
  // one FN and one FP for Pedestrian; a car at 30 m missed; a car detection at 45 m on nothing.
  score_frame({obj(Category::Car, 10, 0), obj(Category::Pedestrian, 15, 3, 0.6, 0.6, 1.7), obj(Category::Car, 30, 0)},
              {det(Category::Car, 10.9, 0), det(Category::Pedestrian, 15.6, 3, 0.6, 0.6, 1.7), det(Category::Car, 45, 0)}, cfg, s);
  const auto& car = s.by_range[0];
  ASSERT_EQ(car.size(), 3u);
  EXPECT_EQ(car[0].tp, 1);
  EXPECT_EQ(car[1].fn, 1);
  EXPECT_EQ(car[2].fp, 1);
  EXPECT_EQ(s.by_range[1][0].tp, 0);
  EXPECT_EQ(s.by_range[1][0].fn, 1);
  EXPECT_EQ(s.by_range[1][0].fp, 1);
  const PrCounts within40 = s.total(Category::Car, cfg.range_edges_m, 40);
  EXPECT_EQ(within40.tp, 1);
  EXPECT_EQ(within40.fn, 1);
  EXPECT_EQ(within40.fp, 0);
  EXPECT_DOUBLE_EQ(within40.recall(), 0.5);
  EXPECT_DOUBLE_EQ(within40.precision(), 1.0);
  EXPECT_NEAR(s.box[0].centre_m, 0.9, 1e-12);
}

TEST(DetectionScore, ClosestPairsFirstAndOneDetectionPerObject) {
  const DetScoreConfig cfg;
  DetectionScore s = empty_score(cfg);
  // Two cars 1.2 m apart; the detection between them at 0.5 / 0.7 m goes to the nearer,
  // the other car takes its own detection; a second detection on the same car is a FP.
  score_frame({obj(Category::Car, 10, 0), obj(Category::Car, 10, 1.2)},
              {det(Category::Car, 10, 0.5), det(Category::Car, 10, 1.3), det(Category::Car, 10.1, 1.3)}, cfg, s);
  EXPECT_EQ(s.by_range[0][0].tp, 2);
  EXPECT_EQ(s.by_range[0][0].fp, 1);
  EXPECT_EQ(s.by_range[0][0].fn, 0);
  EXPECT_NEAR(s.box[0].centre_m, 0.5 + 0.1, 1e-12);
}

TEST(DetectionScore, OccludedObjectsAreNeitherFoundNorMissed) {
  DetScoreConfig cfg;
  cfg.max_occlusion = 1;
  DetectionScore s = empty_score(cfg);
  score_frame({obj(Category::Car, 10, 0, 4, 1.8, 1.5, 2), obj(Category::Car, 20, 0, 4, 1.8, 1.5, 1)},
              {det(Category::Car, 10, 0), det(Category::Car, 20.2, 0)}, cfg, s);
  EXPECT_EQ(s.by_range[0][0].tp + s.by_range[0][1].tp, 1);
  EXPECT_EQ(s.by_range[0][0].fp + s.by_range[0][1].fp, 0);  // the detection on the hidden car is no FP
  EXPECT_EQ(s.by_range[0][0].fn + s.by_range[0][1].fn, 0);
  EXPECT_EQ(s.by_occlusion[0][1].tp, 1);
  EXPECT_EQ(s.by_occlusion[0][2].tp + s.by_occlusion[0][2].fn, 0);
}

TEST(DetectionScore, ConfusionRowsForOtherClassClutterAndBackground) {
  const DetScoreConfig cfg;
  DetectionScore s = empty_score(cfg);
  // A cyclist reported as a pedestrian, a pole (clutter) reported as a pedestrian, a wall
  // reported as a car 0.2 m beside its footprint, a car on empty road, a missed pedestrian.
  DetTruth wall = obj(Category::Unknown, 20, 8, 10, 0.3, 2.0);
  score_frame({obj(Category::Cyclist, 8, 2, 1.8, 0.6, 1.7), obj(Category::Unknown, 12, -5, 0.3, 0.3, 5), wall,
               obj(Category::Pedestrian, 25, -3, 0.6, 0.6, 1.7)},
              {det(Category::Pedestrian, 8.1, 2, 0.6, 0.6, 1.7), det(Category::Pedestrian, 12.2, -5, 0.6, 0.6, 1.7),
               det(Category::Car, 20, 8.35), det(Category::Car, 30, 0)},
              cfg, s);
  const int car = 0, ped = 1, cyc = 2;
  EXPECT_EQ(s.confusion[cyc][ped], 1);
  EXPECT_EQ(s.confusion[cyc][kConfusionMissed], 0);  // seen, as the wrong class
  EXPECT_EQ(s.confusion[kConfusionClutter][ped], 1);
  EXPECT_EQ(s.confusion[kConfusionClutter][car], 1);
  EXPECT_EQ(s.confusion[kConfusionBackground][car], 1);
  EXPECT_EQ(s.confusion[ped][kConfusionMissed], 1);
  EXPECT_EQ(s.by_range[cyc][0].fn, 1);
  EXPECT_EQ(s.by_range[ped][0].fp, 2);
}

TEST(DetectionScore, HeadingErrorIgnoresTheFrontAndScoresAdd) {
  const DetScoreConfig cfg;
  DetectionScore a = empty_score(cfg), b = empty_score(cfg);
  score_frame({obj(Category::Car, 10, 0, 4, 1.8, 1.5, 0, 0.1)}, {det(Category::Car, 10, 0, 3.5, 1.6, 1.4, 0.1 + kPi - 0.2)}, cfg, a);
  EXPECT_NEAR(a.box[0].heading_rad, 0.2, 1e-9);
  EXPECT_NEAR(a.box[0].length_m, 0.5, 1e-12);
  EXPECT_NEAR(a.box[0].width_m, 0.2, 1e-12);
  EXPECT_NEAR(a.box[0].height_m, 0.1, 1e-12);
  score_frame({obj(Category::Car, 10, 0)}, {}, cfg, b);
  a += b;
  EXPECT_EQ(a.frames, 2);
  EXPECT_EQ(a.by_range[0][0].tp, 1);
  EXPECT_EQ(a.by_range[0][0].fn, 1);
}

TEST(DetectionStages, PointLabelsGroundAndClusters) {
  // Two cars side by side and a pole; points: 10 on car 0, 10 on car 1, 4 on the pole, 3 on
  // the ground, 1 in the air.
  const std::vector<DetTruth> truth = {obj(Category::Car, 10, 0), obj(Category::Car, 10, 2.5),
                                       obj(Category::Unknown, 15, 3, 0.3, 0.3, 5)};
  std::vector<float> x, y, z;
  auto add = [&](double px, double py, double pz) { x.push_back(float(px)), y.push_back(float(py)), z.push_back(float(pz)); };
  for (int i = 0; i < 10; ++i) add(9 + 0.2 * i, 0.5, -1.0);      // car 0: points 0..9
  for (int i = 0; i < 10; ++i) add(9 + 0.2 * i, 2.0, -1.0);      // car 1: points 10..19
  for (int i = 0; i < 4; ++i) add(15, 3, -1.5 + i);              // pole: 20..23
  for (int i = 0; i < 3; ++i) add(5 + i, -4, -1.73);             // ground: 24..26
  add(5, -4, 1.0);                                               // nothing: 27
  const auto labels = label_points(x, y, z, truth, -1.73);
  ASSERT_EQ(labels.size(), 28u);
  EXPECT_EQ(labels[0], 0);
  EXPECT_EQ(labels[15], 1);
  EXPECT_EQ(labels[21], 2);
  EXPECT_EQ(labels[25], kGroundPoint);
  EXPECT_EQ(labels[27], kNoObject);

  std::vector<std::uint8_t> ground(28, 0);
  ground[0] = 1;   // one car point removed
  ground[24] = 1;  // two ground points left
  const GroundScore g = score_ground(labels, ground);
  EXPECT_EQ(g.object_points, 24);
  EXPECT_EQ(g.object_points_kept, 23);
  EXPECT_EQ(g.ground_points, 3);
  EXPECT_EQ(g.ground_points_left, 2);

  const DetScoreConfig cfg;
  // Car 0 split in two halves of 5; car 1 merged with the pole's 4 points (min_points 3).
  std::vector<std::vector<int>> clusters = {{0, 1, 2, 3, 4}, {5, 6, 7, 8, 9}, {10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23}};
  ClusterScore c = score_clusters(labels, clusters, truth, cfg, 3);
  EXPECT_EQ(c.objects, 2);  // the pole is clutter, not counted
  EXPECT_EQ(c.split, 1);
  EXPECT_EQ(c.merged, 1);
  EXPECT_EQ(c.unclustered, 0);
  // Nothing clustered: both cars unclustered.
  c = score_clusters(labels, {}, truth, cfg, 3);
  EXPECT_EQ(c.unclustered, 2);
}

TEST(DetectionStages, MissesAndFalsePositivesGetTheirCause) {
  // Truth: cars A (matched), B (split in three), E (merged with background points), a
  // pedestrian C (its cluster dropped), a cyclist F (reported as a pedestrian) and a pole D.
  const std::vector<DetTruth> truth = {obj(Category::Car, 10, 0),
                                       obj(Category::Car, 20, 0),
                                       obj(Category::Pedestrian, 15, 5, 0.6, 0.6, 1.7),
                                       obj(Category::Unknown, 12, -5, 0.3, 0.3, 4),
                                       obj(Category::Car, 5, 5),
                                       obj(Category::Cyclist, 8, -3, 1.8, 0.6, 1.7)};
  std::vector<int> labels;
  std::vector<std::vector<int>> clusters;
  auto add = [&](int label, int n, bool new_cluster = true) {
    if (new_cluster) clusters.emplace_back();
    for (int k = 0; k < n; ++k) clusters.back().push_back(static_cast<int>(labels.size())), labels.push_back(label);
  };
  std::vector<Detection> per;
  const Detection none;
  add(0, 10), per.push_back(det(Category::Car, 10.2, 0));             // A, found
  add(1, 4), per.push_back(det(Category::Car, 22.5, 0));              // B: a piece, misplaced
  add(1, 4), per.push_back(none);
  add(1, 4), per.push_back(none);
  add(2, 10), per.push_back(none);                                    // C dropped
  add(3, 10), per.push_back(det(Category::Pedestrian, 12, -5, 0.6, 0.6, 1.7));  // on the pole
  add(kNoObject, 5), per.push_back(det(Category::Car, 30, 10));       // on nothing
  add(4, 10), add(kNoObject, 12, false), per.push_back(det(Category::Car, 5, 7));  // E merged
  add(5, 10), per.push_back(det(Category::Pedestrian, 8, -3, 0.6, 0.6, 1.7));      // F as a pedestrian
  std::vector<int> dropped;
  const LossCounts l = attribute_losses(truth, labels, clusters, per, DetScoreConfig{}, &dropped);
  auto miss = [&](Category c, MissCause m) { return l.missed[static_cast<std::size_t>(c)][static_cast<std::size_t>(m)]; };
  auto fp = [&](Category c, FalseCause f) { return l.false_positives[static_cast<std::size_t>(c)][static_cast<std::size_t>(f)]; };
  EXPECT_EQ(miss(Category::Car, MissCause::Split), 1);
  EXPECT_EQ(miss(Category::Car, MissCause::Merged), 1);
  EXPECT_EQ(miss(Category::Pedestrian, MissCause::Dropped), 1);
  EXPECT_EQ(miss(Category::Cyclist, MissCause::WrongClass), 1);
  long missed = 0, false_positives = 0;
  for (const auto& row : l.missed)
    for (long v : row) missed += v;
  for (const auto& row : l.false_positives)
    for (long v : row) false_positives += v;
  EXPECT_EQ(missed, 4);  // A was found
  EXPECT_EQ(fp(Category::Car, FalseCause::SameClass), 1);
  EXPECT_EQ(fp(Category::Car, FalseCause::Nothing), 2);
  EXPECT_EQ(fp(Category::Pedestrian, FalseCause::Clutter), 1);
  EXPECT_EQ(fp(Category::Pedestrian, FalseCause::OtherClass), 1);
  EXPECT_EQ(false_positives, 5);
  EXPECT_EQ(dropped, (std::vector<int>{-1, -1, 4, -1, -1, -1}));

  // The same with the pedestrian's cluster found: no longer missed, no cluster to explain.
  per[4] = det(Category::Pedestrian, 15, 5, 0.6, 0.6, 1.7);
  const LossCounts m = attribute_losses(truth, labels, clusters, per, DetScoreConfig{}, &dropped);
  EXPECT_EQ(m.missed[static_cast<std::size_t>(Category::Pedestrian)][static_cast<std::size_t>(MissCause::Dropped)], 0);
  EXPECT_EQ(dropped[2], -1);
  EXPECT_THROW(attribute_losses(truth, labels, clusters, {}, DetScoreConfig{}), std::invalid_argument);
}

}  // namespace
}  // namespace mot3d::eval
