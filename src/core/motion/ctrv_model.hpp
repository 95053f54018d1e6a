// Constant turn rate and velocity (paper eq. 12-13) for car-like classes.
// State x = [x, y, z, yaw, v, yaw_rate, vz]: metres, radians, m/s, rad/s, m/s.
#pragma once

#include "mot3d/config.hpp"
#include "motion/state.hpp"

namespace mot3d::motion {

struct Ctrv {
  enum Index { X = 0, Y, Z, YAW, V, YAW_RATE, VZ, DIM };

  /// Below this |yaw_rate * dt| (radians) the second-order limit form is used; the two
  /// branches agree to O(a^3), so there is no visible discontinuity.
  static constexpr double kSmallTurn = 1e-3;

  /// x(t + dt); dt may be negative (backward propagation of a tracklet head).
  static StateVec transition(const StateVec& x, double dt);
  /// d transition / d x, exact (both branches).
  static StateMat jacobian(const StateVec& x, double dt);
  /// Discrete process noise for |dt| from longitudinal/yaw/vertical accelerations.
  static StateMat process_noise(const StateVec& x, double dt, const ProcessNoise& q);
  /// State and covariance at birth from a measurement.
  static void initialise(const MeasVec& z, const MeasurementNoise& r, const InitialUncertainty& p0,
                         StateVec& x, StateMat& P);
};

}  // namespace mot3d::motion
