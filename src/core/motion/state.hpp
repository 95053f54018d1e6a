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

}  // namespace mot3d::motion
