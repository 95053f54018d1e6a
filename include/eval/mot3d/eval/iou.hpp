// 3D IoU of upright boxes in KITTI camera coordinates (x right, y down, z forward),
// exactly the quantity AB3DMOT's evaluator matches on: the footprint is the rotated
// rectangle in the x-z plane, the box spans y-h .. y vertically (y is the bottom face).
#pragma once

#include "mot3d/io/kitti.hpp"

#include <array>

namespace mot3d::eval {

/// A box with its footprint corners and bounds precomputed, so that the IoU of many
/// pairs costs no trigonometry and disjoint pairs are rejected by a bounding circle.
struct PreparedBox {
  std::array<double, 4> px{}, pz{};  ///< footprint corners (x, z), metres, counter-clockwise in (x, z)
  double cx = 0, cz = 0;             ///< footprint centre, metres
  double radius = 0;                 ///< bounding-circle radius of the footprint, metres
  double y_top = 0, y_bottom = 0;    ///< vertical extent y-h .. y, metres (y down)
  double area = 0;                   ///< l*w, square metres
  double volume = 0;                 ///< w*l*h, cubic metres (the reference's union term)
};

/// Corners: local (+-l/2 along the heading, +-w/2 across) rotated by ry about y:
/// X = x + cos(ry) u + sin(ry) v, Z = z - sin(ry) u + cos(ry) v.
PreparedBox prepare_box(const io::CameraBox& b);

/// Area (square metres) of the intersection of two footprints. Robust for identical,
/// touching and degenerate (zero-size) boxes: never NaN, 0 when they do not overlap.
double footprint_intersection(const PreparedBox& a, const PreparedBox& b);

/// Vertical overlap in metres, max(0, min(y_a, y_b) - max(y_a - h_a, y_b - h_b)).
double vertical_overlap(const PreparedBox& a, const PreparedBox& b);

/// True when the bounding circles and vertical extents overlap (a cheap necessary
/// condition for IoU > 0).
bool may_overlap(const PreparedBox& a, const PreparedBox& b);

/// I / (V_a + V_b - I) with I = footprint intersection x vertical overlap; 0 when the
/// union is not positive (two empty boxes).
double iou_3d(const PreparedBox& a, const PreparedBox& b);
double iou_3d(const io::CameraBox& a, const io::CameraBox& b);

}  // namespace mot3d::eval
