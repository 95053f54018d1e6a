#include "mot3d/eval/iou.hpp"

#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::eval {

PreparedBox prepare_box(const io::CameraBox& b) {
  PreparedBox p;
  const double c = std::cos(b.ry), s = std::sin(b.ry);
  // Counter-clockwise in (u, v); the map (u, v) -> (X, Z) is a proper rotation, so the
  // order stays counter-clockwise in (x, z).
  const double us[4] = {0.5 * b.l, -0.5 * b.l, -0.5 * b.l, 0.5 * b.l};
  const double vs[4] = {0.5 * b.w, 0.5 * b.w, -0.5 * b.w, -0.5 * b.w};
  for (int i = 0; i < 4; ++i) {
    p.px[i] = b.x + c * us[i] + s * vs[i];
    p.pz[i] = b.z - s * us[i] + c * vs[i];
  }
  p.cx = b.x;
  p.cz = b.z;
  p.radius = 0.5 * std::sqrt(b.l * b.l + b.w * b.w);
  p.y_bottom = b.y;
  p.y_top = b.y - b.h;
  p.area = b.l * b.w;
  p.volume = b.w * b.l * b.h;
  return p;
}

double footprint_intersection(const PreparedBox& a, const PreparedBox& b) {
  // A zero-area clip polygon has no inside; without this a point-sized b would keep all of a.
  if (!(a.area > 0) || !(b.area > 0)) return 0.0;
  return convex_quad_intersection(a.px, a.pz, b.px, b.pz);  // (x, z) counter-clockwise
}

double vertical_overlap(const PreparedBox& a, const PreparedBox& b) {
  return std::max(0.0, std::min(a.y_bottom, b.y_bottom) - std::max(a.y_top, b.y_top));
}

bool may_overlap(const PreparedBox& a, const PreparedBox& b) {
  if (std::min(a.y_bottom, b.y_bottom) <= std::max(a.y_top, b.y_top)) return false;
  const double dx = a.cx - b.cx, dz = a.cz - b.cz, r = a.radius + b.radius;
  return dx * dx + dz * dz < r * r;
}

double iou_3d(const PreparedBox& a, const PreparedBox& b) {
  if (!may_overlap(a, b)) return 0.0;
  const double hov = vertical_overlap(a, b);
  if (hov <= 0) return 0.0;
  const double inter = footprint_intersection(a, b) * hov;
  const double uni = a.volume + b.volume - inter;
  if (!(uni > 0)) return 0.0;
  return inter / uni;
}

double iou_3d(const io::CameraBox& a, const io::CameraBox& b) {
  return iou_3d(prepare_box(a), prepare_box(b));
}

}  // namespace mot3d::eval
