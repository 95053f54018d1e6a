// Detector-model statistics over many frames, against the configured values.
#include "mot3d/angles.hpp"
#include "mot3d/sim/detector.hpp"
#include "mot3d/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::sim {
namespace {

DetectorConfig config() {
  DetectorConfig d;
  auto& c = d.classes[0];  // Car
  c.p_max = 0.9;
  c.points_half = 20;
  c.min_points = 5;
  c.position_sigma = 0.05;
  c.position_sigma_per_m = 0.004;
  c.size_sigma_rel = 0.05;
  c.yaw_sigma = 0.02;
  c.yaw_sigma_per_m = 0.001;
  c.flip_probability = 0.05;
  c.false_positives_per_frame = 0;
  for (auto& k : d.classes) k.false_positives_per_frame = 0;
  return d;
}

TruthObservation car_at(double x, double y, int points) {
  TruthObservation t;
  t.box = {x, y, -0.98, 4, 1.8, 1.5, 0.3};
  t.category = Category::Car;
  t.points = points;
  t.actor = 0;
  return t;
}

const CameraConfig kCam{};

TEST(Detector, MissRateFollowsPointCount) {
  const auto cfg = config();
  for (int points : {4, 10, 20, 60}) {
    Rng rng(static_cast<std::uint64_t>(points));
    const int n = 20000;
    int hits = 0;
    for (int i = 0; i < n; ++i) hits += !detect(cfg, kCam, -1.73, {car_at(20, 0, points)}, rng).empty();
    // p_max * n^2 / (n^2 + half^2), zero below min_points (5).
    const double p = points < 5 ? 0.0 : 0.9 * points * points / (points * points + 400.0);
    const double sd = std::sqrt(std::max(p * (1 - p), 1e-4) / n);
    EXPECT_NEAR(static_cast<double>(hits) / n, p, 4 * sd + 1e-9) << points << " points";
  }
}

TEST(Detector, NoiseGrowsWithRangeAsConfigured) {
  auto cfg = config();
  cfg.classes[0].p_max = 1;
  for (double range : {10.0, 50.0}) {
    Rng rng(static_cast<std::uint64_t>(range));
    const double sigma = 0.05 + 0.004 * range, yaw_sigma = 0.02 + 0.001 * range;
    double sx = 0, sx2 = 0, sl2 = 0, sy2 = 0;
    int n = 0, flips = 0, unflipped = 0;
    for (int i = 0; i < 20000; ++i) {
      const auto d = detect(cfg, kCam, -1.73, {car_at(range, 0, 1000)}, rng);
      ASSERT_LE(d.size(), 1u);
      if (d.empty()) continue;  // p = 1e6 / (1e6 + 400): a rare miss
      const Box3D& b = d[0].detection.box;
      const double dx = b.x - range;
      sx += dx;
      sx2 += dx * dx;
      sl2 += (b.l / 4 - 1) * (b.l / 4 - 1);
      const double dyaw = wrap_angle(b.yaw - 0.3);
      if (std::abs(dyaw) > kPi / 2) {
        ++flips;
        EXPECT_TRUE(d[0].flipped);
      } else {
        sy2 += dyaw * dyaw;
        ++unflipped;
      }
      ++n;
    }
    // Relative tolerance 3 %: the std of a sample std over 20000 draws is 0.5 %.
    EXPECT_NEAR(sx / n, 0, 4 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sx2 / n), sigma, 0.03 * sigma);
    EXPECT_NEAR(std::sqrt(sl2 / n), 0.05, 0.03 * 0.05);
    EXPECT_NEAR(std::sqrt(sy2 / unflipped), yaw_sigma, 0.03 * yaw_sigma);
    EXPECT_NEAR(static_cast<double>(flips) / n, 0.05, 4 * std::sqrt(0.05 * 0.95 / n));
  }
}

TEST(Detector, FalsePositivesPoissonInsideFieldOfView) {
  DetectorConfig cfg = config();
  cfg.classes[1].false_positives_per_frame = 0.7;  // Pedestrian
  cfg.fp_range_min = 10;
  cfg.fp_range_max = 30;
  Rng rng(77);
  const int frames = 20000;
  long count = 0;
  for (int i = 0; i < frames; ++i)
    for (const auto& d : detect(cfg, kCam, -1.73, {}, rng)) {
      ++count;
      EXPECT_EQ(d.actor, -1);
      EXPECT_EQ(d.detection.category, Category::Pedestrian);
      const double r = std::hypot(d.detection.box.x, d.detection.box.y);
      EXPECT_GE(r, 10 - 1e-9);
      EXPECT_LE(r, 30 + 1e-9);
      EXPECT_LE(std::abs(std::atan2(d.detection.box.y, d.detection.box.x)), kCam.fov / 2 + 1e-9);
      EXPECT_NEAR(d.detection.box.z - d.detection.box.h / 2, -1.73, 1e-9);  // on the ground
      EXPECT_GE(d.detection.score, cfg.classes[1].fp_score_min);
      EXPECT_LE(d.detection.score, cfg.classes[1].fp_score_max);
    }
  EXPECT_NEAR(static_cast<double>(count) / frames, 0.7, 4 * std::sqrt(0.7 / frames));
}

TEST(Detector, ScoreCorrelatesWithQuality) {
  auto cfg = config();
  cfg.classes[0].p_max = 1;
  cfg.classes[0].flip_probability = 0;
  Rng rng(5);
  // Denser objects score higher on average.
  auto mean_score = [&](int points) {
    double s = 0;
    int n = 0;
    for (int i = 0; i < 4000; ++i)
      for (const auto& d : detect(cfg, kCam, -1.73, {car_at(30, 0, points)}, rng)) s += d.detection.score, ++n;
    return s / n;
  };
  EXPECT_GT(mean_score(200), mean_score(30) + 0.1);
  // At fixed density, a larger position error means a lower score (negative correlation).
  cfg.classes[0].position_sigma = 0.3;
  double se = 0, ss = 0, see = 0, sss = 0, ses = 0;
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const auto d = detect(cfg, kCam, -1.73, {car_at(30, 0, 200)}, rng);
    if (d.empty()) continue;
    ++n;
    const Box3D& b = d[0].detection.box;
    const double e = std::sqrt((b.x - 30) * (b.x - 30) + b.y * b.y + (b.z + 0.98) * (b.z + 0.98));
    const double s = d[0].detection.score;
    se += e, ss += s, see += e * e, sss += s * s, ses += e * s;
  }
  const double cov = ses / n - se / n * ss / n;
  const double corr = cov / std::sqrt((see / n - se * se / n / n) * (sss / n - ss * ss / n / n));
  EXPECT_LT(corr, -0.5);
}

TEST(Detector, TrucksAndEmptyCategoriesAreNeverDetected) {
  EXPECT_FALSE(detected_category(ActorType::Truck).has_value());
  EXPECT_EQ(detected_category(ActorType::Cyclist), Category::Cyclist);
  auto t = car_at(10, 0, 500);
  t.category = Category::Unknown;
  Rng rng(1);
  EXPECT_TRUE(detect(config(), kCam, -1.73, {t}, rng).empty());
}

}  // namespace
}  // namespace mot3d::sim
