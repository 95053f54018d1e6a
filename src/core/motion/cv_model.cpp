#include "motion/cv_model.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d::motion {

StateVec Cv::transition(const StateVec& x, double dt) {
  StateVec out = x;
  out(X) += x(VX) * dt;
  out(Y) += x(VY) * dt;
  out(Z) += x(VZ) * dt;
  out(YAW) = wrap_angle(x(YAW) + x(YAW_RATE) * dt);
  return out;
}

StateMat Cv::jacobian(const StateVec&, double dt) {
  StateMat F = StateMat::Identity(DIM, DIM);
  F(X, VX) = dt;
  F(Y, VY) = dt;
  F(Z, VZ) = dt;
  F(YAW, YAW_RATE) = dt;
  return F;
}

StateMat Cv::process_noise(const StateVec&, double dt, const ProcessNoise& q) {
  const double T = std::abs(dt);
  const double p = T * T * T * T / 4.0, pv = T * T * T / 2.0, vv = T * T;
  StateMat Q = StateMat::Zero(DIM, DIM);
  auto block = [&](int pos, int vel, double sigma) {
    const double s2 = sigma * sigma;
    Q(pos, pos) = p * s2;
    Q(pos, vel) = Q(vel, pos) = pv * s2;
    Q(vel, vel) = vv * s2;
  };
  block(X, VX, q.accel);
  block(Y, VY, q.accel);
  block(Z, VZ, q.vertical_accel);
  block(YAW, YAW_RATE, q.yaw_accel);
  add_pose_random_walk(Q, q.position, q.yaw, T);
  return Q;
}

void Cv::initialise(const MeasVec& z, const MeasurementNoise& r, const InitialUncertainty& p0,
                    StateVec& x, StateMat& P) {
  initialise_measured(z, r.xy, r.z, r.yaw, DIM, x, P);
  P(VX, VX) = P(VY, VY) = p0.speed * p0.speed;
  P(VZ, VZ) = p0.vertical * p0.vertical;
  P(YAW_RATE, YAW_RATE) = p0.yaw_rate * p0.yaw_rate;
}

}  // namespace mot3d::motion
