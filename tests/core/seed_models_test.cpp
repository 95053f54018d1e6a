// The seed code's filters (SeedCtrv / SeedCv): per-step motion in the seed code's camera
// axes, exposed in the ground frame; its heading update; covariances stay SPD.
#include "mot3d/angles.hpp"
#include "mot3d/config.hpp"
#include "motion/ekf.hpp"
#include "motion/seed_models.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

using namespace mot3d;
using namespace mot3d::motion;

namespace {

bool spd(const StateMat& P) {
  if ((P - P.transpose()).cwiseAbs().maxCoeff() > 1e-9) return false;
  const Eigen::MatrixXd m = P;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(m);
  return es.eigenvalues().minCoeff() > 0;
}

ClassConfig car() { return seed_preset().of(Category::Car); }

}  // namespace

TEST(SeedModels, CvMovesByItsRatePerStepInTheGroundFrame) {
  Ekf f(MotionModelKind::SeedCv, MeasVec(10, 2, 0.5, 0.3), seed_preset().of(Category::Pedestrian));
  StateVec r = f.rates();
  r << 0.2, -0.1, 0.0, 0.0;  // m and rad per step
  f.set_rates(r);
  f.predict(0.3, ProcessNoise{});  // 3 steps of 0.1 s
  EXPECT_NEAR(f.x()(0), 10.6, 1e-12);
  EXPECT_NEAR(f.x()(1), 1.7, 1e-12);
  EXPECT_NEAR(f.velocity_xy().x(), 2.0, 1e-12);  // m/s
  EXPECT_TRUE(spd(f.P()));
  f.predict(-0.3, ProcessNoise{});  // backwards: rates negated for the steps, then restored
  EXPECT_NEAR(f.x()(0), 10.0, 1e-12);
  EXPECT_NEAR(f.rates()(0), 0.2, 1e-12);
}

TEST(SeedModels, CtrvForwardMotionIsItsSeparateRateAndHeadingMotionIsLateralAndVertical) {
  // Heading 0 in the ground frame is camera ry = -pi/2: the heading speed moves camera x-y,
  // i.e. ground y and z; ground x (camera z) only moves with the forward rate.
  Ekf f(MotionModelKind::SeedCtrv, MeasVec(5, 0, 0, 0), car());
  StateVec r = f.rates();
  r << 1.0, 0.0, 0.5;  // v, yaw rate, forward rate (per step)
  f.set_rates(r);
  f.predict(0.1, ProcessNoise{});
  EXPECT_NEAR(f.x()(0), 5.5, 1e-12);
  EXPECT_NEAR(std::hypot(f.x()(1), f.x()(2)), 1.0, 1e-12);
  EXPECT_TRUE(spd(f.P()));
}

TEST(SeedModels, FirstStepCouplesForwardPositionToTheYawRateAsTheSeedCodeDoes) {
  Ekf f(MotionModelKind::SeedCtrv, MeasVec(20, 1, 0, 0.2), car());
  f.predict(0.1, ProcessNoise{});  // yaw rate exactly 0: the seed code's straight-line branch
  // Its Jacobian puts d(camera z)/d(yaw rate) = 1 there, so x and the yaw rate correlate.
  EXPECT_GT(std::abs(f.P()(SeedCtrv::X, SeedCtrv::YAW_RATE)), 1.0);
  EXPECT_NEAR(f.P()(SeedCtrv::YAW, SeedCtrv::YAW_RATE), 0.0, 1e-12);
  const double before = f.x()(SeedCtrv::YAW_RATE);
  f.update(MeasVec(19, 1, 0, 0.2), seed_measurement_covariance(car().step));
  EXPECT_NE(f.x()(SeedCtrv::YAW_RATE), before);  // a forward innovation moves the yaw rate
  EXPECT_TRUE(spd(f.P()));
}

TEST(SeedModels, UpdateTurnsTheHeadingWhenTheDetectionFacesTheOtherWay) {
  Ekf f(MotionModelKind::SeedCv, MeasVec(0, 0, 0, 0.1), seed_preset().of(Category::Pedestrian));
  f.update(MeasVec(0, 0, 0, 0.1 + kPi - 0.05), seed_measurement_covariance(seed_preset().of(Category::Pedestrian).step));
  // The state was turned by pi first, then pulled towards the detection: near pi + 0.1.
  EXPECT_LT(std::abs(wrap_angle(f.x()(MYAW) - (0.1 + kPi))), 0.06);
}

TEST(SeedModels, MeasurementCovarianceIsPermutedToTheGroundFrame) {
  StepNoise n;
  n.measurement = {1, 2, 3, 4};  // camera x, y, z, yaw
  const MeasMat R = seed_measurement_covariance(n);
  EXPECT_EQ(R(MX, MX), 3);  // ground x = camera z
  EXPECT_EQ(R(MY, MY), 1);  // ground y = -camera x
  EXPECT_EQ(R(MZ, MZ), 2);  // ground z = -camera y
  EXPECT_EQ(R(MYAW, MYAW), 4);
}
