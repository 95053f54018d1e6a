// Constant velocity (paper eq. 14-15) for pedestrians.
// State x = [x, y, z, yaw, vx, vy, vz, yaw_rate]: metres, radians, m/s, rad/s.
#pragma once

#include "mot3d/config.hpp"
#include "motion/state.hpp"

namespace mot3d::motion {

struct Cv {
  enum Index { X = 0, Y, Z, YAW, VX, VY, VZ, YAW_RATE, DIM };

  static StateVec transition(const StateVec& x, double dt);
  static StateMat jacobian(const StateVec& x, double dt);
  /// Piecewise-constant white acceleration per axis (planar `accel`, vertical, yaw).
  static StateMat process_noise(const StateVec& x, double dt, const ProcessNoise& q);
  static void initialise(const MeasVec& z, const MeasurementNoise& r, const InitialUncertainty& p0,
                         StateVec& x, StateMat& P);
};

}  // namespace mot3d::motion
