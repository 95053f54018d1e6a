// The stages that find cyclists the size windows give to people or cars: a thin wheel that
// takes its rider's pieces along the line of sight, pieces too small to stand alone that
// still join it, the union of two pieces held to an
// object's footprint, a rider's head a metre above the wheels seen side on, and a cyclist
// seen end on keeping its seen extent along the line of sight.
#include "mot3d/detect/detector.hpp"
#include "synthetic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace mot3d::detect {
namespace {

constexpr double kGroundZ = -1.73;  // sensor 1.73 m above a flat road

// How many clusters `cloud` falls into, before and after the fragment merge.
std::pair<std::size_t, std::size_t> clusters_before_after_merge(const pointcloud::PointCloud& cloud, const DetectorConfig& cfg) {
  const pointcloud::PointCloud kept = preprocess(cloud, cfg);
  auto clusters = cluster_points(kept, cfg.cluster);
  const std::size_t before = clusters.size();
  merge_fragments(kept, clusters, cfg);
  return {before, clusters.size()};
}

using Counts = std::pair<std::size_t, std::size_t>;

std::size_t count(const std::vector<Detection>& d, Category c) {
  return static_cast<std::size_t>(std::count_if(d.begin(), d.end(), [c](const Detection& x) { return x.category == c; }));
}

TEST(Cyclist, WheelTakesItsRidersPiecesEndOn) {
  // Riding away 14 m ahead, as the simulator draws one: its thin rear wheel, the rider and
  // the head with the handlebar and front wheel fall into three pieces along the line of
  // sight, two of them person-sized.
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_GT(cfg.cluster.wheel_max_width_m, 0);
  const auto c = test::simulated_scan("  - {name: c, type: Cyclist, start: {x_m: 14, y_m: -1.65, yaw_deg: 0}}\n");
  const auto d = detect(c, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Cyclist);
  EXPECT_LT(std::hypot(d[0].box.x - 14, d[0].box.y + 1.65), 0.5);
  auto off = cfg;
  off.cluster.wheel_max_width_m = 0;
  const auto pieces = detect(c, off);
  EXPECT_EQ(count(pieces, Category::Cyclist), 0u);
  EXPECT_GE(count(pieces, Category::Pedestrian), 1u);
}

TEST(Cyclist, SmallPiecesJoinTheRiderBeforeTheyAreDropped) {
  // Riding away 18 m ahead: its wheel and its head are pieces of a few points each, under
  // min_points; kept for the fragment merge, they make the rider a cyclist. What stays
  // under min_points after the merge is still dropped.
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_LT(cfg.cluster.min_fragment_points, cfg.cluster.min_points);
  const auto c = test::simulated_scan("  - {name: c, type: Cyclist, start: {x_m: 18, y_m: -1.65, yaw_deg: 0}}\n");
  const auto d = detect(c, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Cyclist);
  auto off = cfg;
  off.cluster.min_fragment_points = off.cluster.min_points;
  const auto alone = detect(c, off);
  EXPECT_EQ(count(alone, Category::Cyclist), 0u);
  for (const auto& st : {detect_stages(c, cfg), detect_stages(c, off)})
    for (const auto& cluster : st.clusters) EXPECT_GE(static_cast<int>(cluster.size()), cfg.cluster.min_points);
}

TEST(Cyclist, WheelBesideAPersonAcrossTheLineOfSightStaysApart) {
  // A person 12 m ahead and, 0.6 m to their side across the line of sight, a low thin
  // piece (a wheel of a parked bicycle): the gap does not run along the ray.
  const DetectorConfig cfg = detector_preset_64();
  pointcloud::PointCloud c;
  test::add_visible_box(c, 12, 0, kGroundZ + 0.25, 0.3, 0.5, 1.5, 0, 0.04);
  test::add_visible_box(c, 12, -0.9, kGroundZ + 0.22, 0.5, 0.04, 0.46, 0, 0.04);
  EXPECT_EQ(clusters_before_after_merge(c, cfg), Counts(2, 2));
}

TEST(Cyclist, UnionOfPiecesMustFitACarsFootprint) {
  // Two flat car roofs (4.3 x 1.8 m, seen from above) parked side by side 0.8 m apart:
  // their union is 4.4 m wide, no car, though its diagonal (6.2 m) fits one. A roof and,
  // 0.9 m ahead of it, its bonnet merge.
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_GE(cfg.cluster.fragment_gap_m, 1.0);
  auto roof = [](pointcloud::PointCloud& c, double x0, double x1, double y0, double y1, double z) {
    for (double x = x0; x <= x1 + 1e-9; x += 0.05)
      for (double y = y0; y <= y1 + 1e-9; y += 0.05) c.push_back(float(x), float(y), float(kGroundZ + z), 0.5f);
  };
  pointcloud::PointCloud pair;
  roof(pair, 8, 12.3, -2.6, -0.8, 1.4);
  roof(pair, 8, 12.3, 0.0, 1.8, 1.4);
  EXPECT_EQ(clusters_before_after_merge(pair, cfg), Counts(2, 2));

  pointcloud::PointCloud one;
  roof(one, 8, 9.0, -0.9, 0.9, 0.9);    // bonnet
  roof(one, 9.9, 11.5, -0.8, 0.8, 1.4);  // roof
  EXPECT_EQ(clusters_before_after_merge(one, cfg), Counts(2, 1));
}

TEST(Cyclist, RiderHeadAboveTheWheelsSideOn) {
  // Seen side on, a cyclist's height profile steps a metre from the wheels ahead and behind
  // to the rider's head. A car's face 1.76 m across and a person mid-stride 1 m long by
  // size; with the step, cyclists. Without it, they stay what their size says.
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_GT(cfg.classify.cyclist_min_top_step_m, 0);
  ClusterBox car_sized;
  car_sized.box = {0.3, -13, -1.73 + 0.82, 1.76, 0.34, 1.67, 0};  // long side across the sight
  car_sized.points = 170, car_sized.range_m = 13, car_sized.top_step_m = 1.05;
  ClusterBox person_sized = car_sized;
  person_sized.box.l = 1.0, person_sized.box.w = 0.3;
  for (const ClusterBox& seen : {car_sized, person_sized}) {
    const Detection d = classify_cluster(seen, cfg.classify);
    EXPECT_EQ(d.category, Category::Cyclist) << seen.box.l;
    EXPECT_NEAR(d.box.l, cfg.classify.cyclist.prior_lwh_m[0], 1e-9);
    EXPECT_NEAR(std::abs(std::cos(d.box.yaw)), 1, 1e-9);  // its length along the seen long side
    ClusterBox flat = seen;
    flat.top_step_m = 0.3;
    EXPECT_EQ(classify_cluster(flat, cfg.classify).category, seen.box.l > 1.5 ? Category::Car : Category::Pedestrian);
  }
}

TEST(Cyclist, EndOnKeepsItsSeenExtentAlongTheLineOfSight) {
  // Seen from behind, 1.0 m along the line of sight and 0.3 m across, its wheel 0.5 m
  // nearer than its rider: a cyclist whose length runs along the ray, 0.6 m wide, its
  // unseen part beyond.
  const DetectorConfig cfg = detector_preset_64();
  ClusterBox seen;
  seen.box = {14, 0, -1.73 + 0.82, 1.0, 0.3, 1.65, 0};
  seen.points = 60, seen.range_m = 14, seen.depth_step_m = 0.5, seen.top_step_m = 0.4;
  const Detection d = classify_cluster(seen, cfg.classify);
  ASSERT_EQ(d.category, Category::Cyclist);
  EXPECT_NEAR(d.box.yaw, 0, 1e-9);
  EXPECT_NEAR(d.box.l, 1.8, 1e-9);
  EXPECT_NEAR(d.box.w, 0.6, 1e-9);
  EXPECT_NEAR(d.box.x, 14 + (1.8 - 1.0) / 2, 1e-9);
  EXPECT_NEAR(d.box.y, 0, 1e-9);
}

}  // namespace
}  // namespace mot3d::detect
