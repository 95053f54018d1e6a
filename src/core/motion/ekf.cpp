#include "motion/ekf.hpp"

#include "mot3d/angles.hpp"
#include "motion/ctrv_model.hpp"
#include "motion/cv_model.hpp"
#include "motion/seed_models.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace mot3d::motion {

MeasMat measurement_covariance(const MeasurementNoise& r) {
  MeasMat R = MeasMat::Zero();
  R(MX, MX) = R(MY, MY) = r.xy * r.xy;
  R(MZ, MZ) = r.z * r.z;
  R(MYAW, MYAW) = r.yaw * r.yaw;
  return R;
}

MeasMat measurement_covariance(const ClassConfig& c, MotionModelKind kind) {
  return is_seed(kind) ? seed_measurement_covariance(c.step) : measurement_covariance(c.measurement);
}

MeasVec innovation(const MeasVec& z, const MeasVec& z_pred) {
  MeasVec y = z - z_pred;
  double dyaw = wrap_angle(y(MYAW));
  if (dyaw > 0.5 * kPi) dyaw -= kPi;
  else if (dyaw < -0.5 * kPi) dyaw += kPi;
  y(MYAW) = dyaw;
  return y;
}

Ekf::Ekf(MotionModelKind kind, const MeasVec& z, const ClassConfig& cfg) : kind_(kind) {
  MeasVec z0 = z;
  z0(MYAW) = wrap_angle(z0(MYAW));
  if (is_seed(kind)) {
    step_ = cfg.step;
    seed_initialise(kind, z0, step_, x_, P_);
  } else if (kind == MotionModelKind::CTRV) {
    Ctrv::initialise(z0, cfg.measurement, cfg.initial, x_, P_);
  } else {
    Cv::initialise(z0, cfg.measurement, cfg.initial, x_, P_);
  }
}

void Ekf::predict(double dt, const ProcessNoise& q) {
  if (dt == 0) return;
  if (is_seed(kind_)) {
    const long steps = std::lround(std::abs(dt) / step_.step_seconds);
    if (dt < 0) set_rates(-rates());
    for (long i = 0; i < steps; ++i) seed_step(kind_, step_, x_, P_);
    if (dt < 0) set_rates(-rates());
    return;
  }
  StateMat F, Q;
  if (kind_ == MotionModelKind::CTRV) {
    F = Ctrv::jacobian(x_, dt);
    Q = Ctrv::process_noise(x_, dt, q);
    x_ = Ctrv::transition(x_, dt);
  } else {
    F = Cv::jacobian(x_, dt);
    Q = Cv::process_noise(x_, dt, q);
    x_ = Cv::transition(x_, dt);
  }
  P_ = F * P_ * F.transpose() + Q;
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

void Ekf::predict_state(double dt, const ProcessNoise& q) {
  if (dt == 0) return;
  if (!is_seed(kind_)) {
    const StateMat P = P_;
    predict(dt, q);
    P_ = P;
    return;
  }
  const long steps = std::lround(std::abs(dt) / step_.step_seconds);
  if (dt < 0) set_rates(-rates());
  for (long i = 0; i < steps; ++i) seed_step(kind_, step_, x_, P_, false);
  if (dt < 0) set_rates(-rates());
}

void Ekf::update(const MeasVec& z, const MeasMat& R) {
  const int n = static_cast<int>(x_.size());
  MeasVec y = innovation(z, measurement());
  if (is_seed(kind_)) {
    // The seed code, in its camera headings (in [-pi, pi)): turn the state by pi when the
    // detection faces the other way, then use the raw heading difference. Its attempt to
    // add 2 pi when that difference is >= 3 pi / 2 is undone by its own wrap, so such a
    // residual stays ~2 pi off; reproduced, as it moves its estimates.
    const double tz = seed_camera_yaw(z(MYAW));
    const double d = std::abs(tz - seed_camera_yaw(x_(MYAW)));
    if (d >= 0.5 * kPi && d <= 1.5 * kPi) x_(MYAW) = wrap_angle(x_(MYAW) + kPi);
    y(MYAW) = -(tz - seed_camera_yaw(x_(MYAW)));  // ground yaw = -camera yaw - pi/2
  }
  const MeasMat S = innovation_covariance(R);
  // K = P H' S^-1 via Cholesky of S (SPD).
  const Eigen::LLT<MeasMat> llt(S);
  const Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxStates, 4> PHt = P_.leftCols<4>();
  const Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxStates, 4> K =
      llt.solve(PHt.transpose()).transpose();
  x_ += K * y;
  x_(MYAW) = wrap_angle(x_(MYAW));
  StateMat IKH = StateMat::Identity(n, n);
  IKH.leftCols<4>() -= K;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

void Ekf::update_velocity(const Eigen::Vector2d& v, double sigma) {
  if (is_seed(kind_)) return;
  const int n = static_cast<int>(x_.size());
  Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates> H = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxStates>::Zero(2, n);
  if (kind_ == MotionModelKind::CTRV) {
    const double c = std::cos(x_(Ctrv::YAW)), s = std::sin(x_(Ctrv::YAW)), sp = x_(Ctrv::V);
    H(0, Ctrv::V) = c;
    H(1, Ctrv::V) = s;
    H(0, Ctrv::YAW) = -sp * s;
    H(1, Ctrv::YAW) = sp * c;
  } else {
    H(0, Cv::VX) = 1;
    H(1, Cv::VY) = 1;
  }
  const Eigen::Vector2d y = v - velocity_xy();
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * (sigma * sigma);
  const Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxStates, 2> PHt = P_ * H.transpose();
  const Eigen::Matrix2d S = H * PHt + R;
  const Eigen::LLT<Eigen::Matrix2d> llt(S);
  const Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxStates, 2> K = llt.solve(PHt.transpose()).transpose();
  x_ += K * y;
  x_(MYAW) = wrap_angle(x_(MYAW));
  const StateMat IKH = StateMat::Identity(n, n) - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

double Ekf::speed() const { return velocity_xy().norm(); }

Eigen::Vector2d Ekf::velocity_xy() const {
  if (kind_ == MotionModelKind::SeedCtrv) {  // forward rate, and the lateral part of the heading motion
    const double th = seed_camera_yaw(x_(MYAW));
    return Eigen::Vector2d(x_(SeedCtrv::FORWARD_RATE), -x_(SeedCtrv::V) * std::cos(th)) / step_.step_seconds;
  }
  if (kind_ == MotionModelKind::SeedCv) return Eigen::Vector2d(x_(SeedCv::VX), x_(SeedCv::VY)) / step_.step_seconds;
  if (kind_ == MotionModelKind::CTRV)
    return {x_(Ctrv::V) * std::cos(x_(Ctrv::YAW)), x_(Ctrv::V) * std::sin(x_(Ctrv::YAW))};
  return {x_(Cv::VX), x_(Cv::VY)};
}

void Ekf::transform(double yaw, const Eigen::Vector3d& t) {
  const int n = static_cast<int>(x_.size());
  const double c = std::cos(yaw), s = std::sin(yaw);
  StateMat T = StateMat::Identity(n, n);
  T(0, 0) = c;
  T(0, 1) = -s;
  T(1, 0) = s;
  T(1, 1) = c;
  // Planar velocity rotates too (the seed CTRV's forward and heading rates cannot: left as they are).
  if (kind_ == MotionModelKind::CV || kind_ == MotionModelKind::SeedCv) {
    T(Cv::VX, Cv::VX) = c;
    T(Cv::VX, Cv::VY) = -s;
    T(Cv::VY, Cv::VX) = s;
    T(Cv::VY, Cv::VY) = c;
  }
  x_ = (T * x_).eval();
  x_.head<3>() += t;
  x_(MYAW) = wrap_angle(x_(MYAW) + yaw);
  P_ = (T * P_ * T.transpose()).eval();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
}

}  // namespace mot3d::motion
