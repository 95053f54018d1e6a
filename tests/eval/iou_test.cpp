// 3D IoU against hand-computed cases (camera frame: footprint in x-z, y down).
#include "mot3d/eval/iou.hpp"

#include <gtest/gtest.h>

#include <cmath>

using mot3d::eval::iou_3d;
using mot3d::io::CameraBox;

namespace {
constexpr double kPi = 3.14159265358979323846;
// h w l x y z ry
CameraBox box(double h, double w, double l, double x, double y, double z, double ry) { return {h, w, l, x, y, z, ry}; }
}  // namespace

TEST(Iou3d, IdenticalBoxesGiveOneAtAnyHeading) {
  for (double ry : {0.0, 0.3, kPi / 4, kPi / 2, -2.5, kPi}) {
    const CameraBox a = box(1.5, 1.6, 3.9, 2.0, 1.7, 20.0, ry);
    const double v = iou_3d(a, a);
    EXPECT_FALSE(std::isnan(v));
    EXPECT_NEAR(v, 1.0, 1e-12) << "ry=" << ry;
  }
}

TEST(Iou3d, UnitSquareRotated45DegreesGivesOneOverSqrt2) {
  // Square ∩ its 45° rotation is a regular octagon of area 2(sqrt2 - 1);
  // IoU = 2(sqrt2-1) / (2 - 2(sqrt2-1)) = 1/sqrt2 (equal heights).
  const CameraBox a = box(1, 1, 1, 0, 0, 10, 0), b = box(1, 1, 1, 0, 0, 10, kPi / 4);
  EXPECT_NEAR(iou_3d(a, b), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(Iou3d, QuarterTurnOfARectangle) {
  // 4 x 2 footprint and its 90° rotation overlap in a 2 x 2 square: 4 / (8 + 8 - 4).
  const CameraBox a = box(1.5, 2, 4, 5, 1, 30, 0), b = box(1.5, 2, 4, 5, 1, 30, kPi / 2);
  EXPECT_NEAR(iou_3d(a, b), 1.0 / 3.0, 1e-12);
}

TEST(Iou3d, HalfShiftAlongLengthAndHeight) {
  // ry = 0: length along camera x. Shift by l/2: intersection half of each volume.
  const CameraBox a = box(1.5, 2, 4, 0, 1.5, 10, 0);
  EXPECT_NEAR(iou_3d(a, box(1.5, 2, 4, 2, 1.5, 10, 0)), 1.0 / 3.0, 1e-12);
  // ry = pi/2: length along camera z.
  const CameraBox c = box(1.5, 2, 4, 0, 1.5, 10, kPi / 2);
  EXPECT_NEAR(iou_3d(c, box(1.5, 2, 4, 0, 1.5, 12, kPi / 2)), 1.0 / 3.0, 1e-12);
  // Vertical: y is the bottom, the box spans y-h..y. Shift down by h/2.
  EXPECT_NEAR(iou_3d(a, box(1.5, 2, 4, 0, 2.25, 10, 0)), 1.0 / 3.0, 1e-12);
}

TEST(Iou3d, TouchingBoxesGiveZero) {
  const CameraBox a = box(1.5, 2, 4, 0, 1.5, 10, 0);
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 4, 1.5, 10, 0)), 0.0);    // share the x = 2 face
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 0, 1.5, 12, 0)), 0.0);    // share the z = 11 face
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 0, 0.0, 10, 0)), 0.0);    // stacked: share y = 0
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 4, 1.5, 12, 0)), 0.0);    // share one corner edge
}

TEST(Iou3d, DisjointBoxesGiveZero) {
  const CameraBox a = box(1.5, 2, 4, 0, 1.5, 10, 0);
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 30, 1.5, 40, 0.7)), 0.0);
  // Bounding circles overlap but the rotated footprints do not.
  EXPECT_EQ(iou_3d(box(1, 1, 1, 0, 0, 0, 0), box(1, 1, 1, 0.9, 0, 0.9, kPi / 4)), 0.0);
  // Same footprint, vertically apart.
  EXPECT_EQ(iou_3d(a, box(1.5, 2, 4, 0, 5, 10, 0)), 0.0);
}

TEST(Iou3d, ContainedBoxGivesVolumeRatio) {
  const CameraBox big = box(2, 2, 2, 0, 1, 10, 0), small = box(1, 1, 1, 0.2, 0.5, 10.1, 0.3);
  EXPECT_NEAR(iou_3d(big, small), 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(iou_3d(small, big), 1.0 / 8.0, 1e-12);
}

TEST(Iou3d, EnlargedCopyLikeTheGtSelfCheck) {
  // l and w scaled by (1 + 1e-4), same centre and height: IoU = 1 / (1 + 1e-4)^2.
  const CameraBox a = box(1.5, 1.6, 3.9, 2, 1.7, 20, 0.4), b = box(1.5, 1.6 * 1.0001, 3.9 * 1.0001, 2, 1.7, 20, 0.4);
  EXPECT_NEAR(iou_3d(a, b), 1.0 / (1.0001 * 1.0001), 1e-12);
}

TEST(Iou3d, DegenerateBoxesNeverGiveNaN) {
  const CameraBox a = box(1.5, 2, 4, 0, 1.5, 10, 0);
  const CameraBox point = box(0, 0, 0, 0, 1.5, 10, 0), flat = box(0, 2, 4, 0, 1.5, 10, 0),
                  line = box(1.5, 0, 4, 0, 1.5, 10, 0.2);
  for (const auto& d : {point, flat, line}) {
    EXPECT_EQ(iou_3d(a, d), 0.0);
    EXPECT_EQ(iou_3d(d, a), 0.0);
    EXPECT_EQ(iou_3d(d, d), 0.0);
  }
}

TEST(Iou3d, SymmetricOnAnIrregularPair) {
  const CameraBox a = box(1.4, 1.7, 4.1, 1.3, 1.6, 15.2, 0.37), b = box(1.6, 1.5, 3.7, 1.9, 1.5, 16.0, -0.81);
  const double ab = iou_3d(a, b), ba = iou_3d(b, a);
  EXPECT_GT(ab, 0.0);
  EXPECT_LT(ab, 1.0);
  EXPECT_NEAR(ab, ba, 1e-12);
}
