#include "mot3d/eval/odometry_drift.hpp"

#include "mot3d/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mot3d::eval {

namespace {

// Pose b expressed in the frame of pose a (2D rigid, a^-1 * b).
EgoPose relative(const EgoPose& a, const EgoPose& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw), dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, b.z - a.z, wrap_angle(b.yaw - a.yaw)};
}

}  // namespace

OdometryDrift odometry_drift(const std::vector<EgoPose>& truth, const std::vector<EgoPose>& estimate) {
  if (truth.size() != estimate.size() || truth.size() < 2)
    throw std::invalid_argument("odometry drift: need as many estimated as true poses, at least 2");
  OdometryDrift d;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    if (k > 0) d.distance_m += std::hypot(truth[k].x - truth[k - 1].x, truth[k].y - truth[k - 1].y);
    const EgoPose t = relative(truth.front(), truth[k]), e = relative(estimate.front(), estimate[k]);
    const double err = std::hypot(t.x - e.x, t.y - e.y);
    d.max_translation_error_m = std::max(d.max_translation_error_m, err);
    if (k + 1 == truth.size()) {
      d.translation_error_m = err;
      d.heading_error_deg = std::abs(wrap_angle(t.yaw - e.yaw)) * 180 / kPi;
    }
  }
  if (d.distance_m < 1) throw std::invalid_argument("odometry drift: the true path is shorter than 1 m");
  d.translation_per_100m = d.translation_error_m * 100 / d.distance_m;
  d.heading_per_100m_deg = d.heading_error_deg * 100 / d.distance_m;
  return d;
}

}  // namespace mot3d::eval
