// Affinity and confidence formulas against hand-computed values.
#include "affinity.hpp"
#include "association/association.hpp"
#include "tracklet.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mot3d;

namespace {
Detection det(double x, double y, double yaw = 0, double l = 4, double w = 2, double h = 1.5) {
  Detection d;
  d.category = Category::Car;
  d.box = {x, y, 0.5, l, w, h, yaw};
  d.score = 1;
  return d;
}
}  // namespace

TEST(Affinity, SizeTermIsTheProductOfRelativeDifferences) {
  // |4-5|/9 * |2-1|/3 * |1.5-1.5|/3 = 0 ; and a non-zero case.
  EXPECT_DOUBLE_EQ(size_affinity({4, 2, 1.5}, {5, 1, 1.5}), -0.0);
  EXPECT_NEAR(size_affinity({4, 2, 1.5}, {5, 1, 1.0}), -(1.0 / 9) * (1.0 / 3) * (0.5 / 2.5), 1e-15);
  EXPECT_DOUBLE_EQ(size_affinity({4, 2, 1.5}, {4, 2, 1.5}), -0.0);
}

TEST(Affinity, PositionTermIsMinusHalfMahalanobisSquared) {
  ClassConfig cfg;
  cfg.measurement = {0.5, 0.5, 0.5};
  motion::Ekf e(MotionModelKind::CV, motion::MeasVec(0, 0, 0, 0), cfg);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  // S = P0 (0.25 on x) + R (0.25) = 0.5 per axis: dx = 1 -> d^2 = 2 -> -1.
  EXPECT_NEAR(position_affinity(e, motion::MeasVec(1, 0, 0, 0), R), -1.0, 1e-12);
  EXPECT_NEAR(position_affinity(e, motion::MeasVec(0, 0, 0, 0), R), 0.0, 1e-15);
}

TEST(Affinity, PreGateNeverRejectsAFeasiblePair) {
  ClassConfig cfg;
  motion::Ekf e(MotionModelKind::CTRV, motion::MeasVec(0, 0, 0, 0.3), cfg);
  e.predict(0.7, cfg.process);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  for (double dx = -6; dx <= 6; dx += 0.25)
    for (double dy = -6; dy <= 6; dy += 0.25) {
      const double a = position_affinity(e, motion::MeasVec(e.x()(0) + dx, e.x()(1) + dy, e.x()(2), e.x()(3)), R);
      if (a > -6.5) {
        EXPECT_TRUE(may_pass_gate(e, R, dx, dy, -6.5)) << dx << " " << dy;
      }
    }
}

TEST(Confidence, PaperEquationTwo) {
  // L = 4 associated frames, 3 of them after birth with exp(affinity) 0.9, 0.8, 0.7,
  // W = 2 missed frames, beta = 5.35.
  const double c = tracklet_confidence(0.9 + 0.8 + 0.7, 4, 2, 5.35);
  EXPECT_NEAR(c, (2.4 / 4) * std::exp(-5.35 * 2 / 4), 1e-15);
  EXPECT_DOUBLE_EQ(tracklet_confidence(0, 1, 0, 5.35), 0.0);
  EXPECT_LE(tracklet_confidence(10, 4, 0, 1), 1.0);
}

TEST(Termination, PaperAndSeedCosts) {
  ClassConfig cfg;
  cfg.termination_constant = 0.6;
  EXPECT_NEAR(termination_cost(0.2, cfg, TerminationCost::Paper), -std::log(0.8), 1e-15);
  EXPECT_NEAR(termination_cost(0.2, cfg, TerminationCost::SeedCode), -std::log(0.4), 1e-15);
  EXPECT_NEAR(termination_cost(0.7, cfg, TerminationCost::SeedCode), -std::log(1e-20), 1e-9);
}

TEST(Tracklets, TimeCompatibilityAndTrackletAffinity) {
  ClassConfig cfg;
  Tracklet a(1, Category::Car, det(0, 0), 0, 0.0, cfg, MotionModelKind::CV, 8);
  Tracklet b(2, Category::Car, det(1, 0), 5, 0.5, cfg, MotionModelKind::CV, 8);
  Tracklet c(3, Category::Car, det(30, 0), 5, 0.5, cfg, MotionModelKind::CV, 8);
  EXPECT_TRUE(time_compatible(a, b));
  EXPECT_TRUE(time_compatible(b, a));
  Tracklet overlapping(4, Category::Car, det(1, 0), 0, 0.0, cfg, MotionModelKind::CV, 8);
  EXPECT_FALSE(time_compatible(a, overlapping));
  const AffinityTerms near = tracklet_affinity(a, b, cfg.process, true);
  const AffinityTerms far = tracklet_affinity(a, c, cfg.process, true);
  EXPECT_LE(near.total(), 0.0);
  EXPECT_GT(near.total(), far.total());
  // Symmetric in argument order.
  EXPECT_DOUBLE_EQ(tracklet_affinity(b, a, cfg.process, true).total(), near.total());
}

TEST(Affinity, GiouTermIsWeightedAndOffByDefault) {
  ClassConfig cfg;
  const Tracklet t(1, Category::Car, det(0, 0), 0, 0.0, cfg, MotionModelKind::CV, 8);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  const Detection same = det(0, 0), shifted = det(2, 0);
  EXPECT_EQ(detection_affinity(t, shifted, R, true).overlap, 0.0);  // weight 0: the paper's affinity
  EXPECT_NEAR(detection_affinity(t, same, R, true, SizeAffinityForm::Product, 2.0).overlap, 0.0, 1e-12);
  // 4 x 2 x 1.5 boxes 2 m apart along their length: IoU 1/3, hull = union -> GIoU 1/3.
  const AffinityTerms a = detection_affinity(t, shifted, R, true, SizeAffinityForm::Product, 2.0);
  EXPECT_NEAR(a.overlap, 2.0 * (1.0 / 3.0 - 1.0), 1e-9);
  EXPECT_NEAR(a.total(), a.position + a.size + a.overlap, 1e-15);
  EXPECT_DOUBLE_EQ(a.position, detection_affinity(t, shifted, R, true).position);
}
