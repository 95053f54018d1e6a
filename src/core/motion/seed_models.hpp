// The seed paper's own filters, as its code runs them on KITTI: state kept in the seed
// code's camera axes (x right, y down, z forward, heading = rotation about y), one fixed step
// per frame, diagonal per-step noise. Here the state is exposed in the ground frame
// (x forward, y left, z up, yaw about z); the models convert at their boundary with a signed
// axis permutation, so F, Q and P stay exact images of the camera-axes ones.
#pragma once

#include "mot3d/config.hpp"
#include "motion/state.hpp"

namespace mot3d::motion {

/// Ground state [x, y, z, yaw, v, yaw_rate, forward_rate]: v drives the heading motion in the
/// camera x-y plane, forward_rate is the camera-z (ground x) velocity; rates per step.
struct SeedCtrv {
  enum Index { X = 0, Y, Z, YAW, V, YAW_RATE, FORWARD_RATE, DIM };
};
/// Ground state [x, y, z, yaw, vx, vy, vz, yaw_rate], rates per step.
struct SeedCv {
  enum Index { X = 0, Y, Z, YAW, VX, VY, VZ, YAW_RATE, DIM };
};

bool is_seed(MotionModelKind kind);
int state_dim(MotionModelKind kind);

/// One filter step forward in place: x <- f(x), P <- F P F' + Q (seed models only).
/// With `covariance` false only x moves.
void seed_step(MotionModelKind kind, const StepNoise& noise, StateVec& x, StateMat& P, bool covariance = true);
/// x = [z, 0...], P = P0 of `noise`, both in the ground frame.
void seed_initialise(MotionModelKind kind, const MeasVec& z, const StepNoise& noise, StateVec& x, StateMat& P);
/// R of `noise` in the ground frame.
MeasMat seed_measurement_covariance(const StepNoise& noise);
/// The heading as the seed code holds it: camera rotation about y, in [-pi, pi).
double seed_camera_yaw(double ground_yaw);

}  // namespace mot3d::motion
