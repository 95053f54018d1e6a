// Affinity and confidence formulas against hand-computed values.
#include "affinity.hpp"
#include "association/association.hpp"
#include "mot3d/field_error.hpp"
#include "tracklet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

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

TEST(Confidence, AWindowForgetsEarlyPoorAssociations) {
  ClassConfig cfg;
  cfg.confidence_window = 10;
  Detection d;
  d.box = {0, 0, 0, 4, 2, 1.5, 0};
  Tracklet t(1, Category::Car, d, 0, 0.0, cfg, MotionModelKind::CV, 8);
  auto associate = [&t](double exp_affinity) {
    t.sum_exp_affinity += exp_affinity;
    t.recent_exp_affinity.push(exp_affinity);
    ++t.num_associated;
  };
  for (int i = 0; i < 3; ++i) associate(0.2);  // a car turning out of its space
  for (int i = 0; i < 6; ++i) associate(0.9);
  // L = 10 <= window: the paper's lifetime mean, birth counted.
  EXPECT_DOUBLE_EQ(tracklet_confidence(t, 0, 5.35, 10), tracklet_confidence(t.sum_exp_affinity, 10, 0, 5.35));
  for (int i = 0; i < 4; ++i) associate(0.9);
  const double lifetime = tracklet_confidence(t.sum_exp_affinity, t.num_associated, 2, 5.35);
  EXPECT_NEAR(lifetime, (3 * 0.2 + 10 * 0.9) / 14 * std::exp(-5.35 * 2 / 14.0), 1e-12);
  EXPECT_NEAR(tracklet_confidence(t, 2, 5.35, 10), 0.9 * std::exp(-5.35 * 2 / 14.0), 1e-12);
  EXPECT_DOUBLE_EQ(tracklet_confidence(t, 2, 5.35, 0), lifetime);  // 0: the whole life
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
  EXPECT_EQ(detection_affinity(t, shifted, R, true, cfg).overlap, 0.0);  // weight 0: the paper's affinity
  ClassConfig weighted = cfg;
  weighted.giou_weight = 2.0;
  EXPECT_NEAR(detection_affinity(t, same, R, true, weighted).overlap, 0.0, 1e-12);
  // 4 x 2 x 1.5 boxes 2 m apart along their length: IoU 1/3, hull = union -> GIoU 1/3.
  const AffinityTerms a = detection_affinity(t, shifted, R, true, weighted);
  EXPECT_NEAR(a.overlap, 2.0 * (1.0 / 3.0 - 1.0), 1e-9);
  EXPECT_NEAR(a.total(), a.position + a.size + a.overlap, 1e-15);
  EXPECT_DOUBLE_EQ(a.position, detection_affinity(t, shifted, R, true, cfg).position);
}

namespace {
ClassConfig giou_position(double scale, double min_giou) {
  ClassConfig cfg;
  cfg.position_affinity = PositionAffinity::Giou;
  cfg.position_giou_scale = scale;
  cfg.position_giou_min = min_giou;
  return cfg;
}
}  // namespace

TEST(Affinity, GiouPositionTermReplacesMahalanobis) {
  const ClassConfig cfg = giou_position(1.0, -0.5);
  const Tracklet t(1, Category::Car, det(0, 0), 0, 0.0, cfg, MotionModelKind::CV, 8);
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  // Same box: GIoU 1, position 0. 2 m along the length: GIoU 1/3 -> s * (1/3 - 1).
  EXPECT_NEAR(detection_affinity(t, det(0, 0), R, true, cfg).position, 0.0, 1e-12);
  const AffinityTerms shifted = detection_affinity(t, det(2, 0), R, true, cfg);
  EXPECT_NEAR(shifted.position, 1.0 / 3.0 - 1.0, 1e-9);
  EXPECT_EQ(shifted.overlap, 0.0);  // giou_weight 0: no extra term
  EXPECT_NEAR(detection_affinity(t, det(2, 0), R, true, giou_position(2.5, -0.5)).position, 2.5 * shifted.position, 1e-9);
  // Not the Mahalanobis value of the same pair.
  EXPECT_GT(std::abs(shifted.position - detection_affinity(t, det(2, 0), R, true, ClassConfig{}).position), 0.1);
  // Overlapping boxes (GIoU 1/7) score above barely disjoint ones (0.5 m gap: -1/17), those
  // above farther ones (2 m gap: -0.2); 12 m apart (-0.6) is below position_giou_min.
  const double overlapping = detection_affinity(t, det(3, 0), R, true, cfg).total();
  const double near_miss = detection_affinity(t, det(4.5, 0), R, true, cfg).total();
  const double disjoint = detection_affinity(t, det(6, 0), R, true, cfg).total();
  EXPECT_NEAR(overlapping, 1.0 / 7.0 - 1.0, 1e-9);
  EXPECT_NEAR(near_miss, -1.0 / 17.0 - 1.0, 1e-9);
  EXPECT_NEAR(disjoint, -0.2 - 1.0, 1e-9);
  EXPECT_GT(disjoint, cfg.gate_log_affinity);
  EXPECT_LE(detection_affinity(t, det(16, 0), R, true, cfg).total(), cfg.gate_log_affinity);
  // position_giou_min 0: only overlapping boxes pass.
  const ClassConfig overlap_only = giou_position(1.0, 0.0);
  EXPECT_GT(detection_affinity(t, det(3, 0), R, true, overlap_only).total(), overlap_only.gate_log_affinity);
  EXPECT_LE(detection_affinity(t, det(4.5, 0), R, true, overlap_only).total(), overlap_only.gate_log_affinity);
  // The affinity gate still applies to the sum: s 6.5, gate -6.5 -> GIoU > 0 needed too.
  const ClassConfig steep = giou_position(6.5, -1.0);
  EXPECT_GT(detection_affinity(t, det(3, 0), R, true, steep).total(), steep.gate_log_affinity);
  EXPECT_LE(detection_affinity(t, det(4.5, 0), R, true, steep).total(), steep.gate_log_affinity);
}

TEST(Affinity, GiouPreGateNeverRejectsAFeasiblePair) {
  // (scale, position_giou_min): the GIoU gate at -0.5, 0 and 0.5, then the affinity gate
  // binding instead (6.5: GIoU > 0; 4: GIoU > -0.625).
  for (const auto& [scale, min_giou] : std::vector<std::pair<double, double>>{{1, -0.5}, {1, 0}, {1, 0.5}, {6.5, -1}, {4, -1}}) {
    const ClassConfig cfg = giou_position(scale, min_giou);
    Tracklet t(1, Category::Car, det(0, 0, 0.4, 4.2, 1.8, 1.6), 0, 0.0, cfg, MotionModelKind::CV, 8);
    const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
    std::vector<Detection> dets;
    for (double dx = -60; dx <= 60; dx += 0.75)  // metres
      for (double dy = -60; dy <= 60; dy += 0.75) dets.push_back(det(dx, dy, 0.5, 4.4, 1.9, 1.7));
    dets.push_back(det(0, 0, 0, 0.6, 0.5, 1.7));  // smaller detections widen nothing
    std::vector<const Detection*> ptrs;
    for (const Detection& d : dets) ptrs.push_back(&d);
    const double radius = candidate_radius(t, R, cfg, largest_extent(ptrs));
    EXPECT_TRUE(std::isfinite(radius));
    int feasible = 0, inside = 0;
    for (const Detection& d : dets) {
      const bool in = std::hypot(d.box.x, d.box.y) <= radius;
      inside += in;
      if (detection_affinity(t, d, R, true, cfg).total() > cfg.gate_log_affinity) {
        ++feasible;
        EXPECT_TRUE(in) << scale << " " << min_giou << ": " << d.box.x << " " << d.box.y;
      }
    }
    EXPECT_GT(feasible, 0) << scale << " " << min_giou;
    EXPECT_LT(inside, static_cast<int>(dets.size())) << scale << " " << min_giou;  // far pairs are excluded
  }
  // Neither gate can reject (GIoU > -1, s (GIoU - 1) > -6 > gate): nothing is excluded.
  const ClassConfig loose = giou_position(3.0, -1.0);
  const Tracklet t(1, Category::Car, det(0, 0), 0, 0.0, loose, MotionModelKind::CV, 8);
  EXPECT_TRUE(std::isinf(candidate_radius(t, motion::measurement_covariance(loose.measurement), loose, BoxExtent{})));
}

TEST(Affinity, GiouPositionConfigurationIsBounded) {
  auto field_of = [](const TrackerConfig& c) {
    try {
      validate(c);
    } catch (const FieldError& e) {
      return e.field();
    }
    return std::string("valid");
  };
  TrackerConfig c = kitti_preset();
  EXPECT_EQ(c.of(Category::Car).position_affinity, PositionAffinity::Mahalanobis);  // every preset
  c.of(Category::Car).position_affinity = PositionAffinity::Giou;
  EXPECT_EQ(field_of(c), "valid");
  for (const double bad : {0.0, -1.0, 101.0, std::nan("")}) {
    c.of(Category::Car).position_giou_scale = bad;
    EXPECT_EQ(field_of(c), "classes.Car.position_giou_scale") << bad;
  }
  c.of(Category::Car).position_giou_scale = 100;
  EXPECT_EQ(field_of(c), "valid");
  for (const double bad : {1.0, -1.01, std::nan("")}) {
    c.of(Category::Car).position_giou_min = bad;
    EXPECT_EQ(field_of(c), "classes.Car.position_giou_min") << bad;
  }
  c.of(Category::Car).position_giou_min = -1;
  EXPECT_EQ(field_of(c), "valid");
}

TEST(Affinity, FootprintGateIsHalfTheDiagonalPlusSpeedTimesElapsedTime) {
  ClassConfig cfg;
  cfg.motion = MotionModelKind::CV;
  Detection first = det(0, 0, 0, 0.8, 0.6, 1.7);  // half diagonal 0.5 m
  first.category = Category::Pedestrian;
  Tracklet t(1, Category::Pedestrian, first, 0, 0.0, cfg, MotionModelKind::CV, 8);
  t.predicted_dt = 0.2;  // seconds since its last association
  const motion::MeasMat R = motion::measurement_covariance(cfg.measurement);
  // Reach at 3 m/s: 0.5 + 3 * 0.2 = 1.1 m, in any direction.
  for (const double angle : {0.0, 0.7, 2.0, -2.5}) {
    const Detection in = det(1.09 * std::cos(angle), 1.09 * std::sin(angle), 0, 0.8, 0.6, 1.7);
    const Detection out = det(1.11 * std::cos(angle), 1.11 * std::sin(angle), 0, 0.8, 0.6, 1.7);
    EXPECT_FALSE(outside_footprint_gate(t, in, 3.0)) << angle;
    EXPECT_TRUE(outside_footprint_gate(t, out, 3.0)) << angle;
    EXPECT_FALSE(outside_footprint_gate(t, out, 0.0)) << "0 m/s: the gate is off";
    cfg.footprint_gate_speed = 3.0;
    EXPECT_EQ(detection_affinity(t, out, R, true, cfg).total(), -std::numeric_limits<double>::infinity());
    EXPECT_GT(detection_affinity(t, in, R, true, cfg).total(), -std::numeric_limits<double>::infinity());
    cfg.footprint_gate_speed = 0.0;
    EXPECT_GT(detection_affinity(t, out, R, true, cfg).total(), -std::numeric_limits<double>::infinity());
  }
  t.predicted_dt = 0.5;  // a longer gap reaches farther: 0.5 + 1.5 m
  EXPECT_FALSE(outside_footprint_gate(t, det(1.99, 0, 0, 0.8, 0.6, 1.7), 3.0));
  EXPECT_TRUE(outside_footprint_gate(t, det(2.01, 0, 0, 0.8, 0.6, 1.7), 3.0));
}

TEST(Affinity, FootprintGateSpeedIsBounded) {
  TrackerConfig c = ground_preset();
  c.of(Category::Cyclist).footprint_gate_speed = -1;
  try {
    validate(c);
    FAIL() << "a negative gate speed was accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field(), "classes.Cyclist.footprint_gate_speed");
  }
  c.of(Category::Cyclist).footprint_gate_speed = std::nan("");
  EXPECT_THROW(validate(c), FieldError);
  c.of(Category::Cyclist).footprint_gate_speed = 100;
  EXPECT_NO_THROW(validate(c));
}
