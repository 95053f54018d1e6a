// Bird's-eye footprints of upright boxes: rotated rectangles on the ground plane.
// One copy of the convex clipping and of the planar convex hull, used by the tracker
// (duplicate suppression, GIoU affinity), the evaluator's 3D IoU and the detector's box fit.
#pragma once

#include "mot3d/types.hpp"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace mot3d {

/// Whether planar points lie within `margin_m` metres of the footprint of `b` (a column: any
/// height); a negative margin shrinks the footprint, which is empty once a side is gone. The
/// box's rotation is taken once, for testing many points.
class FootprintTest {
 public:
  FootprintTest(const Box3D& b, double margin_m);
  bool contains(double x, double y) const {
    const double dx = x - x_, dy = y - y_;
    if (dx * dx + dy * dy > reach2_) return false;  // beyond the corners: exact, and cheap
    return std::abs(c_ * dx + s_ * dy) <= half_l_ && std::abs(-s_ * dx + c_ * dy) <= half_w_;
  }

 private:
  double x_, y_, c_, s_, half_l_, half_w_, reach2_;
};

/// Corners of the footprint of `b`, counter-clockwise about +z (x, y in metres).
void footprint_corners(const Box3D& b, std::array<double, 4>& xs, std::array<double, 4>& ys);

/// Area (square metres) of the intersection of two convex quadrilaterals given by their
/// corners in counter-clockwise order (Sutherland-Hodgman). Robust for identical, touching
/// and degenerate quads: never NaN, 0 when they do not overlap. A zero-area quad has no
/// inside; callers with degenerate boxes check their areas first.
double convex_quad_intersection(const std::array<double, 4>& ax, const std::array<double, 4>& ay,
                                const std::array<double, 4>& bx, const std::array<double, 4>& by);

/// Intersection over union of the footprints of two boxes, in [0, 1]; 0 when either has
/// no area.
double bev_iou(const Box3D& a, const Box3D& b);

/// Convex hull of planar points (metres), counter-clockwise, without collinear or repeated
/// points (Andrew's monotone chain). Fewer than 3 distinct points come back as they are.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Generalised IoU of two upright boxes in 3D (Rezatofighi et al. 2019): IoU - (C - U) / C,
/// where U is the union volume and C the volume of the enclosing shape: the convex hull of
/// both footprints times the vertical extent of both boxes. In [-1, 1]: 1 for identical
/// boxes, tending to -1 as they move apart. Boxes without volume give -1.
double giou_3d(const Box3D& a, const Box3D& b);

}  // namespace mot3d
