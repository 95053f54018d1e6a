#include "motion/seed_models.hpp"

#include "mot3d/angles.hpp"

#include <cmath>

namespace mot3d::motion {

namespace {

constexpr double kNullTurn = 1e-5;  // radians per step below which the seed code drives straight

// camera = T * ground + offset (offset only on the heading: ry = -yaw - pi/2).
StateMat camera_from_ground(MotionModelKind kind) {
  const int n = state_dim(kind);
  StateMat T = StateMat::Zero(n, n);
  T(0, 1) = -1;  // x_cam = -y
  T(1, 2) = -1;  // y_cam = -z
  T(2, 0) = 1;   // z_cam = x
  T(3, 3) = -1;  // ry = -yaw (- pi/2)
  if (kind == MotionModelKind::SeedCtrv) {
    T(4, SeedCtrv::V) = 1;              // v
    T(5, SeedCtrv::FORWARD_RATE) = 1;   // dz_cam
    T(6, SeedCtrv::YAW_RATE) = -1;      // d ry
  } else {
    T(4, SeedCv::VY) = -1;
    T(5, SeedCv::VZ) = -1;
    T(6, SeedCv::VX) = 1;
    T(7, SeedCv::YAW_RATE) = -1;
  }
  return T;
}

double seed_wrap(double a) {  // [-pi, pi)
  while (a < -kPi) a += 2 * kPi;
  while (a >= kPi) a -= 2 * kPi;
  return a;
}

// Camera-axes step of the seed CTRV, state [x, y, z, ry, v, dz, dry]; F as that code
// linearises it, including its straight-line branch (dry ~ 0), where it couples z to dry
// and leaves ry independent of dry.
void ctrv_camera_step(StateVec& c, StateMat& F) {
  const double th = c(3), v = c(4), dz = c(5), w = c(6);
  F = StateMat::Identity(7, 7);
  if (std::abs(w) >= kNullTurn) {
    const double s = std::sin(th), co = std::cos(th), s1 = std::sin(th + w), c1 = std::cos(th + w);
    c(0) += (v / w) * (s1 - s);
    c(1) += (v / w) * (co - c1);
    F(0, 3) = v * (-co + c1) / w;
    F(0, 4) = (-s + s1) / w;
    F(0, 6) = v * c1 / w - v * (-s + s1) / (w * w);
    F(1, 3) = v * (-s + s1) / w;
    F(1, 4) = (co - c1) / w;
    F(1, 6) = v * s1 / w - v * (co - c1) / (w * w);
    F(2, 5) = 1;
    F(3, 6) = 1;
  } else {
    c(0) += v * std::cos(th);
    c(1) += v * std::sin(th);
    F(0, 3) = -v * std::sin(th);
    F(0, 4) = std::cos(th);
    F(1, 3) = v * std::cos(th);
    F(1, 4) = std::sin(th);
    F(2, 5) = 1;
    F(2, 6) = 1;
  }
  c(2) += dz;
  c(3) = seed_wrap(th + w);
}

}  // namespace

bool is_seed(MotionModelKind kind) { return kind == MotionModelKind::SeedCtrv || kind == MotionModelKind::SeedCv; }

int state_dim(MotionModelKind kind) {
  return kind == MotionModelKind::CTRV || kind == MotionModelKind::SeedCtrv ? 7 : 8;
}

double seed_camera_yaw(double ground_yaw) { return seed_wrap(-ground_yaw - 0.5 * kPi); }

void seed_step(MotionModelKind kind, const StepNoise& q, StateVec& x, StateMat& P, bool covariance) {
  const int n = state_dim(kind);
  const StateMat T = camera_from_ground(kind);
  StateVec c = T * x;
  c(3) = seed_camera_yaw(x(3));
  StateMat F, Q = StateMat::Zero(n, n);
  for (int i = 0; i < 4; ++i) Q(i, i) = q.process[static_cast<std::size_t>(i)];
  if (kind == MotionModelKind::SeedCtrv) {
    ctrv_camera_step(c, F);
    Q(4, 4) = q.process_speed;
    Q(5, 5) = q.process_rate[2];
    Q(6, 6) = q.process_rate[3];
  } else {
    F = StateMat::Identity(n, n);
    for (int i = 0; i < 4; ++i) F(i, 4 + i) = 1;
    c = (F * c).eval();
    c(3) = seed_wrap(c(3));
    for (int i = 0; i < 4; ++i) Q(4 + i, 4 + i) = q.process_rate[static_cast<std::size_t>(i)];
  }
  const StateMat Tt = T.transpose();  // T is a signed permutation: T^-1 = T'
  x = Tt * c;
  x(3) = wrap_angle(-c(3) - 0.5 * kPi);
  if (!covariance) return;
  P = Tt * (F * (T * P * Tt) * F.transpose() + Q) * T;
  P = 0.5 * (P + P.transpose()).eval();
}

void seed_initialise(MotionModelKind kind, const MeasVec& z, const StepNoise& q, StateVec& x, StateMat& P) {
  const int n = state_dim(kind);
  x = StateVec::Zero(n);
  x.head<4>() = z;
  StateMat Pc = StateMat::Identity(n, n) * q.initial_rate;
  for (int i = 0; i < 4; ++i) Pc(i, i) = q.initial[static_cast<std::size_t>(i)];
  const StateMat T = camera_from_ground(kind);
  P = T.transpose() * Pc * T;
}

MeasMat seed_measurement_covariance(const StepNoise& q) {
  MeasMat R = MeasMat::Zero();
  R(MX, MX) = q.measurement[2];  // ground x = camera z
  R(MY, MY) = q.measurement[0];  // ground y = -camera x
  R(MZ, MZ) = q.measurement[1];  // ground z = -camera y
  R(MYAW, MYAW) = q.measurement[3];
  return R;
}

}  // namespace mot3d::motion
