// Heading of a cluster from its bird's-eye view: rectangles around the convex hull, at
// the hull's edge directions and a 1 degree sweep, scored by how close the points lie to
// the rectangle's edges (L-shape fitting).
#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"
#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mot3d::detect {

using P2 = Eigen::Vector2d;

ClusterBox fit_box(const pointcloud::PointCloud& cloud, const std::vector<int>& indices, double ground_margin_m) {
  ClusterBox out;
  out.points = static_cast<int>(indices.size());
  if (indices.empty()) return out;
  std::vector<P2> pts;
  pts.reserve(indices.size());
  double zmin = std::numeric_limits<double>::max(), zmax = -zmin;
  for (int i : indices) {
    pts.emplace_back(cloud.x[static_cast<std::size_t>(i)], cloud.y[static_cast<std::size_t>(i)]);
    zmin = std::min<double>(zmin, cloud.z[static_cast<std::size_t>(i)]);
    zmax = std::max<double>(zmax, cloud.z[static_cast<std::size_t>(i)]);
  }
  const std::vector<P2> hull = convex_hull(pts);

  // Candidate headings: every hull edge (the rotating-calipers set, exact for a full
  // outline) and a 1 degree sweep (a noisy L has no single edge along each leg).
  std::vector<double> angles;
  for (std::size_t e = 0; hull.size() >= 2 && e < hull.size(); ++e) {
    const P2& a = hull[e];
    const P2& b = hull[(e + 1) % hull.size()];
    angles.push_back(std::atan2(b.y() - a.y(), b.x() - a.x()));
  }
  for (int d = 0; d < 90; ++d) angles.push_back(d * kPi / 180);
  // Closeness (L-shape fit): points of a box seen from one side lie on one or two of its
  // edges, so the best rectangle has its points nearest its edges. Area alone cannot
  // tell: for an L, the rectangle along the hypotenuse has the same area as along the legs.
  double best_cost = std::numeric_limits<double>::max(), best_area = best_cost, best_angle = 0;
  double lo_u = 0, hi_u = 0, lo_v = 0, hi_v = 0;
  for (double angle : angles) {
    const double c = std::cos(angle), s = std::sin(angle);
    double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
    for (const P2& p : hull.size() >= 3 ? hull : pts) {
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
    double cost = 0;
    for (const P2& p : pts) {
      const double u = c * p.x() + s * p.y(), v = -s * p.x() + c * p.y();
      cost += std::min({u - u0, u1 - u, v - v0, v1 - v, 0.5});
    }
    const double area = (u1 - u0) * (v1 - v0);
    if (cost < best_cost - 1e-9 || (cost < best_cost + 1e-9 && area < best_area)) {
      best_cost = cost, best_area = area, best_angle = angle;
      lo_u = u0, hi_u = u1, lo_v = v0, hi_v = v1;
    }
  }
  double l = hi_u - lo_u, w = hi_v - lo_v, yaw = best_angle;
  const double cu = 0.5 * (lo_u + hi_u), cv = 0.5 * (lo_v + hi_v);
  const double c = std::cos(best_angle), s = std::sin(best_angle);
  if (w > l) std::swap(l, w), yaw += kPi / 2;
  // Heading has a 180 degree ambiguity; report it in (-pi/2, pi/2] (facing away from the sensor side).
  yaw = wrap_angle(yaw);
  if (yaw > kPi / 2) yaw -= kPi;
  if (yaw <= -kPi / 2) yaw += kPi;
  // Height profiles along the final length and width axes: the highest point of each 0.4 m
  // slice, max minus min.
  {
    const double cx = c * cu - s * cv, cy = s * cu + c * cv;
    auto step_along = [&](double angle, double extent) {
      const double ca = std::cos(angle), sa = std::sin(angle);
      const double slice = 0.4;  // metres
      const int n = std::max(1, static_cast<int>(std::ceil(std::max(extent, 0.05) / slice)));
      std::vector<double> top(static_cast<std::size_t>(n), -std::numeric_limits<double>::max());
      std::vector<int> count(static_cast<std::size_t>(n), 0);
      for (int i : indices) {
        const auto u = static_cast<std::size_t>(i);
        const double a = ca * (cloud.x[u] - cx) + sa * (cloud.y[u] - cy) + 0.5 * extent;
        const auto k = static_cast<std::size_t>(std::clamp(static_cast<int>(a / slice), 0, n - 1));
        top[k] = std::max<double>(top[k], cloud.z[u]);
        ++count[k];
      }
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (std::size_t k = 0; k < top.size(); ++k)
        if (count[k] >= 2) lo = std::min(lo, top[k]), hi = std::max(hi, top[k]);
      return hi >= lo ? hi - lo : 0.0;
    };
    out.top_step_m = step_along(yaw, l);
    out.top_step_across_m = step_along(yaw + kPi / 2, w);
  }
  // Depth of a torso's height band behind the lowest points (a wheel under a rider).
  {
    double low = std::numeric_limits<double>::max(), torso = low;
    int n_low = 0, n_torso = 0;
    for (int i : indices) {
      const auto u = static_cast<std::size_t>(i);
      const double dz = cloud.z[u] - zmin, r = std::hypot(cloud.x[u], cloud.y[u]);
      if (dz <= 0.35) low = std::min(low, r), ++n_low;
      else if (dz >= 0.7 && dz <= 1.2) torso = std::min(torso, r), ++n_torso;
    }
    if (n_low >= 2 && n_torso >= 2) out.depth_step_m = torso - low;
  }
  out.box.x = c * cu - s * cv;
  out.box.y = s * cu + c * cv;
  const double bottom = zmin - ground_margin_m;  // points this close to the road were removed as ground
  out.box.z = 0.5 * (bottom + zmax);
  out.box.h = zmax - bottom;
  out.box.l = std::max(l, 0.05);
  out.box.w = std::max(w, 0.05);
  out.box.yaw = yaw;
  out.range_m = std::hypot(out.box.x, out.box.y);
  return out;
}

}  // namespace mot3d::detect
