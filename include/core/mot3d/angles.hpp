// Angle helpers (radians).
#pragma once

#include <cmath>

namespace mot3d {

constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi]. Finite input only.
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  a -= kPi;
  return a == -kPi ? kPi : a;
}

}  // namespace mot3d
