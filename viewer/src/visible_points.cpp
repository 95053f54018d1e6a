#include "mot3d/scene/visible_points.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mot3d::viewer {

namespace {

constexpr double kSafetyPx = 1.0 / 64;  // GL's float projection and sub-pixel snapping stay within this

// The first pixel index and the count of pixels whose centres lie in [c - s/2, c + s/2)
// along one axis; false when c lies within kSafetyPx of changing either.
bool covered_span(double c, double size, long& first, long& count) {
  const double lo = c - 0.5 * size - 0.5, hi = c + 0.5 * size - 0.5;  // centres i + 0.5 in [lo + 0.5, hi + 0.5)
  const double flo = std::ceil(lo), fhi = std::ceil(hi);
  if (flo - lo < kSafetyPx || lo - (flo - 1) < kSafetyPx || fhi - hi < kSafetyPx || hi - (fhi - 1) < kSafetyPx)
    return false;
  first = static_cast<long>(flo);
  count = static_cast<long>(fhi) - first;
  return true;
}

}  // namespace

void VisiblePoints::select(const Layer& points, const Camera& c, int width, int height, Layer& out) {
  out.kind = Layer::Kind::Points;
  out.size_px = points.size_px;
  out.opacity = points.opacity;
  out.xyz.clear();
  out.rgb.clear();
  const std::size_t n = points.vertex_count();
  if (points.kind != Layer::Kind::Points || points.opacity < 1.0f || width <= 0 || height <= 0 || n == 0) {
    out.xyz = points.xyz;
    out.rgb = points.rgb;
    return;
  }
  const double size = std::max(1.0, static_cast<double>(points.size_px));  // GL's smallest point is one pixel
  const long max_span = static_cast<long>(std::ceil(size)) + 1;
  // Cells: (first column, first row) offset by max_span so that squares reaching over the
  // left or top edge have a cell too, times the two counts a square of this size can have.
  const long cols = width + 2 * max_span, rows = height + 2 * max_span;
  const long base_count = static_cast<long>(std::floor(size));
  const std::size_t cells = static_cast<std::size_t>(cols * rows * 4);
  if (stamp_.size() != cells) {
    stamp_.assign(cells, 0);
    winner_.assign(cells, 0);
    depth_.assign(cells, 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: forget every old stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  keep_.assign(n, 0);

  const Eigen::Vector3d forward = (c.focal_point - c.position).normalized();
  const Eigen::Vector3d right = forward.cross(c.view_up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  const double aspect = static_cast<double>(width) / height;
  const double t = std::tan(0.5 * c.view_angle_deg * M_PI / 180.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q =
        Eigen::Vector3d(points.xyz[3 * i], points.xyz[3 * i + 1], points.xyz[3 * i + 2]) - c.position;
    const double depth = q.dot(forward);
    // Beyond the clipping planes (with a margin for rounding): GL draws nothing.
    if (depth < c.near_m * 0.999 || depth > c.far_m * 1.001) continue;
    const double sx = c.orthographic ? c.parallel_scale_m * aspect : depth * t * aspect;
    const double sy = c.orthographic ? c.parallel_scale_m : depth * t;
    const double px = 0.5 * (q.dot(right) / sx + 1) * width;
    const double py = 0.5 * (1 - q.dot(up) / sy) * height;
    // Wholly outside the view: nothing to draw (margin: a square reaches size/2 beyond its centre).
    if (px < -size || py < -size || px > width + size || py > height + size) continue;
    long x0, nx, y0, ny;
    const bool inside = px >= kSafetyPx && py >= kSafetyPx && px <= width - kSafetyPx && py <= height - kSafetyPx;
    if (!inside || !covered_span(px, size, x0, nx) || !covered_span(py, size, y0, ny) || nx < base_count ||
        ny < base_count || nx > base_count + 1 || ny > base_count + 1) {
      keep_[i] = 1;
      continue;
    }
    const std::size_t cell = static_cast<std::size_t>(((y0 + max_span) * cols + (x0 + max_span)) * 4 +
                                                      (nx - base_count) * 2 + (ny - base_count));
    const float d = static_cast<float>(depth);
    // Two depths closer than the depth buffer resolves (24 bits over near..far, linear in an
    // orthographic view, in 1/depth in a perspective one) may draw either way: keep both.
    // Float rounding of the vertex and the camera matrix adds ~1e-7 of the coordinates' size.
    const double eps = 1e-6 * (depth + q.norm() + c.position.norm()) +
                       8.0 * (c.orthographic ? c.far_m - c.near_m : depth * depth / c.near_m) / (1 << 24);
    if (stamp_[cell] != generation_) {
      stamp_[cell] = generation_;
      winner_[cell] = static_cast<std::uint32_t>(i);
      depth_[cell] = d;
      keep_[i] = 1;
    } else if (depth < depth_[cell] - eps) {  // surely in front of the cell's nearest: it alone shows
      keep_[winner_[cell]] = 0;
      winner_[cell] = static_cast<std::uint32_t>(i);
      depth_[cell] = d;
      keep_[i] = 1;
    } else if (depth <= depth_[cell] + eps) {  // undecided: both stay, the nearer is compared from now on
      keep_[i] = 1;
      if (d < depth_[cell]) winner_[cell] = static_cast<std::uint32_t>(i), depth_[cell] = d;
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) kept += keep_[i];
  out.xyz.reserve(3 * kept);
  out.rgb.reserve(3 * kept);
  for (std::size_t i = 0; i < n; ++i)
    if (keep_[i]) {
      out.xyz.insert(out.xyz.end(), points.xyz.begin() + 3 * i, points.xyz.begin() + 3 * i + 3);
      out.rgb.insert(out.rgb.end(), points.rgb.begin() + 3 * i, points.rgb.begin() + 3 * i + 3);
    }
}

}  // namespace mot3d::viewer
