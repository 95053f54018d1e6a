// Ray-caster geometry: hits at hand-computed ranges, occlusion, and the culled scan
// against a brute-force cast of every ray against every object.
#include "mot3d/sim/random.hpp"
#include "mot3d/sim/raycast.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mot3d::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

CastObject box(double x, double y, double z, double l, double w, double h, double yaw = 0) {
  CastObject o;
  o.x = x;
  o.y = y;
  o.z = z;
  o.l = l;
  o.w = w;
  o.h = h;
  o.yaw = yaw;
  return o;
}

LidarConfig quiet_lidar() {
  LidarConfig L;
  L.range_noise = 0;
  L.dropout = 0;
  return L;
}

TEST(RayCast, RayHitsNearFaceOfBox) {
  // Box centred 10 m ahead, 2 m long: its near face is at x = 9 m.
  const auto o = box(10, 0, 0, 2, 2, 2);
  const auto t = intersect(o, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 100);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 9.0, 1e-12);
}

TEST(RayCast, ObliqueRayHitsRotatedBoxFace) {
  // Yawed 90 deg, a 4 x 2 box at (10, 3) presents its side (half-width 1 m) at x = 9 m.
  const auto o = box(10, 3, 0, 4, 2, 2, 90 * kDeg);
  const double a = std::atan2(3.5, 9.0);  // aims at (9, 3.5) on that face
  const Eigen::Vector3d d(std::cos(a), std::sin(a), 0);
  const auto t = intersect(o, Eigen::Vector3d::Zero(), d, 100);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, std::hypot(9.0, 3.5), 1e-9);
  // Aimed past the end of the face (y = 5.5 > 3 + 2): no hit.
  const double b = std::atan2(5.5, 9.0);
  EXPECT_FALSE(intersect(o, Eigen::Vector3d::Zero(), {std::cos(b), std::sin(b), 0}, 100));
}

TEST(RayCast, RangeLimitAndRayAwayFromBox) {
  const auto o = box(10, 0, 0, 2, 2, 2);
  EXPECT_FALSE(intersect(o, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 8.5));
  EXPECT_FALSE(intersect(o, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), 100));
}

TEST(RayCast, CarShapeCabinIsSetBack) {
  // A car's cabin starts at 72 % of its length (front at 100 %): a ray at 80 % of the
  // height meets the cabin front, l * (1 - 0.72) behind the bonnet.
  CastObject car = box(10, 0, 0, 4, 2, 1.5);
  car.parts = make_parts(Shape::Car, 4, 2, 1.5);
  car.yaw = 180 * kDeg;  // facing the sensor: its front is the near face at x = 8
  const double z_cabin = -0.75 + 0.8 * 1.5, z_body = -0.75 + 0.4 * 1.5;
  const auto low = intersect(car, {0, 0, z_body}, Eigen::Vector3d::UnitX(), 100);
  const auto high = intersect(car, {0, 0, z_cabin}, Eigen::Vector3d::UnitX(), 100);
  ASSERT_TRUE(low && high);
  EXPECT_NEAR(*low, 8.0, 1e-9);
  EXPECT_NEAR(*high, 8.0 + 4 * (1 - 0.72), 1e-9);
  // At 10 % of the height on the centre line the ray passes under the body, between
  // the wheels, and meets nothing.
  EXPECT_FALSE(intersect(car, {0, 0, -0.75 + 0.1 * 1.5}, Eigen::Vector3d::UnitX(), 100));
}

TEST(RayCast, TreeIsATrunkUnderACrown) {
  // A 4 x 4 x 8 m tree 10 m ahead: at 20 % of its height a ray meets the 0.4 m trunk at
  // x = 10 - 0.2, at 70 % the crown's near face at x = 8; beside the trunk, low, nothing.
  CastObject tree = box(10, 0, 0, 4, 4, 8);
  tree.parts = make_parts(Shape::Tree, 4, 4, 8);
  const auto trunk = intersect(tree, {0, 0, -4 + 0.2 * 8}, Eigen::Vector3d::UnitX(), 100);
  const auto crown = intersect(tree, {0, 0, -4 + 0.7 * 8}, Eigen::Vector3d::UnitX(), 100);
  ASSERT_TRUE(trunk && crown);
  EXPECT_NEAR(*trunk, 9.8, 1e-9);
  EXPECT_NEAR(*crown, 8.0, 1e-9);
  EXPECT_FALSE(intersect(tree, {0, 1.0, -4 + 0.2 * 8}, Eigen::Vector3d::UnitX(), 100));
}

TEST(RayCast, PersonHasTwoLegsUnderATorso) {
  // A person 0.7 x 0.6 x 1.75 m, 10 m ahead, facing the sensor (its back to it: the same
  // outline): low on the centre line the ray passes between the legs, beside it meets one
  // leg; at chest height the torso, with its arms, is wider than the legs.
  CastObject p = box(10, 0, 0, 0.7, 0.6, 1.75);
  p.parts = make_parts(Shape::Person, 0.7, 0.6, 1.75);
  const double low = -0.875 + 0.2 * 1.75, chest = -0.875 + 0.7 * 1.75;
  EXPECT_FALSE(intersect(p, {0, 0, low}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_TRUE(intersect(p, {0, 0.15, low}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_FALSE(intersect(p, {0, 0.225, low}, Eigen::Vector3d::UnitX(), 100));  // legs span 0.42 m
  EXPECT_TRUE(intersect(p, {0, 0.225, chest}, Eigen::Vector3d::UnitX(), 100));   // the torso 0.48 m
}

TEST(RayCast, CyclistFromBehindIsAThinWheelUnderTheRider) {
  // A cyclist 1.8 x 0.6 x 1.75 m riding away 10 m ahead: at wheel height only the middle
  // 5 cm meets anything (the wheel, 10 m - 0.9 m away); at chest height the rider is 0.36 m wide.
  CastObject c = box(10, 0, 0, 1.8, 0.6, 1.75);
  c.parts = make_parts(Shape::Cyclist, 1.8, 0.6, 1.75);
  const double wheel = -0.875 + 0.1 * 1.75, chest = -0.875 + 0.7 * 1.75;
  const auto hit = intersect(c, {0, 0, wheel}, Eigen::Vector3d::UnitX(), 100);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(*hit, 9.1, 1e-9);
  EXPECT_FALSE(intersect(c, {0, 0.05, wheel}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_TRUE(intersect(c, {0, 0.15, chest}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_FALSE(intersect(c, {0, 0.2, chest}, Eigen::Vector3d::UnitX(), 100));
}

TEST(RayCast, SignPlateSitsOnAThinPost) {
  // A sign 0.05 m thick, 0.8 m wide, 2.8 m tall, 10 m ahead, facing the sensor: a ray
  // 0.3 m to the side passes the post but meets the plate near the top.
  CastObject sign = box(10, 0, 0, 0.05, 0.8, 2.8);
  sign.parts = make_parts(Shape::Sign, 0.05, 0.8, 2.8);
  EXPECT_FALSE(intersect(sign, {0, 0.3, -1.4 + 0.5 * 2.8}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_TRUE(intersect(sign, {0, 0.3, -1.4 + 0.9 * 2.8}, Eigen::Vector3d::UnitX(), 100));
  EXPECT_TRUE(intersect(sign, {0, 0, -1.4 + 0.5 * 2.8}, Eigen::Vector3d::UnitX(), 100));
}

TEST(RayCast, ShelterIsOpenTowardsTheKerb) {
  // A 4 x 1.5 x 2.5 m shelter centred 10 m to the left (y), yaw 0: its open side (+y in its
  // frame) faces away from the sensor, so a ray to the left at mid-height meets the back
  // wall at once; a shelter turned by 180 deg is open towards the sensor and the ray
  // reaches the back wall at the far side.
  CastObject s = box(0, 10, 0, 4, 1.5, 2.5);
  s.parts = make_parts(Shape::Shelter, 4, 1.5, 2.5);
  const auto back = intersect(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 100);
  ASSERT_TRUE(back);
  EXPECT_NEAR(*back, 10 - 0.75, 1e-9);
  s.yaw = 180 * kDeg;
  const auto open = intersect(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 100);
  ASSERT_TRUE(open);
  EXPECT_NEAR(*open, 10 + 0.75 - 0.06 * 1.5, 1e-9);
}

TEST(RayCast, GroundAtComputedDistance) {
  // From 1.73 m up, a ray 10 deg down meets the ground after 1.73 / sin(10 deg).
  const double el = -10 * kDeg;
  const Eigen::Vector3d d(std::cos(el), 0, std::sin(el));
  const auto t = intersect_ground(Eigen::Vector3d::Zero(), d, -1.73, 200);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1.73 / std::sin(10 * kDeg), 1e-9);
  EXPECT_NEAR(*t * std::cos(el), 1.73 / std::tan(10 * kDeg), 1e-9);  // 9.811 m on the ground
  EXPECT_FALSE(intersect_ground(Eigen::Vector3d::Zero(), {1, 0, 0.01}, -1.73, 200));
}

TEST(RayCast, EmptySceneGivesGroundRingsOnly) {
  const LidarConfig L = quiet_lidar();
  Rng rng(1);
  const Scan s = cast_scan(L, {}, rng);
  // Expected count: beams pointing down whose ground range is within [min, max] range,
  // times the number of columns.
  int beams = 0;
  for (int b = 0; b < L.beams; ++b) {
    const double el = L.elevation_min + (L.elevation_max - L.elevation_min) * b / (L.beams - 1);
    if (el >= 0) continue;
    const double t = L.height / std::sin(-el);
    if (t <= L.max_range && t >= L.min_range) ++beams;
  }
  EXPECT_EQ(s.num_points(), static_cast<std::size_t>(beams) * 1800);
  for (std::size_t i = 0; i < s.num_points(); ++i) ASSERT_NEAR(s.points[4 * i + 2], -L.height, 1e-4);
}

TEST(RayCast, OccludedObjectGetsNoPoints) {
  const LidarConfig L = quiet_lidar();
  const CastObject wall = box(10, 0, 0, 1, 30, 8);
  const CastObject car = box(20, 0, -0.98, 4, 1.8, 1.5);
  Rng rng1(1), rng2(1);
  const Scan alone = cast_scan(L, {car}, rng1);
  EXPECT_GT(alone.returned[0], 100);
  const Scan hidden = cast_scan(L, {wall, car}, rng2);
  EXPECT_EQ(hidden.returned[1], 0);
  EXPECT_EQ(hidden.first_hits[1], 0);
  EXPECT_EQ(hidden.potential_hits[1], alone.first_hits[0]);  // same rays would reach it
  EXPECT_GT(hidden.returned[0], 0);
}

TEST(RayCast, DropoutRemovesTheConfiguredShare) {
  LidarConfig L = quiet_lidar();
  L.dropout = 0.2;
  Rng rng_a(3), rng_b(3);
  const Scan full = cast_scan(quiet_lidar(), {}, rng_a);
  const Scan lossy = cast_scan(L, {}, rng_b);
  const double kept = static_cast<double>(lossy.num_points()) / full.num_points();
  EXPECT_NEAR(kept, 0.8, 0.01);  // ~85000 draws: std of the share is 0.0014
}

TEST(RayCast, RangeNoiseHasTheConfiguredSpread) {
  LidarConfig L = quiet_lidar();
  L.range_noise = 0.05;
  Rng rng(5);
  const Scan s = cast_scan(L, {}, rng);
  // Ground points: noise along the ray changes z by noise * sin(el); recover the range
  // error from the exact ground distance of each point's own beam direction.
  double sum = 0, sum2 = 0;
  const std::size_t n = s.num_points();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(s.points[4 * i], s.points[4 * i + 1], s.points[4 * i + 2]);
    const double r = p.norm();
    const double exact = L.height / std::sin(-std::asin(p.z() / r));
    sum += r - exact;
    sum2 += (r - exact) * (r - exact);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0, 0.002);
  EXPECT_NEAR(sd, 0.05, 0.003);  // float32 storage adds < 1e-5 m at these ranges
}

TEST(RayCast, CulledScanEqualsBruteForce) {
  // Objects all around, including across the +-180 deg seam, above the sensor, far away.
  std::vector<CastObject> objs;
  Rng place(42);
  for (int i = 0; i < 40; ++i) {
    const double r = place.uniform(3, 110), a = place.uniform(-3.2, 3.2);
    const double l = place.uniform(0.5, 8), w = place.uniform(0.5, 3), h = place.uniform(0.5, 4);
    objs.push_back(box(r * std::cos(a), r * std::sin(a), -1.73 + h / 2, l, w, h, place.uniform(-3.2, 3.2)));
  }
  objs.push_back(box(-20, 0.05, 0, 3, 3, 3));       // straddles 180 deg
  objs.push_back(box(15, 0, 0, 2, 2, 2));           // straddles column 0
  objs.push_back(box(0.5, 0, -1.5, 6, 6, 0.4));     // a platform under the sensor
  objs.back().parts = make_parts(Shape::Truck, 6, 6, 0.4);
  const LidarConfig L = quiet_lidar();
  Rng rng(9);
  const Scan s = cast_scan(L, objs, rng);

  std::vector<int> first(objs.size(), 0), potential(objs.size(), 0);
  for (int c = 0; c < L.columns(); ++c)
    for (int b = 0; b < L.beams; ++b) {
      const Eigen::Vector3d d = ray_direction(L, b, c);
      double best = intersect_ground(Eigen::Vector3d::Zero(), d, -L.height, L.max_range).value_or(1e300);
      int hit = -1;
      for (std::size_t k = 0; k < objs.size(); ++k)
        if (auto t = intersect(objs[k], Eigen::Vector3d::Zero(), d, L.max_range)) {
          ++potential[k];
          if (*t < best) best = *t, hit = static_cast<int>(k);
        }
      if (hit >= 0) ++first[static_cast<std::size_t>(hit)];
    }
  int total = 0;
  for (std::size_t k = 0; k < objs.size(); ++k) {
    EXPECT_EQ(s.first_hits[k], first[k]) << "object " << k;
    EXPECT_EQ(s.potential_hits[k], potential[k]) << "object " << k;
    total += first[k];
  }
  EXPECT_GT(total, 1000);
}

}  // namespace
}  // namespace mot3d::sim
