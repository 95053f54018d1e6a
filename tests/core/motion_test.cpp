// Motion models: exact Jacobians (against central differences), the yaw-rate -> 0
// limit, and filters that keep covariances symmetric positive definite.
#include "mot3d/angles.hpp"
#include "motion/ctrv_model.hpp"
#include "motion/cv_model.hpp"
#include "motion/ekf.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <random>

using namespace mot3d;
using namespace mot3d::motion;

namespace {

template <class Model>
StateMat numeric_jacobian(const StateVec& x, double dt) {
  const int n = static_cast<int>(x.size());
  StateMat J(n, n);
  for (int k = 0; k < n; ++k) {
    const double h = 1e-6;
    StateVec a = x, b = x;
    a(k) += h;
    b(k) -= h;
    StateVec d = Model::transition(a, dt) - Model::transition(b, dt);
    d(3) = wrap_angle(d(3));
    J.col(k) = d / (2 * h);
  }
  return J;
}

StateVec ctrv_state(double yaw, double v, double w) {
  StateVec x(Ctrv::DIM);
  x << 3.0, -2.0, 0.5, yaw, v, w, 0.2;
  return x;
}

}  // namespace

TEST(Ctrv, JacobianMatchesNumericDifferentiation) {
  for (double w : {0.0, 1e-5, 9e-4, 1.1e-3, 0.3, -0.8, 2.0})
    for (double dt : {0.1, 0.5, -0.1, 2.0})
      for (double yaw : {0.0, 1.0, -2.5, 3.1}) {
        const StateVec x = ctrv_state(yaw, 7.0, w);
        const StateMat A = Ctrv::jacobian(x, dt);
        const StateMat N = numeric_jacobian<Ctrv>(x, dt);
        EXPECT_LT((A - N).cwiseAbs().maxCoeff(), 1e-5) << "w=" << w << " dt=" << dt << " yaw=" << yaw;
      }
}

TEST(Ctrv, ZeroTurnRateIsAStraightLine) {
  const StateVec x = ctrv_state(0.7, 10.0, 0.0);
  const StateVec y = Ctrv::transition(x, 0.5);
  EXPECT_NEAR(y(Ctrv::X), 3.0 + 5.0 * std::cos(0.7), 1e-12);
  EXPECT_NEAR(y(Ctrv::Y), -2.0 + 5.0 * std::sin(0.7), 1e-12);
  EXPECT_NEAR(y(Ctrv::Z), 0.5 + 0.1, 1e-12);
}

TEST(Ctrv, NoDiscontinuityAtTheSmallTurnThreshold) {
  // Just below and just above |w dt| = kSmallTurn the two branches must agree.
  const double dt = 1.0, eps = 1e-9;
  const StateVec xa = ctrv_state(0.4, 12.0, Ctrv::kSmallTurn - eps);
  const StateVec xb = ctrv_state(0.4, 12.0, Ctrv::kSmallTurn + eps);
  const StateVec a = Ctrv::transition(xa, dt), b = Ctrv::transition(xb, dt);
  // Apart from the legitimate first-order change J * dx, the branches must agree.
  const StateVec expected_change = Ctrv::jacobian(xa, dt) * (xb - xa);
  EXPECT_LT((b - a - expected_change).cwiseAbs().maxCoeff(), 1e-11);
  const StateMat Ja = Ctrv::jacobian(ctrv_state(0.4, 12.0, Ctrv::kSmallTurn - eps), dt);
  const StateMat Jb = Ctrv::jacobian(ctrv_state(0.4, 12.0, Ctrv::kSmallTurn + eps), dt);
  EXPECT_LT((Ja - Jb).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Ctrv, QuarterCircle) {
  // v = pi/2 m/s, w = pi/2 rad/s for 1 s from yaw 0: a quarter circle of radius 1 m.
  const StateVec y = Ctrv::transition(ctrv_state(0.0, kPi / 2, kPi / 2), 1.0);
  EXPECT_NEAR(y(Ctrv::X), 3.0 + 1.0, 1e-12);
  EXPECT_NEAR(y(Ctrv::Y), -2.0 + 1.0, 1e-12);
  EXPECT_NEAR(y(Ctrv::YAW), kPi / 2, 1e-12);
}

TEST(Ctrv, ForwardThenBackwardReturns) {
  const StateVec x = ctrv_state(2.9, 8.0, 0.6);
  const StateVec back = Ctrv::transition(Ctrv::transition(x, 1.3), -1.3);
  EXPECT_LT((back - x).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Cv, JacobianMatchesNumericDifferentiation) {
  StateVec x(Cv::DIM);
  x << 1, 2, 0.3, -3.0, 1.2, -0.4, 0.05, 0.3;
  for (double dt : {0.1, 1.0, -0.5}) {
    EXPECT_LT((Cv::jacobian(x, dt) - numeric_jacobian<Cv>(x, dt)).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Ekf, CovarianceStaysSymmetricPositiveDefinite) {
  ClassConfig cfg;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (MotionModelKind kind : {MotionModelKind::CTRV, MotionModelKind::CV}) {
    Ekf f(kind, MeasVec(0, 0, 0, 0.1), cfg);
    const MeasMat R = measurement_covariance(cfg.measurement);
    for (int i = 0; i < 500; ++i) {
      const double dt = (i % 50 == 0) ? 30.0 : 0.01 + 0.2 * std::abs(n(rng));  // variable, sometimes large
      f.predict(dt, cfg.process);
      f.update(MeasVec(i * 0.5 + n(rng), n(rng), 0.1 * n(rng), wrap_angle(0.1 + 3 * n(rng))), R);
      const StateMat& P = f.P();
      ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1 + P.cwiseAbs().maxCoeff()));
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(P)};
      ASSERT_GT(es.eigenvalues().minCoeff(), 0.0) << "step " << i;
      ASSERT_TRUE(f.x().allFinite());
      ASSERT_LE(std::abs(f.x()(3)), kPi);
    }
  }
}

TEST(Ekf, InnovationWrapsAndIgnoresBackwardsDetections) {
  // Wrapped across +-pi.
  MeasVec y = innovation(MeasVec(0, 0, 0, -kPi + 0.05), MeasVec(0, 0, 0, kPi - 0.05));
  EXPECT_NEAR(y(3), 0.1, 1e-12);
  // A detection facing backwards (pi away) reads as a small innovation.
  y = innovation(MeasVec(0, 0, 0, 0.3 + kPi), MeasVec(0, 0, 0, 0.25));
  EXPECT_NEAR(y(3), 0.05, 1e-12);
  EXPECT_LE(std::abs(innovation(MeasVec(0, 0, 0, 2.0), MeasVec(0, 0, 0, 0.0))(3)), kPi / 2);
}

TEST(Ekf, BackwardsDetectionDoesNotFlipHeading) {
  ClassConfig cfg;
  Ekf f(MotionModelKind::CTRV, MeasVec(0, 0, 0, 0.2), cfg);
  const MeasMat R = measurement_covariance(cfg.measurement);
  for (int i = 0; i < 5; ++i) {
    f.predict(0.1, cfg.process);
    f.update(MeasVec(0, 0, 0, wrap_angle(0.2 + kPi)), R);
  }
  EXPECT_NEAR(f.x()(3), 0.2, 0.05);
}

TEST(Ekf, TransformRoundTrip) {
  ClassConfig cfg;
  Ekf f(MotionModelKind::CV, MeasVec(4, 1, 0.3, 0.5), cfg);
  f.predict(0.5, cfg.process);
  Ekf g = f;
  g.transform(0.8, Eigen::Vector3d(10, -3, 1));
  EXPECT_NEAR(g.x()(3), wrap_angle(f.x()(3) + 0.8), 1e-12);
  // inverse transform: rotate by -0.8 the translated point
  const double c = std::cos(-0.8), s = std::sin(-0.8);
  g.transform(-0.8, Eigen::Vector3d(-(c * 10 - s * -3), -(s * 10 + c * -3), -1));
  EXPECT_LT((g.x() - f.x()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((g.P() - f.P()).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Ekf, VelocityMeasurementIsLearntAtOnceAndKeepsCovarianceSpd) {
  ClassConfig cfg;  // initial speed sigma 10 m/s: the velocity is unknown before the update
  const Eigen::Vector2d v(4.0, -3.0);  // m/s
  for (MotionModelKind kind : {MotionModelKind::CTRV, MotionModelKind::CV}) {
    // CTRV heading along the velocity: its v can carry it; CV holds vx, vy directly.
    Ekf f(kind, MeasVec(0, 0, 0, std::atan2(v.y(), v.x())), cfg);
    const Eigen::Vector2d before = f.velocity_xy();
    f.update_velocity(v, 0.2);
    EXPECT_LT((f.velocity_xy() - v).norm(), 0.05) << static_cast<int>(kind);
    EXPECT_GT((before - v).norm(), 4.9);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(f.P())};
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((f.P() - f.P().transpose()).cwiseAbs().maxCoeff(), 1e-12);
    // The prediction now moves the box: 0.5 s at (4, -3) m/s.
    f.predict(0.5, cfg.process);
    EXPECT_NEAR(f.x()(0), 2.0, 0.05);
    EXPECT_NEAR(f.x()(1), -1.5, 0.05);
  }
}

TEST(Ekf, SeedModelsIgnoreVelocityMeasurements) {
  ClassConfig cfg;
  Ekf f(MotionModelKind::SeedCv, MeasVec(0, 0, 0, 0.1), cfg);
  const StateVec x = f.x();
  f.update_velocity(Eigen::Vector2d(5, 5), 0.1);
  EXPECT_EQ(f.x(), x);
}
