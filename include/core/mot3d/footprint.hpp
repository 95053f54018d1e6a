// Bird's-eye footprints of upright boxes: rotated rectangles on the ground plane.
// One copy of the convex clipping, used by the tracker (duplicate suppression) and by the
// evaluator's 3D IoU.
#pragma once

#include "mot3d/types.hpp"

#include <array>

namespace mot3d {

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

}  // namespace mot3d
