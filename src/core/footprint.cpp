#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d {

namespace {

// Clipping of a convex polygon against one half-plane (left of a->b). Points on the line
// are kept and an intersection is only computed between strictly opposite sides, so
// collinear (identical) edges never divide by zero. A convex quad clipped by 4 half-planes
// has at most 8 vertices.
constexpr int kMaxVerts = 12;

int clip_half_plane(const double* xs, const double* ys, int n, double ax, double ay, double bx, double by,
                    double* ox, double* oy) {
  const double ex = bx - ax, ey = by - ay;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const double di = ex * (ys[i] - ay) - ey * (xs[i] - ax);
    const double dj = ex * (ys[j] - ay) - ey * (xs[j] - ax);
    if (di >= 0) {
      ox[m] = xs[i];
      oy[m] = ys[i];
      ++m;
    }
    if ((di > 0 && dj < 0) || (di < 0 && dj > 0)) {
      const double t = di / (di - dj);
      ox[m] = xs[i] + t * (xs[j] - xs[i]);
      oy[m] = ys[i] + t * (ys[j] - ys[i]);
      ++m;
    }
    if (m >= kMaxVerts) break;  // cannot happen for convex input; guards the buffer
  }
  return m;
}

}  // namespace

void footprint_corners(const Box3D& b, std::array<double, 4>& xs, std::array<double, 4>& ys) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const double us[4] = {0.5 * b.l, -0.5 * b.l, -0.5 * b.l, 0.5 * b.l};
  const double vs[4] = {0.5 * b.w, 0.5 * b.w, -0.5 * b.w, -0.5 * b.w};
  for (std::size_t i = 0; i < 4; ++i) {
    xs[i] = b.x + c * us[i] - s * vs[i];
    ys[i] = b.y + s * us[i] + c * vs[i];
  }
}

double convex_quad_intersection(const std::array<double, 4>& ax, const std::array<double, 4>& ay,
                                const std::array<double, 4>& bx, const std::array<double, 4>& by) {
  double xs[kMaxVerts], ys[kMaxVerts], tx[kMaxVerts], ty[kMaxVerts];
  int n = 4;
  for (std::size_t i = 0; i < 4; ++i) {
    xs[i] = ax[i];
    ys[i] = ay[i];
  }
  for (std::size_t k = 0; k < 4 && n > 0; ++k) {
    const std::size_t k2 = (k + 1) % 4;
    n = clip_half_plane(xs, ys, n, bx[k], by[k], bx[k2], by[k2], tx, ty);
    std::copy(tx, tx + n, xs);
    std::copy(ty, ty + n, ys);
  }
  if (n < 3) return 0.0;
  double twice = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    twice += xs[i] * ys[j] - xs[j] * ys[i];
  }
  return std::max(0.0, 0.5 * twice);
}

double bev_iou(const Box3D& a, const Box3D& b) {
  const double area_a = a.l * a.w, area_b = b.l * b.w;
  if (!(area_a > 0) || !(area_b > 0)) return 0.0;
  const double r = 0.5 * (std::hypot(a.l, a.w) + std::hypot(b.l, b.w));
  if (std::hypot(a.x - b.x, a.y - b.y) >= r) return 0.0;  // bounding circles apart
  std::array<double, 4> ax, ay, bx, by;
  footprint_corners(a, ax, ay);
  footprint_corners(b, bx, by);
  const double inter = convex_quad_intersection(ax, ay, bx, by);
  const double uni = area_a + area_b - inter;
  return uni > 0 ? std::clamp(inter / uni, 0.0, 1.0) : 0.0;
}

}  // namespace mot3d
