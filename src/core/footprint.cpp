#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d {

FootprintTest::FootprintTest(const Box3D& b, double margin_m)
    : x_(b.x), y_(b.y), c_(std::cos(b.yaw)), s_(std::sin(b.yaw)), half_l_(0.5 * b.l + margin_m),
      half_w_(0.5 * b.w + margin_m), reach2_(half_l_ * half_l_ + half_w_ * half_w_) {
  if (half_l_ <= 0 || half_w_ <= 0) reach2_ = -1;  // nothing left: no point is within
}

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

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  const auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(p.begin(), p.end(), less);
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {  // upper chain
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

double giou_3d(const Box3D& a, const Box3D& b) {
  const double vol_a = a.l * a.w * a.h, vol_b = b.l * b.w * b.h;
  if (!(vol_a > 0) || !(vol_b > 0)) return -1.0;
  std::array<double, 4> ax, ay, bx, by;
  footprint_corners(a, ax, ay);
  footprint_corners(b, bx, by);
  const double a_bottom = a.z - 0.5 * a.h, a_top = a.z + 0.5 * a.h;
  const double b_bottom = b.z - 0.5 * b.h, b_top = b.z + 0.5 * b.h;
  const double overlap_h = std::max(0.0, std::min(a_top, b_top) - std::max(a_bottom, b_bottom));
  const double inter = overlap_h > 0 ? convex_quad_intersection(ax, ay, bx, by) * overlap_h : 0.0;
  const double uni = vol_a + vol_b - inter;
  std::vector<Eigen::Vector2d> corners;
  corners.reserve(8);
  for (std::size_t i = 0; i < 4; ++i) {
    corners.emplace_back(ax[i], ay[i]);
    corners.emplace_back(bx[i], by[i]);
  }
  const std::vector<Eigen::Vector2d> hull = convex_hull(std::move(corners));
  double twice_area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const std::size_t j = (i + 1) % hull.size();
    twice_area += hull[i].x() * hull[j].y() - hull[j].x() * hull[i].y();
  }
  const double enclosing = 0.5 * twice_area * (std::max(a_top, b_top) - std::min(a_bottom, b_bottom));
  if (!(enclosing > 0) || !(uni > 0)) return -1.0;
  // The hull contains both footprints, so enclosing >= union up to rounding.
  return std::clamp(inter / uni - std::max(0.0, enclosing - uni) / enclosing, -1.0, 1.0);
}

}  // namespace mot3d
