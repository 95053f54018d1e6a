// Fixed-capacity state types: at most 8 states, so filters never touch the heap.
#pragma once

#include <Eigen/Core>

namespace mot3d::motion {

constexpr int kMaxStates = 8;
using StateVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;
using StateMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStates, kMaxStates>;

/// Measurement z = [x, y, z, yaw] (metres, radians); both models put these first.
enum MeasIndex { MX = 0, MY = 1, MZ = 2, MYAW = 3, MEAS_DIM = 4 };
using MeasVec = Eigen::Matrix<double, 4, 1>;
using MeasMat = Eigen::Matrix<double, 4, 4>;

/// x = [z, 0...], P = diag(R, 0...) for a state of `dim` entries whose first four are
/// the measurement; the models then set the variances of what is not measured.
inline void initialise_measured(const MeasVec& z, double sigma_xy, double sigma_z, double sigma_yaw, int dim,
                                StateVec& x, StateMat& P) {
  x = StateVec::Zero(dim);
  x.head<4>() = z;
  P = StateMat::Zero(dim, dim);
  P(MX, MX) = P(MY, MY) = sigma_xy * sigma_xy;
  P(MZ, MZ) = sigma_z * sigma_z;
  P(MYAW, MYAW) = sigma_yaw * sigma_yaw;
}

/// Random walk on the measured pose for model mismatch (detector centre jitter, slips):
/// variance grows with T (seconds). Both models hold the pose in the first four states.
inline void add_pose_random_walk(StateMat& Q, double position, double yaw, double T) {
  Q(MX, MX) += position * position * T;
  Q(MY, MY) += position * position * T;
  Q(MZ, MZ) += position * position * T;
  Q(MYAW, MYAW) += yaw * yaw * T;
}

}  // namespace mot3d::motion
