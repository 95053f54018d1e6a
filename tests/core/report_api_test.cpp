// The self-describing public API: TrackReport's named accessors against the motion
// models' state layouts, the covariance blocks, and Category::Unknown rejected.
#include "motion/ctrv_model.hpp"
#include "motion/cv_model.hpp"
#include "mot3d/names.hpp"
#include "mot3d/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace mot3d;

namespace {

TrackReport report_with(MotionModelKind model) {
  TrackReport r;
  r.motion = model;
  const int n = state_size(model);
  r.state = Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));  // 1, 2, 3, ...
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n);
  r.covariance = a * a.transpose() + Eigen::MatrixXd::Identity(n, n);  // SPD
  return r;
}

}  // namespace

TEST(StateLayout, IndicesAreTheMotionModels) {
  using motion::Ctrv;
  using motion::Cv;
  EXPECT_EQ(state_size(MotionModelKind::CTRV), Ctrv::DIM);
  EXPECT_EQ(state_size(MotionModelKind::CV), Cv::DIM);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::X), Ctrv::X);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::Yaw), Ctrv::YAW);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::V), Ctrv::V);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::YawRate), Ctrv::YAW_RATE);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::Vz), Ctrv::VZ);
  EXPECT_EQ(state_index(MotionModelKind::CTRV, StateField::Vx), -1);
  EXPECT_EQ(state_index(MotionModelKind::CV, StateField::Vx), Cv::VX);
  EXPECT_EQ(state_index(MotionModelKind::CV, StateField::Vy), Cv::VY);
  EXPECT_EQ(state_index(MotionModelKind::CV, StateField::Vz), Cv::VZ);
  EXPECT_EQ(state_index(MotionModelKind::CV, StateField::YawRate), Cv::YAW_RATE);
  EXPECT_EQ(state_index(MotionModelKind::CV, StateField::V), -1);
}

TEST(TrackReportAccessors, ReadTheStateOfEitherModel) {
  const TrackReport ctrv = report_with(MotionModelKind::CTRV);  // [x y z yaw v yaw_rate vz]
  EXPECT_EQ(ctrv.x(), 1);
  EXPECT_EQ(ctrv.y(), 2);
  EXPECT_EQ(ctrv.z(), 3);
  EXPECT_EQ(ctrv.yaw(), 4);
  EXPECT_EQ(ctrv.v(), 5);
  EXPECT_EQ(ctrv.yaw_rate(), 6);
  EXPECT_EQ(ctrv.vz(), 7);
  EXPECT_DOUBLE_EQ(ctrv.value(StateField::Vx), 5 * std::cos(4.0));
  const TrackReport cv = report_with(MotionModelKind::CV);  // [x y z yaw vx vy vz yaw_rate]
  EXPECT_EQ(cv.yaw(), 4);
  EXPECT_DOUBLE_EQ(cv.v(), std::hypot(5.0, 6.0));
  EXPECT_EQ(cv.vz(), 7);
  EXPECT_EQ(cv.yaw_rate(), 8);
}

TEST(TrackReportAccessors, CovarianceBlocksMatchTheLayout) {
  const TrackReport ctrv = report_with(MotionModelKind::CTRV);
  EXPECT_TRUE(ctrv.pose_covariance().isApprox(ctrv.covariance.topLeftCorner(4, 4)));
  const Eigen::MatrixXd vy = ctrv.covariance_of({StateField::V, StateField::YawRate});
  EXPECT_DOUBLE_EQ(vy(0, 0), ctrv.covariance(4, 4));
  EXPECT_DOUBLE_EQ(vy(0, 1), ctrv.covariance(4, 5));
  EXPECT_DOUBLE_EQ(vy(1, 1), ctrv.covariance(5, 5));
  // CV's speed is derived: var(v) = g P g^T with g = (vx, vy) / v.
  const TrackReport cv = report_with(MotionModelKind::CV);
  const double v = std::hypot(5.0, 6.0), gx = 5 / v, gy = 6 / v;
  const double want = gx * gx * cv.covariance(4, 4) + 2 * gx * gy * cv.covariance(4, 5) + gy * gy * cv.covariance(5, 5);
  EXPECT_NEAR(cv.covariance_of({StateField::V})(0, 0), want, 1e-12);
  EXPECT_DOUBLE_EQ(cv.covariance_of({StateField::YawRate})(0, 0), cv.covariance(7, 7));
}

TEST(TrackReportAccessors, TrackerFillsTheMotionModel) {
  TrackerConfig cfg = ground_preset();
  cfg.output.skip_newborn = false;
  Tracker tracker(cfg);
  Detection car, walker;
  car.category = Category::Car;
  car.box = {10, 2, 0.8, 4.2, 1.8, 1.6, 0.3};
  car.score = 5;
  walker.category = Category::Pedestrian;
  walker.box = {5, -3, 0.9, 0.7, 0.6, 1.75, -1.0};
  walker.score = 5;
  const FrameResult r = tracker.step(0, 0.0, {car, walker});
  ASSERT_EQ(r.tracks.size(), 2u);
  for (const TrackReport& t : r.tracks) {
    const bool is_car = t.category == Category::Car;
    EXPECT_EQ(t.motion, cfg.of(t.category).motion);
    EXPECT_EQ(t.state.size(), state_size(t.motion));
    EXPECT_NEAR(t.x(), is_car ? 10 : 5, 1e-9);
    EXPECT_NEAR(t.y(), is_car ? 2 : -3, 1e-9);
    EXPECT_NEAR(t.yaw(), is_car ? 0.3 : -1.0, 1e-9);
    EXPECT_NEAR(std::abs(t.v()), t.speed, 1e-12);
  }
  EXPECT_EQ(cfg.of(Category::Pedestrian).motion, MotionModelKind::CV);
  EXPECT_EQ(cfg.of(Category::Cyclist).motion, MotionModelKind::CV);  // as the preset documents
}

TEST(TrackerConfigOf, UnknownCategoryIsRejected) {
  TrackerConfig cfg = ground_preset();
  EXPECT_THROW(cfg.of(Category::Unknown), std::invalid_argument);
  const TrackerConfig& c = cfg;
  EXPECT_THROW(c.of(Category::Unknown), std::invalid_argument);
  EXPECT_NO_THROW(c.of(Category::Cyclist));
}

TEST(NameTables, RoundTripAndDisplayNames) {
  for (const auto& [name, value] : motion_model_names()) EXPECT_EQ(parse_name(motion_model_names(), name), value);
  EXPECT_EQ(parse_name(solver_names(), "hungarian"), LapSolverKind::Hungarian);
  EXPECT_FALSE(parse_name(solver_names(), "munkres").has_value());
  EXPECT_EQ(joined_names(score_names()), "detection, confidence, product, mean_detection");
  EXPECT_STREQ(to_string(TraceEvent::LocalMatch), "local_match");
  EXPECT_EQ(display_name(to_string(TraceEvent::LocalMatch)), "local match");
  EXPECT_STREQ(to_string(Category::Cyclist), "Cyclist");
  EXPECT_STREQ(to_string(Category::Unknown), "Unknown");
  EXPECT_EQ(category_from_string("pEdEsTrIaN"), Category::Pedestrian);
  EXPECT_EQ(category_from_string("Van"), Category::Unknown);
}
