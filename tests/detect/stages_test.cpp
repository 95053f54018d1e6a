// Each detector stage on synthetic clouds with a known answer.
#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"
#include "synthetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>

namespace mot3d::detect {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kGroundZ = -1.73;  // sensor 1.73 m above a flat road

double flat(double, double) { return kGroundZ; }

// Heading error modulo 180 degrees (a box has no front).
double axis_error_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d) / kDeg;
}

pointcloud::PointCloud non_ground(const pointcloud::PointCloud& c, const DetectorConfig& cfg) {
  const pointcloud::PointCloud kept = preprocess(c, cfg);
  const auto g = classify_ground(kept, cfg.ground);
  pointcloud::PointCloud out;
  for (std::size_t i = 0; i < kept.size(); ++i)
    if (!g[i]) out.push_back(kept.x[i], kept.y[i], kept.z[i], kept.intensity[i]);
  return out;
}

void expect_one_car_with_heading(const std::vector<double>& headings_deg);

TEST(DetectStages, BoxOfPointsIsOneClusterWithItsHeading) {
  // At 17 degrees only the rear face is in view (a line): the fitted box is that face,
  // and the classifier turns it into a car seen from behind. At -40 degrees the two faces'
  // voxel centroids lie 0.150 m apart at the corner, beyond the pair rule (0.148 m): the
  // merge of long clusters joins them.
  expect_one_car_with_heading({0.0, 17.0, 30.0, 62.0, 90.0, -40.0, -25.0, -62.0, 135.0});
}

TEST(DetectStages, LongClustersAcrossASmallGapMergeShortOnesDoNot) {
  // Two upright strips at 10 m (tol 0.14 m) with a 0.17 m gap between their ends (within
  // tol + merge_gap_m = 0.19 m).
  auto strips = [](double length) {
    pointcloud::PointCloud c;
    for (double s = 0; s <= length + 1e-9; s += 0.05)
      for (double z = -1.5; z <= 0; z += 0.05) {
        c.push_back(10, static_cast<float>(-0.085 - s), static_cast<float>(z), 0.5);
        c.push_back(10, static_cast<float>(0.085 + s), static_cast<float>(z), 0.5);
      }
    return c;
  };
  ClusterConfig cfg = detector_preset_64().cluster;
  EXPECT_EQ(cluster_points(strips(2.0), cfg).size(), 1u);  // two faces of one object
  EXPECT_EQ(cluster_points(strips(0.4), cfg).size(), 2u);  // two people
  cfg.merge_gap_m = 0;
  EXPECT_EQ(cluster_points(strips(2.0), cfg).size(), 2u);  // the pair rule alone
  cfg.merge_gap_m = 0.02;
  EXPECT_EQ(cluster_points(strips(2.0), cfg).size(), 2u);  // gap 0.17 > tol 0.14 + 0.02
}

// The synthetic cars here are boxes, flat on top: the flat-top rule (a hedge, not a car;
// tests/detect/clutter_test.cpp) is off for them.
DetectorConfig box_car_config() {
  DetectorConfig cfg = detector_preset_64();
  cfg.classify.car_min_top_step_m = 0;
  return cfg;
}

void expect_one_car_with_heading(const std::vector<double>& headings_deg) {
  const DetectorConfig cfg = box_car_config();
  for (double yaw_deg : headings_deg) {
    pointcloud::PointCloud c;
    test::add_ground(c, 30, 0.2, flat);
    test::add_visible_box(c, 12, 4, kGroundZ, 4.2, 1.8, 1.5, yaw_deg * kDeg, 0.05);
    const pointcloud::PointCloud obst = non_ground(c, cfg);
    const auto clusters = cluster_points(obst, cfg.cluster);
    ASSERT_EQ(clusters.size(), 1u) << "yaw " << yaw_deg;
    const ClusterBox b = fit_box(obst, clusters[0], cfg.ground.distance_threshold_m);
    const double fit_err = axis_error_deg(b.box.yaw, yaw_deg * kDeg);
    EXPECT_LT(std::min(fit_err, 90 - fit_err), 5.0) << "yaw " << yaw_deg << " fitted " << b.box.yaw / kDeg;
    EXPECT_NEAR(b.box.h, 1.5, 0.25);
    // The whole chain: one Car, completed to the prior size, centre near the truth.
    const auto dets = detect(c, cfg);
    ASSERT_EQ(dets.size(), 1u) << "yaw " << yaw_deg;
    EXPECT_EQ(dets[0].category, Category::Car);
    EXPECT_GT(dets[0].score, 0.0);
    EXPECT_LE(dets[0].score, 1.0);
    EXPECT_LT(axis_error_deg(dets[0].box.yaw, yaw_deg * kDeg), 5.0) << "yaw " << yaw_deg;
    EXPECT_LT(std::hypot(dets[0].box.x - 12, dets[0].box.y - 4), 0.6) << "yaw " << yaw_deg;
  }
}

// Two people side by side, shoulders 0.45 m wide, centres 0.6 m apart (0.15 m gap).
pointcloud::PointCloud two_people(double range) {
  pointcloud::PointCloud c;
  test::add_ground(c, range + 5, 0.2, flat);
  test::add_visible_box(c, range, -0.3, kGroundZ, 0.3, 0.45, 1.75, 0, 0.04);
  test::add_visible_box(c, range, 0.3, kGroundZ, 0.3, 0.45, 1.75, 0, 0.04);
  return c;
}

TEST(DetectStages, TwoPeopleSixtyCentimetresApartAreTwoClusters) {
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_EQ(cfg.cluster.method, ClusterMethod::Conditional);
  for (double range : {5.0, 8.0, 10.0}) {
    const pointcloud::PointCloud obst = non_ground(two_people(range), cfg);
    const auto clusters = cluster_points(obst, cfg.cluster);
    ASSERT_EQ(clusters.size(), 2u) << "range " << range;
    for (const auto& cl : clusters) {
      const Detection d = classify_cluster(fit_box(obst, cl, cfg.ground.distance_threshold_m), cfg.classify);
      EXPECT_EQ(d.category, Category::Pedestrian) << "range " << range;
    }
  }
  // The fixed-tolerance Euclidean extraction (0.45 m, what keeps a far car whole) merges them.
  ClusterConfig euclid = cfg.cluster;
  euclid.method = ClusterMethod::Euclidean;
  EXPECT_EQ(cluster_points(non_ground(two_people(8.0), cfg), euclid).size(), 1u);
}

TEST(DetectStages, ConditionalClustersAreTheConnectedComponentsOfTheRangeRule) {
  // Oracle: all pairs, neighbours when closer than min(max, min + per_m * r), r the smaller
  // horizontal range of the two; clusters = connected components of that graph within the
  // size limits. The kd-tree clustering (each point searching only its own radius) must
  // find exactly these.
  ClusterConfig cfg = detector_preset_64().cluster;
  cfg.min_points = 3;
  cfg.max_points = 400;
  cfg.merge_gap_m = 0;  // the pair rule alone (the merge: LongClustersAcrossASmallGap...)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  pointcloud::PointCloud c;
  for (int blob = 0; blob < 40; ++blob) {  // blobs of varying density from 2 m to 45 m
    const double r = 2 + 43 * (0.5 + 0.5 * u(rng)), a = 3.14159 * u(rng), spread = 0.2 + 0.6 * (0.5 + 0.5 * u(rng));
    const int n = 5 + static_cast<int>(40 * (0.5 + 0.5 * u(rng)));
    for (int i = 0; i < n; ++i)
      c.push_back(r * std::cos(a) + spread * u(rng), r * std::sin(a) + spread * u(rng), 0.5 * u(rng), 0.5);
  }
  const std::size_t n = c.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double r = std::min(std::hypot(c.x[i], c.y[i]), std::hypot(c.x[j], c.y[j]));
      const double t = std::min(cfg.max_tolerance_m, cfg.min_tolerance_m + cfg.tolerance_per_m * r);
      const double d2 = std::pow(c.x[i] - c.x[j], 2) + std::pow(c.y[i] - c.y[j], 2) + std::pow(c.z[i] - c.z[j], 2);
      if (d2 <= t * t * (1 - 1e-6)) parent[root(i)] = root(j);  // margin: float vs double at the boundary
    }
  std::map<std::size_t, std::vector<int>> components;
  for (std::size_t i = 0; i < n; ++i) components[root(i)].push_back(static_cast<int>(i));
  std::set<std::vector<int>> expected, got;
  for (auto& [r, members] : components)
    if (static_cast<int>(members.size()) >= cfg.min_points && static_cast<int>(members.size()) <= cfg.max_points)
      expected.insert(members);
  for (auto cl : cluster_points(c, cfg)) {
    std::sort(cl.begin(), cl.end());
    got.insert(cl);
  }
  ASSERT_GT(expected.size(), 10u);  // the cloud has many clusters of several sizes
  EXPECT_EQ(got, expected);
}

TEST(DetectStages, ClustersDoNotDependOnTheNumberOfThreads) {
  // Large enough (> 2048 points per worker) for the neighbour searches to be split.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  pointcloud::PointCloud c;
  for (int blob = 0; blob < 400; ++blob) {
    const double r = 3 + 40 * (0.5 + 0.5 * u(rng)), a = 3.14159 * u(rng);
    for (int i = 0; i < 60; ++i) c.push_back(r * std::cos(a) + 0.5 * u(rng), r * std::sin(a) + 0.5 * u(rng), u(rng), 0.5);
  }
  ClusterConfig cfg = detector_preset_64().cluster;
  cfg.threads = 1;
  const auto one = cluster_points(c, cfg);
  ASSERT_GT(one.size(), 100u);
  for (int threads : {2, 3, 7}) {
    cfg.threads = threads;
    EXPECT_EQ(cluster_points(c, cfg), one) << threads << " threads";  // same clusters, same order
  }
}

TEST(DetectStages, TheUnknownShortcutNeverDropsAnObject) {
  // Random clusters of every size and shape: whenever the shortcut says Unknown, the full
  // box fit and classification say so too; and it does fire on long and tall ones.
  const DetectorConfig cfg = detector_preset_64();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int fired = 0;
  for (int k = 0; k < 3000; ++k) {
    pointcloud::PointCloud c;
    const double l = 0.2 + 12 * u(rng), w = 0.1 + 3 * u(rng), h = 0.3 + 3 * u(rng), yaw = 3.14159 * u(rng);
    const double cx = 5 + 30 * u(rng), cy = -10 + 20 * u(rng);
    std::vector<int> idx;
    for (int i = 0; i < 40; ++i) {
      const double a = (u(rng) - 0.5) * l, b = (u(rng) - 0.5) * w;
      c.push_back(static_cast<float>(cx + a * std::cos(yaw) - b * std::sin(yaw)),
                  static_cast<float>(cy + a * std::sin(yaw) + b * std::cos(yaw)), static_cast<float>(-1.6 + h * u(rng)), 0.5f);
      idx.push_back(i);
    }
    float x0 = c.x[0], x1 = x0, y0 = c.y[0], y1 = y0, z0 = c.z[0], z1 = z0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      x0 = std::min(x0, c.x[i]), x1 = std::max(x1, c.x[i]), y0 = std::min(y0, c.y[i]), y1 = std::max(y1, c.y[i]);
      z0 = std::min(z0, c.z[i]), z1 = std::max(z1, c.z[i]);
    }
    const double margin = cfg.ground.distance_threshold_m;
    if (!surely_unknown(x1 - x0, y1 - y0, static_cast<double>(z1) - (static_cast<double>(z0) - margin), cfg.classify)) continue;
    ++fired;
    EXPECT_EQ(classify_cluster(fit_box(c, idx, margin), cfg.classify).category, Category::Unknown) << k;
  }
  EXPECT_GT(fired, 1000);
}

TEST(DetectStages, SlopedAndKerbedGroundIsRemoved) {
  // Road rising at 8 % from x = 10 m, a 15 cm kerb to a sidewalk at y < -5 m, and a car.
  auto height = [](double x, double y) { return kGroundZ + 0.08 * std::max(0.0, x - 10) + (y < -5 ? 0.15 : 0.0); };
  pointcloud::PointCloud c;
  test::add_ground(c, 40, 0.15, height);
  const std::size_t ground_points = c.size();
  test::add_visible_box(c, 25, 2, height(25, 2), 4.2, 1.8, 1.5, 0.2, 0.05);
  DetectorConfig cfg = detector_preset_64();
  cfg.voxel_leaf_m = 0;  // keep the index correspondence with `c`
  cfg.crop.max_range_m = 100;
  const auto g = classify_ground(c, cfg.ground);
  std::size_t ground_hit = 0, car_kept = 0, car_above = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i < ground_points) ground_hit += g[i];
    else if (c.z[i] > height(c.x[i], c.y[i]) + 0.25) ++car_above, car_kept += !g[i];
  }
  EXPECT_GT(static_cast<double>(ground_hit) / ground_points, 0.98);
  EXPECT_GT(static_cast<double>(car_kept) / car_above, 0.98);
  // And the chain finds the car on the slope, nothing else.
  // The car's roof, 1.2 m up the slope, is 0.97 m above the sensor: at the crop's top and
  // above an HDL-64's upper beam at 25 m (0.87 m), where the top-cut rule could not tell it
  // from a wall. This synthetic cloud has no upper beam, and the crop reaches higher here.
  DetectorConfig chain = box_car_config();
  chain.crop.max_z_m = 2.0;
  chain.classify.fov_top_deg = 10;
  const auto dets = detect(c, chain);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].category, Category::Car);
}

TEST(DetectStages, EmptyAndAllGroundCloudsGiveNoDetection) {
  const DetectorConfig cfg = detector_preset_64();
  EXPECT_TRUE(detect(pointcloud::PointCloud{}, cfg).empty());
  pointcloud::PointCloud ground;
  test::add_ground(ground, 40, 0.2, flat);
  DetectTimings t;
  EXPECT_TRUE(detect(ground, cfg, &t).empty());
  EXPECT_GT(t.kept_points, 1000u);
  EXPECT_LT(t.obstacle_points, t.kept_points / 100);
}

TEST(DetectStages, WallsAndPolesAreNotObjects) {
  pointcloud::PointCloud c;
  test::add_ground(c, 30, 0.2, flat);
  test::add_visible_box(c, 15, -8, kGroundZ, 20, 0.3, 3.0, 0, 0.1);   // building front
  test::add_visible_box(c, 10, 5, kGroundZ, 0.2, 0.2, 5.0, 0, 0.04);  // pole
  EXPECT_TRUE(detect(c, detector_preset_64()).empty());
}

TEST(DetectStages, ScoreOrdersFullViewsAboveSparseOnes) {
  const DetectorConfig cfg = detector_preset_64();
  ClusterBox dense, sparse;
  dense.box = {10, 0, -1, 4.3, 1.8, 1.55, 0};
  dense.points = 400, dense.range_m = 10;
  sparse = dense;
  sparse.points = 12;
  const Detection a = classify_cluster(dense, cfg.classify), b = classify_cluster(sparse, cfg.classify);
  ASSERT_EQ(a.category, Category::Car);
  ASSERT_EQ(b.category, Category::Car);
  EXPECT_GT(a.score, b.score);
  EXPECT_LE(a.score, 1.0);
}

TEST(DetectStages, PartlySeenCarIsCompletedAwayFromTheSensor) {
  const DetectorConfig cfg = detector_preset_64();
  ClusterBox rear;  // only the back of a car, 10 m ahead: 1.8 m wide, 0.3 m deep
  rear.box = {10, 0, -1, 1.8, 0.3, 1.5, kPi / 2};
  rear.points = 300, rear.range_m = 10;
  const Detection d = classify_cluster(rear, cfg.classify);
  ASSERT_EQ(d.category, Category::Car);
  EXPECT_NEAR(d.box.l, cfg.classify.car.prior_lwh_m[0], 1e-9);
  EXPECT_LT(axis_error_deg(d.box.yaw, 0), 1e-6);  // along the line of sight
  EXPECT_GT(d.box.x, 11.5);                        // grown to the far side
}

TEST(DetectStages, AnAmbiguousCarViewGivesBothReadings) {
  const DetectorConfig cfg = detector_preset_64();
  ClusterBox rear;  // the back of a car 10 m ahead: its heading is a guess
  rear.box = {10, 0, -1, 1.8, 0.3, 1.5, kPi / 2};
  rear.points = 300, rear.range_m = 10;
  std::optional<Box3D> other;
  const Detection d = classify_cluster(rear, cfg.classify, nullptr, &other);
  ASSERT_EQ(d.category, Category::Car);
  ASSERT_TRUE(other.has_value());
  EXPECT_LT(axis_error_deg(other->yaw, d.box.yaw + kPi / 2), 1e-6);  // turned a quarter
  EXPECT_NEAR(other->l, cfg.classify.car.prior_lwh_m[0], 1e-9);
  EXPECT_NEAR(other->w, cfg.classify.car.prior_lwh_m[1], 1e-9);
  ClusterBox side = rear;  // a whole side: no guess
  side.box = {10, 0, -1, 4.4, 0.3, 1.5, 0};
  classify_cluster(side, cfg.classify, nullptr, &other);
  EXPECT_FALSE(other.has_value());
}

// A perpendicular parking row on the left, seen from the lane: the first car shows only its
// front (1.8 m along the lane, the line-of-sight rule's length), the next car 3.2 m on its
// front and its side. Read along the lane, the first box would take in the next car's side;
// read across, it holds nothing else.
TEST(DetectStages, ACarBoxDoesNotTakeInTheNextCarOfTheRow) {
  pointcloud::PointCloud c;
  test::add_ground(c, 30, 0.2, flat);
  test::add_visible_box(c, 15.0, 5.15, kGroundZ, 1.8, 0.3, 1.4, 0, 0.05);          // the front it shows
  test::add_visible_box(c, 18.2, 7.15, kGroundZ, 4.3, 1.8, 1.4, kPi / 2, 0.05);    // the next car
  auto first_car = [&](const DetectorConfig& cfg) {
    for (const Detection& d : detect(c, cfg))
      if (d.category == Category::Car && std::abs(d.box.x - 15) < 1.5 && d.box.y < 7.6) return d.box;
    ADD_FAILURE() << "the first car is not detected";
    return Box3D{};
  };
  DetectorConfig cfg = detector_preset_64();
  const Box3D turned = first_car(cfg);
  EXPECT_LT(axis_error_deg(turned.yaw, kPi / 2), 5.0) << "its length runs into its space";
  EXPECT_NEAR(turned.y, 5.0 + 0.5 * cfg.classify.car.prior_lwh_m[0], 0.3);
  cfg.classify.car_overlap_min_points = 0;  // the rule off
  const Box3D along = first_car(cfg);
  EXPECT_LT(axis_error_deg(along.yaw, 0), 5.0) << "the scene no longer shows what the rule mends";
}

}  // namespace
}  // namespace mot3d::detect
