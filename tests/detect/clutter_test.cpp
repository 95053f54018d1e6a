// The stages that tell objects from clutter and join the pieces of one object: the top-cut
// rule (poles, trunks, walls reach the top of the view), fragment merging (a car's rear and
// cabin, people kept apart), the flat-top rule (hedges are no car) and a car's length along
// the line of sight when its seen sides cannot tell; the stacked faces of one car seen end
// on; a person seen as one flat face; a cyclist side on along the line of sight, and one
// seen from behind or ahead (its wheel nearer than its rider).
#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"
#include "synthetic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mot3d::detect {
namespace {

constexpr double kGroundZ = -1.73;  // sensor 1.73 m above a flat road
constexpr double kDeg = kPi / 180.0;

// Points on a vertical rectangle across the line of sight at distance x: y in [y0, y1],
// height above the ground in [h0, h1], `step` metres apart.
void add_face(pointcloud::PointCloud& c, double x, double y0, double y1, double h0, double h1, double step) {
  for (double y = y0; y <= y1 + 1e-9; y += step)
    for (double h = h0; h <= h1 + 1e-9; h += step) c.push_back(float(x), float(y), float(kGroundZ + h), 0.5f);
}

TEST(Clutter, TopCutAtTheUpperBeamAndOneBeamBelowTheCrop) {
  DetectorConfig cfg = detector_preset_64();
  ASSERT_GT(cfg.classify.top_cut_margin_m, 0);
  const double beam = 10 * std::tan(cfg.classify.fov_top_deg * kDeg);  // upper beam at 10 m
  EXPECT_TRUE(top_cut(beam - 0.01, 10, cfg));
  EXPECT_FALSE(top_cut(beam - 0.1, 10, cfg));
  EXPECT_FALSE(top_cut(-0.2, 10, cfg));  // a car roof 1.5 m above the road
  // At 40 m the upper beam is above the crop (1 m); a point within one beam step (0.29 m)
  // below the crop may have the next beam above it.
  EXPECT_TRUE(top_cut(cfg.crop.max_z_m - 0.25, 40, cfg));
  EXPECT_FALSE(top_cut(cfg.crop.max_z_m - 0.4, 40, cfg));
  cfg.classify.top_cut_margin_m = 0;
  EXPECT_FALSE(top_cut(beam, 10, cfg));
}

TEST(Clutter, TrunkUpToTheTopOfTheViewIsNoPedestrian) {
  // A 0.35 m trunk 6 m ahead whose points reach the upper beam there (1.73 + 0.21 m above
  // the road): a pedestrian by size, clutter by the top cut.
  pointcloud::PointCloud c;
  test::add_ground(c, 20, 0.2, [](double, double) { return kGroundZ; });
  const double top = 1.73 + 6 * std::tan(2.0 * kDeg) - 0.01;
  test::add_visible_box(c, 6, 0, kGroundZ, 0.35, 0.35, top, kPi / 4, 0.03);  // two faces in view
  DetectorConfig cfg = detector_preset_64();
  cfg.voxel_leaf_m = 0;  // the points as the sensor gives them (a voxel centroid lies lower)
  EXPECT_TRUE(detect(c, cfg).empty());
  const DetectStages st = detect_stages(c, cfg);
  ASSERT_EQ(st.dropped_by.size(), 1u);
  EXPECT_EQ(st.dropped_by[0], DropRule::TopCut);
  cfg.classify.top_cut_margin_m = 0;
  const auto d = detect(c, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Pedestrian);
}

TEST(Clutter, RearAndCabinOfACarMergePeopleStayApart) {
  // A car 18 m ahead seen from behind: its rear (0.3-0.9 m) and, 0.7 m behind it, the rear of
  // its cabin (0.9-1.5 m); the boot between them gets no return. Two clusters without the
  // fragment merge, one car with it.
  pointcloud::PointCloud car;
  add_face(car, 18.0, -0.9, 0.9, 0.3, 0.9, 0.05);
  add_face(car, 18.7, -0.8, 0.8, 0.92, 1.5, 0.05);
  DetectorConfig cfg = detector_preset_64();
  const pointcloud::PointCloud kept = preprocess(car, cfg);
  std::vector<std::vector<int>> clusters = cluster_points(kept, cfg.cluster);
  ASSERT_EQ(clusters.size(), 2u);
  merge_fragments(kept, clusters, cfg);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].size(), kept.size());
  const Detection d = classify_cluster(fit_box(kept, clusters[0], cfg.ground.distance_threshold_m), cfg.classify);
  EXPECT_EQ(d.category, Category::Car);
  EXPECT_NEAR(d.box.x, 18 + 4.3 / 2, 0.15);  // completed away from the sensor, along the line of sight
  EXPECT_NEAR(d.box.y, 0, 0.1);

  // Two people side by side across the line of sight, 0.3 m apart, and one 0.5 m behind a
  // car's flank: all stay apart.
  pointcloud::PointCloud people;
  add_face(people, 10, -0.65, -0.15, 0.2, 1.75, 0.04);
  add_face(people, 10, 0.15, 0.65, 0.2, 1.75, 0.04);
  const pointcloud::PointCloud kp = preprocess(people, cfg);
  clusters = cluster_points(kp, cfg.cluster);
  ASSERT_EQ(clusters.size(), 2u);
  merge_fragments(kp, clusters, cfg);
  EXPECT_EQ(clusters.size(), 2u);
}

TEST(Clutter, StackedFacesOfACarMergeAPersonBehindItDoesNot) {
  // A car 20 m ahead seen from behind, as the simulator draws one: its rear (0.3-0.9 m) and,
  // 1.2 m behind it (a long boot), the rear of its cabin (0.9-1.5 m). Farther apart than the
  // fragment gap, so only the stacked rule joins them.
  DetectorConfig cfg = detector_preset_64();
  ASSERT_LT(cfg.cluster.fragment_gap_m, 1.2);
  ASSERT_GT(cfg.cluster.fragment_stacked_gap_m, 1.2);
  pointcloud::PointCloud car;
  add_face(car, 20.0, -0.9, 0.9, 0.3, 0.9, 0.05);
  add_face(car, 21.2, -0.8, 0.8, 0.92, 1.5, 0.05);
  const pointcloud::PointCloud kept = preprocess(car, cfg);
  std::vector<std::vector<int>> clusters = cluster_points(kept, cfg.cluster);
  ASSERT_EQ(clusters.size(), 2u);
  auto off = cfg;
  off.cluster.fragment_stacked_gap_m = 0;
  merge_fragments(kept, clusters, off);
  EXPECT_EQ(clusters.size(), 2u);
  merge_fragments(kept, clusters, cfg);
  ASSERT_EQ(clusters.size(), 1u);
  const Detection d = classify_cluster(fit_box(kept, clusters[0], cfg.ground.distance_threshold_m), cfg.classify);
  EXPECT_EQ(d.category, Category::Car);
  EXPECT_NEAR(d.box.x, 20 + 4.3 / 2, 0.15);
  EXPECT_NEAR(d.box.yaw, 0, 0.05);

  // A person 1.2 m behind the same rear, seen above it from the waist up (0.5 m wide): the
  // faces do not span the same width, so they stay apart. Nor does a second car's cabin
  // 2.5 m behind the rear (beyond the stacked gap).
  for (const double behind : {1.2, 2.5}) {
    pointcloud::PointCloud c;
    add_face(c, 20.0, -0.9, 0.9, 0.3, 0.9, 0.05);
    if (behind < 2) add_face(c, 20.0 + behind, -0.25, 0.25, 0.95, 1.75, 0.05);
    else add_face(c, 20.0 + behind, -0.8, 0.8, 0.95, 1.5, 0.05);
    const pointcloud::PointCloud k = preprocess(c, cfg);
    clusters = cluster_points(k, cfg.cluster);
    ASSERT_EQ(clusters.size(), 2u) << behind;
    merge_fragments(k, clusters, cfg);
    EXPECT_EQ(clusters.size(), 2u) << behind;
  }
}

TEST(Clutter, PersonSeenAsOneFlatFaceIsAPedestrian) {
  // A person 15 m ahead whose points lie in one vertical plane (0.5 m wide, one voxel deep):
  // a width under 0.1 m, which the Pedestrian window admits.
  pointcloud::PointCloud c;
  add_face(c, 15.0, -0.25, 0.25, 0.1, 1.7, 0.04);
  const DetectorConfig cfg = detector_preset_64();
  const auto d = detect(c, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Pedestrian);
  auto narrow = cfg;
  narrow.classify.pedestrian.width_m = {0.1, 0.9};
  EXPECT_TRUE(detect(c, narrow).empty());
}

TEST(Clutter, CyclistSideOnAlongTheLineOfSightIsNoCar) {
  // The side of a cyclist 7.3 m ahead-right riding away along the road (1.8 m long, 0.2 to
  // 1.65 m above the road), 10 degrees from the line of sight: by size a partly seen car
  // too, and the car's shape score wins. A car would show its front or back across the ray.
  pointcloud::PointCloud c;
  for (double x = 6.3; x <= 8.1 + 1e-9; x += 0.03)
    for (double h = 0.2; h <= 1.65 + 1e-9; h += 0.03) c.push_back(float(x), -1.3f, float(kGroundZ + h), 0.5f);
  DetectorConfig cfg = detector_preset_64();
  cfg.ground.sensor_height_m = -kGroundZ;  // the face alone: no road to measure the height on
  auto d = detect(c, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Cyclist);
  auto off = cfg;
  off.classify.car_narrow_along_sight_deg = 0;
  d = detect(c, off);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Car);
  // The same footprint across the line of sight (a car's rear face and a bit of its roof) stays a car.
  pointcloud::PointCloud rear;
  test::add_visible_box(rear, 12, 0, kGroundZ + 0.3, 0.6, 1.8, 1.2, 0, 0.03);
  d = detect(rear, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Car);
}

TEST(Clutter, CyclistFromBehindHasItsWheelNearerThanItsRider) {
  // A cyclist riding away 12 m ahead and one riding towards the sensor 9 m ahead: a thin
  // wheel under a rider 0.6 m wide at most, a pedestrian by size; the rider's torso lies
  // half a metre or more behind the nearest wheel. A person at the same place stays one.
  const DetectorConfig cfg = detector_preset_64();
  for (const double yaw_deg : {0.0, 180.0}) {
    const double x = yaw_deg == 0 ? 12 : 9;
    const auto c = test::simulated_scan("  - {name: c, type: Cyclist, start: {x_m: " + std::to_string(x) +
                             ", y_m: 0, yaw_deg: " + std::to_string(yaw_deg) + "}}\n");
    auto d = detect(c, cfg);
    ASSERT_EQ(d.size(), 1u) << yaw_deg;
    EXPECT_EQ(d[0].category, Category::Cyclist) << yaw_deg;
    EXPECT_NEAR(d[0].box.x, x, 0.5) << yaw_deg;  // completed along the line of sight
    EXPECT_NEAR(d[0].box.y, 0, 0.1) << yaw_deg;
    EXPECT_NEAR(std::abs(d[0].box.yaw), 0, 0.1) << yaw_deg;
    auto off = cfg;  // without the cyclist rules, a pedestrian by its size
    off.classify.cyclist_min_depth_step_m = 0;
    off.cluster.wheel_max_width_m = 0;
    off.classify.cyclist_min_top_step_m = 0;
    d = detect(c, off);
    ASSERT_GE(d.size(), 1u) << yaw_deg;
    EXPECT_EQ(d[0].category, Category::Pedestrian) << yaw_deg;
  }
  const auto person = test::simulated_scan("  - {name: p, type: Pedestrian, start: {x_m: 12, y_m: 0, yaw_deg: 0}}\n");
  const auto d = detect(person, cfg);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].category, Category::Pedestrian);
}

TEST(Clutter, FlatTopOverACarsLengthIsAHedge) {
  DetectorConfig cfg = detector_preset_64();
  // A hedge 4 m long, 1.3 m high, seen side on 8 m to the left; a car seen side on: body to
  // 0.9 m over its length, cabin to 1.5 m over the middle half.
  pointcloud::PointCloud hedge, car;
  for (double x = -2; x <= 2; x += 0.05)
    for (double h = 0.25; h <= 1.3; h += 0.05) hedge.push_back(float(x), 8.f, float(kGroundZ + h), 0.5f);
  for (double x = -2.15; x <= 2.15; x += 0.05)
    for (double h = 0.3; h <= (std::abs(x) < 1.1 ? 1.5 : 0.9); h += 0.05) car.push_back(float(x), 8.f, float(kGroundZ + h), 0.5f);
  std::vector<int> all_h(hedge.size()), all_c(car.size());
  for (std::size_t i = 0; i < all_h.size(); ++i) all_h[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < all_c.size(); ++i) all_c[i] = static_cast<int>(i);
  const ClusterBox hb = fit_box(hedge, all_h, cfg.ground.distance_threshold_m);
  const ClusterBox cb = fit_box(car, all_c, cfg.ground.distance_threshold_m);
  EXPECT_LT(hb.top_step_m, 0.05);
  EXPECT_NEAR(cb.top_step_m, 0.6, 0.06);
  DropRule why = DropRule::None;
  EXPECT_EQ(classify_cluster(hb, cfg.classify, &why).category, Category::Unknown);
  EXPECT_EQ(why, DropRule::CarShape);
  EXPECT_EQ(classify_cluster(cb, cfg.classify).category, Category::Car);
  cfg.classify.car_min_top_step_m = 0;
  EXPECT_EQ(classify_cluster(hb, cfg.classify).category, Category::Car);  // what the size alone says
  // The other rules' names: a box no window admits, and a car-sized box of two points.
  ClusterBox tall = hb;
  tall.box.h = 2.8;
  EXPECT_EQ(classify_cluster(tall, cfg.classify, &why).category, Category::Unknown);
  EXPECT_EQ(why, DropRule::SizeWindow);
  ClusterBox sparse = cb;
  sparse.points = 2;
  sparse.range_m = 45;
  cfg.classify.min_score = 0.9;
  EXPECT_EQ(classify_cluster(sparse, cfg.classify, &why).category, Category::Unknown);
  EXPECT_EQ(why, DropRule::LowScore);
}

TEST(Clutter, AmbiguousCarViewTakesItsLengthAlongTheLineOfSight) {
  // 1.8 m across and 1.2 m deep, 20 m ahead and 3 m to the left: the rear of a car ahead
  // with some roof, not a car crossing seen 1.8 m long.
  DetectorConfig cfg = detector_preset_64();
  ClusterBox seen;
  seen.box = {20, 3, -1, 1.8, 1.2, 1.5, kPi / 2};  // the fit's length axis: across the sight
  seen.points = 200, seen.range_m = std::hypot(20, 3);
  Detection d = classify_cluster(seen, cfg.classify);
  ASSERT_EQ(d.category, Category::Car);
  EXPECT_NEAR(std::abs(std::cos(d.box.yaw)), 1, 1e-9);  // heading along x, near the line of sight
  EXPECT_NEAR(d.box.x, 20 + (4.3 - 1.2) / 2, 1e-9);
  EXPECT_NEAR(d.box.y, 3, 1e-9);
  // Its heading is a guess, so it scores below the same car seen whole (4.3 m side on).
  ClusterBox whole = seen;
  whole.box.l = 4.3, whole.box.w = 1.8;
  const Detection w = classify_cluster(whole, cfg.classify);
  ASSERT_EQ(w.category, Category::Car);
  auto plain = cfg;
  plain.classify.car_ambiguous_score_factor = 1;
  const Detection p = classify_cluster(seen, plain.classify);
  EXPECT_NEAR(d.score, cfg.classify.car_ambiguous_score_factor * p.score, 1e-9);
  EXPECT_LT(d.score, w.score);
  EXPECT_NEAR(classify_cluster(whole, plain.classify).score, w.score, 1e-12);  // whole views keep theirs
  cfg.classify.car_length_along_sight = false;  // as before: the 1.8 m side is the length
  d = classify_cluster(seen, cfg.classify);
  EXPECT_NEAR(std::abs(std::sin(d.box.yaw)), 1, 1e-9);
  EXPECT_NEAR(d.box.y, 3, 1e-9);  // square to the line of sight (within 10 degrees): grown about its centre
  EXPECT_NEAR(d.box.x, 20 + (1.8 - 1.2) / 2, 1e-9);  // its width grows away from the sensor
  seen.box.x = 12;  // 14 degrees off square: the length grows away from the sensor too
  d = classify_cluster(seen, cfg.classify);
  EXPECT_NEAR(d.box.y, 3 + (4.3 - 1.8) / 2, 1e-9);
}

TEST(Clutter, AmbiguousCarViewTakesItsLengthAlongItsRoofStep) {
  // A car in a perpendicular parking row 11.6 m ahead-right, seen front on with a bit of its
  // side: 1.84 m across its face (x), 1.83 m deep (y). Its top is flat across the face and
  // steps 0.6 m from bonnet to roof along the depth: its length runs along y, though the
  // face (28 degrees off the ray) is nearer the line of sight.
  const DetectorConfig cfg = detector_preset_64();
  ASSERT_GT(cfg.classify.car_length_by_profile_m, 0);
  ClusterBox seen;
  seen.box = {10.2, -5.5, -1, 1.84, 1.83, 1.4, 0};
  seen.points = 330, seen.range_m = std::hypot(10.2, 5.5);
  seen.top_step_m = 0.05, seen.top_step_across_m = 0.6;
  Detection d = classify_cluster(seen, cfg.classify);
  ASSERT_EQ(d.category, Category::Car);
  EXPECT_NEAR(std::abs(std::sin(d.box.yaw)), 1, 1e-9);
  EXPECT_NEAR(d.box.y, -5.5 - (4.3 - 1.83) / 2, 1e-9);  // grown away from the sensor
  auto off = cfg;
  off.classify.car_length_by_profile_m = 0;  // the line-of-sight rule alone
  d = classify_cluster(seen, off.classify);
  EXPECT_NEAR(std::abs(std::cos(d.box.yaw)), 1, 1e-9);
  // Profiles within the margin of each other, or a face under 0.8 m deep: the line of sight decides.
  seen.top_step_m = 0.5;
  EXPECT_NEAR(std::abs(std::cos(classify_cluster(seen, cfg.classify).box.yaw)), 1, 1e-9);
  seen.top_step_m = 0.05, seen.box.w = 0.6;
  EXPECT_NEAR(std::abs(std::cos(classify_cluster(seen, cfg.classify).box.yaw)), 1, 1e-9);
}

}  // namespace
}  // namespace mot3d::detect
