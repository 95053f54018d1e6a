#include "mot3d/eval/iou.hpp"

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

namespace {

// Sutherland-Hodgman clipping of a convex polygon against one half-plane (left of
// a->b). Points on the line are kept and an intersection is only computed between
// strictly opposite sides, so collinear (identical) edges never divide by zero.
// A convex quad clipped by 4 half-planes has at most 8 vertices.
constexpr int kMaxVerts = 12;

int clip_half_plane(const double* xs, const double* zs, int n, double ax, double az, double bx,
                    double bz, double* ox, double* oz) {
  const double ex = bx - ax, ez = bz - az;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double di = ex * (zs[i] - az) - ez * (xs[i] - ax);
    const double dj = ex * (zs[j] - az) - ez * (xs[j] - ax);
    if (di >= 0) {
      ox[m] = xs[i];
      oz[m] = zs[i];
      ++m;
    }
    if ((di > 0 && dj < 0) || (di < 0 && dj > 0)) {
      const double t = di / (di - dj);
      ox[m] = xs[i] + t * (xs[j] - xs[i]);
      oz[m] = zs[i] + t * (zs[j] - zs[i]);
      ++m;
    }
    if (m >= kMaxVerts) break;  // cannot happen for convex input; guards the buffer
  }
  return m;
}

}  // namespace

double footprint_intersection(const PreparedBox& a, const PreparedBox& b) {
  // A zero-area clip polygon has no inside; without this a point-sized b would keep all of a.
  if (!(a.area > 0) || !(b.area > 0)) return 0.0;
  double xs[kMaxVerts], zs[kMaxVerts], tx[kMaxVerts], tz[kMaxVerts];
  int n = 4;
  for (int i = 0; i < 4; ++i) {
    xs[i] = a.px[i];
    zs[i] = a.pz[i];
  }
  for (int k = 0; k < 4 && n > 0; ++k) {
    const int k2 = (k + 1) % 4;
    n = clip_half_plane(xs, zs, n, b.px[k], b.pz[k], b.px[k2], b.pz[k2], tx, tz);
    std::copy(tx, tx + n, xs);
    std::copy(tz, tz + n, zs);
  }
  if (n < 3) return 0.0;
  double twice = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    twice += xs[i] * zs[j] - xs[j] * zs[i];
  }
  return std::max(0.0, 0.5 * twice);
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
