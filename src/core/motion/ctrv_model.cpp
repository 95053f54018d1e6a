#include "motion/ctrv_model.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d::motion {

namespace {

// S(theta, a) = (sin(theta + a) - sin(theta)) / a and C = (cos(theta) - cos(theta + a)) / a
// with their derivatives in a; Taylor forms for small a (the limit a -> 0 is cos, sin).
struct TurnTerms {
  double S, C, dS_da, dC_da;
};

TurnTerms turn_terms(double theta, double a) {
  const double s = std::sin(theta), c = std::cos(theta);
  TurnTerms t;
  if (std::abs(a) < Ctrv::kSmallTurn) {
    t.S = c - 0.5 * a * s - a * a * c / 6.0 + a * a * a * s / 24.0;
    t.C = s + 0.5 * a * c - a * a * s / 6.0 - a * a * a * c / 24.0;
    t.dS_da = -0.5 * s - a * c / 3.0 + a * a * s / 8.0;
    t.dC_da = 0.5 * c - a * s / 3.0 - a * a * c / 8.0;
  } else {
    const double s1 = std::sin(theta + a), c1 = std::cos(theta + a);
    t.S = (s1 - s) / a;
    t.C = (c - c1) / a;
    t.dS_da = (c1 - t.S) / a;
    t.dC_da = (s1 - t.C) / a;
  }
  return t;
}

}  // namespace

StateVec Ctrv::transition(const StateVec& x, double dt) {
  StateVec out = x;
  const double v = x(V), w = x(YAW_RATE);
  const TurnTerms t = turn_terms(x(YAW), w * dt);
  out(X) += v * dt * t.S;
  out(Y) += v * dt * t.C;
  out(Z) += x(VZ) * dt;
  out(YAW) = wrap_angle(x(YAW) + w * dt);
  return out;
}

StateMat Ctrv::jacobian(const StateVec& x, double dt) {
  StateMat F = StateMat::Identity(DIM, DIM);
  const double v = x(V), w = x(YAW_RATE);
  const TurnTerms t = turn_terms(x(YAW), w * dt);
  F(X, YAW) = -v * dt * t.C;  // dS/dtheta = -C
  F(X, V) = dt * t.S;
  F(X, YAW_RATE) = v * dt * dt * t.dS_da;
  F(Y, YAW) = v * dt * t.S;   // dC/dtheta = S
  F(Y, V) = dt * t.C;
  F(Y, YAW_RATE) = v * dt * dt * t.dC_da;
  F(Z, VZ) = dt;
  F(YAW, YAW_RATE) = dt;
  return F;
}

StateMat Ctrv::process_noise(const StateVec& x, double dt, const ProcessNoise& q) {
  const double T = std::abs(dt), T2 = T * T;
  const double c = std::cos(x(YAW)), s = std::sin(x(YAW));
  // Noise inputs: longitudinal acceleration a, yaw acceleration alpha, vertical accel az.
  Eigen::Matrix<double, DIM, 3> G = Eigen::Matrix<double, DIM, 3>::Zero();
  G(X, 0) = 0.5 * T2 * c;
  G(Y, 0) = 0.5 * T2 * s;
  G(V, 0) = T;
  G(YAW, 1) = 0.5 * T2;
  G(YAW_RATE, 1) = T;
  G(Z, 2) = 0.5 * T2;
  G(VZ, 2) = T;
  const Eigen::Vector3d var(q.accel * q.accel, q.yaw_accel * q.yaw_accel,
                            q.vertical_accel * q.vertical_accel);
  StateMat Q = G * var.asDiagonal() * G.transpose();
  add_pose_random_walk(Q, q.position, q.yaw, T);
  return Q;
}

void Ctrv::initialise(const MeasVec& z, const MeasurementNoise& r, const InitialUncertainty& p0,
                      StateVec& x, StateMat& P) {
  initialise_measured(z, r.xy, r.z, r.yaw, DIM, x, P);
  P(V, V) = p0.speed * p0.speed;
  P(YAW_RATE, YAW_RATE) = p0.yaw_rate * p0.yaw_rate;
  P(VZ, VZ) = p0.vertical * p0.vertical;
}

}  // namespace mot3d::motion
