// Bird's-eye footprint overlap (one copy for the tracker's duplicate suppression and the
// evaluator's 3D IoU), and the suppression itself.
#include "mot3d/angles.hpp"
#include "mot3d/footprint.hpp"
#include "mot3d/tracker.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace mot3d;

TEST(Footprint, IouOfKnownOverlaps) {
  const Box3D a{0, 0, 0, 4, 2, 1.5, 0.3};
  EXPECT_NEAR(bev_iou(a, a), 1.0, 1e-12);
  Box3D turned = a;
  turned.yaw = wrap_angle(a.yaw + kPi);  // the same footprint, facing the other way
  EXPECT_NEAR(bev_iou(a, turned), 1.0, 1e-12);
  // Shifted by half its length along the heading: overlap 2 x 2 of union 12.
  Box3D half = a;
  half.x += 2 * std::cos(a.yaw);
  half.y += 2 * std::sin(a.yaw);
  EXPECT_NEAR(bev_iou(a, half), 4.0 / 12.0, 1e-9);
  // A 2 x 2 square turned by 45 degrees over an axis-aligned one: octagon of area 8(sqrt2 - 1).
  const Box3D sq{0, 0, 0, 2, 2, 1, 0}, diamond{0, 0, 0, 2, 2, 1, kPi / 4};
  const double inter = 8 * (std::sqrt(2.0) - 1);
  EXPECT_NEAR(bev_iou(sq, diamond), inter / (8 - inter), 1e-9);
  EXPECT_EQ(bev_iou(a, Box3D{10, 0, 0, 4, 2, 1.5, 0}), 0.0);  // apart
  EXPECT_EQ(bev_iou(a, Box3D{0, 0, 0, 0, 2, 1.5, 0}), 0.0);   // no area
  // Height plays no part: a bird's-eye overlap.
  Box3D high = a;
  high.z = 5;
  EXPECT_NEAR(bev_iou(a, high), 1.0, 1e-12);
}

TEST(Footprint, DuplicateDetectionsAreSuppressedBeforeAssociation) {
  // Each frame: one car detected twice (0.3 m apart, IoU ~0.8) and a second car apart.
  auto run = [](double nms) {
    TrackerConfig cfg = ground_preset();
    cfg.output.skip_newborn = false;
    cfg.detection_nms_iou = nms;
    Tracker tracker(cfg);
    std::set<std::int64_t> ids;
    std::set<int> used;
    for (int f = 0; f < 10; ++f) {
      const double t = 0.1 * f;
      std::vector<Detection> dets(3);
      for (auto& d : dets) d.category = Category::Car;
      dets[0].box = {10 + t, 0, 0.8, 4.2, 1.8, 1.6, 0};
      dets[0].score = 0.6;
      dets[1].box = {10.3 + t, 0.05, 0.8, 4.2, 1.8, 1.6, 0.02};
      dets[1].score = 0.9;  // the better one of the pair
      dets[2].box = {10 + t, 8, 0.8, 4.2, 1.8, 1.6, 0};
      dets[2].score = 0.5;
      for (const auto& r : tracker.step(f, t, dets, EgoPose{}).tracks)
        if (r.reported) {
          ids.insert(r.id);
          used.insert(r.detection_index);
        }
    }
    return std::make_pair(ids.size(), used);
  };
  const auto [with_ids, with_used] = run(0.5);
  EXPECT_EQ(with_ids, 2u);
  EXPECT_EQ(with_used, (std::set<int>{1, 2}));  // the lower-scored duplicate is never used
  const auto [without_ids, without_used] = run(0.0);
  EXPECT_EQ(without_ids, 3u);  // without suppression the duplicate becomes a track of its own
  // Out of range is a configuration error.
  TrackerConfig bad = ground_preset();
  bad.detection_nms_iou = 1.0;
  EXPECT_THROW(validate(bad), std::invalid_argument);
}

TEST(Footprint, PointTestFollowsTheRotationAndTheMargin) {
  const Box3D b{10, 5, 0, 4, 2, 1.5, kPi / 2};  // its length along +y
  EXPECT_TRUE(FootprintTest(b, 0).contains(10, 6.9));
  EXPECT_FALSE(FootprintTest(b, 0).contains(11.5, 5));     // 1.5 m across: beyond its half width
  EXPECT_TRUE(FootprintTest(b, 0.6).contains(11.5, 5));    // within 0.6 m of it
  EXPECT_FALSE(FootprintTest(b, -0.4).contains(10, 6.9));  // shrunk: 1.6 m half length
  EXPECT_TRUE(FootprintTest(b, -0.4).contains(10, 6.5));
  EXPECT_FALSE(FootprintTest(b, -1.0).contains(10, 5));    // no width left: empty, even at the centre
}

TEST(Footprint, ConvexHullDropsInnerAndCollinearPoints) {
  std::vector<Eigen::Vector2d> pts{{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0, 0}, {1, 2}};
  const auto hull = convex_hull(pts);
  ASSERT_EQ(hull.size(), 4u);  // the square's corners only
  double twice_area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& p = hull[i];
    const auto& q = hull[(i + 1) % hull.size()];
    twice_area += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_NEAR(twice_area, 8.0, 1e-12);  // counter-clockwise: positive area 4
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
}

TEST(Footprint, GiouOfKnownConfigurations) {
  const Box3D a{0, 0, 1, 2, 2, 2, 0};
  EXPECT_NEAR(giou_3d(a, a), 1.0, 1e-12);
  // Shifted by 1 m along x: intersection 1x2x2 = 4, union 12, enclosing 3x2x2 = 12 -> 1/3.
  EXPECT_NEAR(giou_3d(a, Box3D{1, 0, 1, 2, 2, 2, 0}), 4.0 / 12.0, 1e-12);
  // Apart by 2 m of gap along x: IoU 0, union 16, enclosing 6x2x2 = 24 -> -(24-16)/24.
  EXPECT_NEAR(giou_3d(a, Box3D{4, 0, 1, 2, 2, 2, 0}), -8.0 / 24.0, 1e-12);
  // Stacked with a 1 m vertical gap: enclosing 2x2x5 = 20, union 16 -> -0.2.
  EXPECT_NEAR(giou_3d(a, Box3D{0, 0, 4, 2, 2, 2, 0}), -0.2, 1e-12);
  // A diagonal neighbour: the hull (a hexagon), not the axis-aligned rectangle, encloses them.
  // Squares [-1,1]^2 and [2,4]^2: hull = the 5x5 square less two 3x3/2 corners = 16 m^2,
  // enclosing 32 m^3, union 16 m^3 -> -0.5 (the rectangle would give -(50-16)/50).
  EXPECT_NEAR(giou_3d(a, Box3D{3, 3, 1, 2, 2, 2, 0}), -0.5, 1e-12);
  // Far apart tends to -1; no volume gives -1; symmetric.
  EXPECT_LT(giou_3d(a, Box3D{1000, 0, 1, 2, 2, 2, 0}), -0.99);
  EXPECT_EQ(giou_3d(a, Box3D{0, 0, 1, 2, 0, 2, 0}), -1.0);
  const Box3D b{0.7, -0.4, 1.3, 4, 1.8, 1.5, 0.6};
  EXPECT_NEAR(giou_3d(a, b), giou_3d(b, a), 1e-12);
  EXPECT_GT(giou_3d(a, b), 0.0);  // overlapping
  EXPECT_LT(giou_3d(a, b), 1.0);
}
