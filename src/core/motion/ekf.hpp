// Extended Kalman filter over either motion model, with z = [x, y, z, yaw] = H x,
// H = [I4 0]. Covariances are kept symmetric positive definite: Joseph-form update
// and explicit symmetrisation after every step.
#pragma once

#include "mot3d/config.hpp"
#include "motion/state.hpp"

namespace mot3d::motion {

/// R = diag(xy^2, xy^2, z^2, yaw^2).
MeasMat measurement_covariance(const MeasurementNoise& r);
/// R of a class for the model it runs: the seed models take theirs from ClassConfig::step.
MeasMat measurement_covariance(const ClassConfig& c, MotionModelKind kind);

/// z - z_pred with the yaw component wrapped to (-pi, pi] and, because detectors cannot
/// tell front from back, folded to [-pi/2, pi/2]: a detection facing backwards is read
/// as facing forwards, so it never drags the heading through pi.
MeasVec innovation(const MeasVec& z, const MeasVec& z_pred);

class Ekf {
 public:
  Ekf() = default;
  Ekf(MotionModelKind kind, const MeasVec& z, const ClassConfig& cfg);

  /// In place: x <- f(x, dt), P <- F P F' + Q(|dt|). dt in seconds, may be negative.
  /// The seed models ignore `q` and take round(|dt| / step_seconds) steps of their own noise
  /// (backwards: with the rates negated).
  void predict(double dt, const ProcessNoise& q);
  /// The state part of predict() only; P is left as it is.
  void predict_state(double dt, const ProcessNoise& q);
  Ekf predicted(double dt, const ProcessNoise& q) const {
    Ekf e = *this;
    e.predict(dt, q);
    return e;
  }
  /// Joseph-form update with measurement z and covariance R. The seed models first turn the
  /// heading by pi when the detection faces the other way, as the seed code does.
  void update(const MeasVec& z, const MeasMat& R);
  /// Joseph-form update with a measured planar velocity (m/s, ground frame) of standard
  /// deviation `sigma` per axis: h(x) = velocity_xy(), linearised for CTRV
  /// (d/dv = heading, d/dyaw = v x heading normal). A sequential update after update(),
  /// which is exact for independent noise. The seed models ignore it (their code has none).
  void update_velocity(const Eigen::Vector2d& v, double sigma);
  /// The rate part of the state (everything after x, y, z, yaw), in the model's units.
  StateVec rates() const { return x_.tail(x_.size() - 4); }
  void set_rates(const StateVec& r) { x_.tail(x_.size() - 4) = r; }

  MeasVec measurement() const { return x_.head<4>(); }
  /// Innovation covariance H P H' + R.
  MeasMat innovation_covariance(const MeasMat& R) const { return P_.topLeftCorner<4, 4>() + R; }

  MotionModelKind kind() const { return kind_; }
  const StateVec& x() const { return x_; }
  const StateMat& P() const { return P_; }
  /// Ground speed in m/s and planar velocity (m/s, ground-plane frame).
  double speed() const;
  Eigen::Vector2d velocity_xy() const;
  /// Rigid planar transform of the estimate: rotate by `yaw` (radians) then translate.
  void transform(double yaw, const Eigen::Vector3d& translation);

 private:
  MotionModelKind kind_ = MotionModelKind::CTRV;
  StepNoise step_;  // seed models only
  StateVec x_;
  StateMat P_;
};

}  // namespace mot3d::motion
