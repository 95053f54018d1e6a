#include "mot3d/sim/detector.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/sim/random.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::sim {

Eigen::Vector3d typical_size(Category c) {
  switch (c) {
    case Category::Pedestrian: return {0.8, 0.6, 1.75};
    case Category::Cyclist: return {1.8, 0.6, 1.75};
    default: return {3.9, 1.6, 1.5};
  }
}

double detection_probability(const DetectorClassConfig& c, int points) {
  if (points < c.min_points || points <= 0) return 0;
  const double n2 = static_cast<double>(points) * points;
  return c.p_max * n2 / (n2 + c.points_half * c.points_half);
}

std::vector<SimDetection> detect(const DetectorConfig& config, const CameraConfig& camera,
                                 double ground_z, const std::vector<TruthObservation>& truth,
                                 Rng& rng) {
  std::vector<SimDetection> out;
  for (const auto& t : truth) {
    if (t.category == Category::Unknown) continue;
    const auto& c = config.of(t.category);
    // Every draw is made whether or not the object is detected, so that one object's
    // outcome does not shift the random numbers of the next.
    const double u_detect = rng.uniform();
    const double range = std::hypot(t.box.x, t.box.y);
    const double sp = c.position_sigma + c.position_sigma_per_m * range;
    const double dx = sp * rng.normal(), dy = sp * rng.normal(), dz = sp * rng.normal();
    const double fl = c.size_sigma_rel * rng.normal(), fw = c.size_sigma_rel * rng.normal(),
                 fh = c.size_sigma_rel * rng.normal();
    const double dyaw = (c.yaw_sigma + c.yaw_sigma_per_m * range) * rng.normal();
    const bool flipped = rng.bernoulli(c.flip_probability);
    const double score_noise = c.score_noise * rng.normal();
    if (!(u_detect < detection_probability(c, t.points))) continue;

    SimDetection d;
    d.actor = t.actor;
    d.flipped = flipped;
    Box3D& b = d.detection.box;
    b = t.box;
    b.x += dx;
    b.y += dy;
    b.z += dz;
    b.l = std::max(0.05, b.l * (1 + fl));
    b.w = std::max(0.05, b.w * (1 + fw));
    b.h = std::max(0.05, b.h * (1 + fh));
    b.yaw = wrap_angle(b.yaw + dyaw + (flipped ? kPi : 0.0));
    const double density = t.points / (t.points + c.points_half);
    const double accuracy = std::exp(-std::sqrt(dx * dx + dy * dy + dz * dz) / c.score_error_scale);
    d.detection.score = std::clamp(density * accuracy * (flipped ? 0.7 : 1.0) + score_noise, 0.01, 1.0);
    d.detection.category = t.category;
    out.push_back(d);
  }

  for (int k = 0; k < kNumCategories; ++k) {
    const auto cat = static_cast<Category>(k);
    const auto& c = config.of(cat);
    const int n = rng.poisson(c.false_positives_per_frame);
    for (int i = 0; i < n; ++i) {
      const double r = rng.uniform(config.fp_range_min, config.fp_range_max);
      const double az = rng.uniform(-0.5 * camera.fov, 0.5 * camera.fov);
      const Eigen::Vector3d size = typical_size(cat);
      SimDetection d;
      Box3D& b = d.detection.box;
      b.l = std::max(0.05, size.x() * (1 + c.size_sigma_rel * rng.normal()));
      b.w = std::max(0.05, size.y() * (1 + c.size_sigma_rel * rng.normal()));
      b.h = std::max(0.05, size.z() * (1 + c.size_sigma_rel * rng.normal()));
      b.x = r * std::cos(az);
      b.y = r * std::sin(az);
      b.z = ground_z + 0.5 * b.h;
      b.yaw = wrap_angle(rng.uniform(-kPi, kPi));
      d.detection.score = rng.uniform(c.fp_score_min, c.fp_score_max);
      d.detection.category = cat;
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace mot3d::sim
