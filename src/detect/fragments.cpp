// Merging the fragments of one object that the neighbour rule leaves apart. Scan lines on a
// car's roof and bonnet, seen from above, lie r^2 * beam step / height apart (0.3 m at 6 m
// for an HDL-64), far beyond a neighbour distance that must keep two people 0.3 m apart; the
// side of a cyclist seen edge on breaks into slivers along the line of sight. Such pieces are
// merged when the union still fits a car's footprint and one is flat or they are lined up
// along the ray; a car's rear (or front) below its cabin's face, set back by the boot (or
// bonnet), merges across a larger gap when the two are stacked along the ray and as wide. A
// bicycle's thin wheel, apart from its rider, takes the rider's pieces along the ray into a
// union no larger than a cyclist.
#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"
#include "mot3d/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

namespace mot3d::detect {

namespace {

struct Extent {
  float x0, x1, y0, y1, z0, z1;
  void add(const Extent& o) {
    x0 = std::min(x0, o.x0), x1 = std::max(x1, o.x1), y0 = std::min(y0, o.y0), y1 = std::max(y1, o.y1);
    z0 = std::min(z0, o.z0), z1 = std::max(z1, o.z1);
  }
  double long_side() const { return std::max(x1 - x0, y1 - y0); }
  double diagonal() const { return std::hypot(x1 - x0, y1 - y0); }
  double height() const { return z1 - z0; }
};

Extent extent_of(const pointcloud::PointCloud& c, const std::vector<int>& idx) {
  const auto f = static_cast<std::size_t>(idx.front());
  Extent e{c.x[f], c.x[f], c.y[f], c.y[f], c.z[f], c.z[f]};
  for (int i : idx) {
    const auto u = static_cast<std::size_t>(i);
    e.add({c.x[u], c.x[u], c.y[u], c.y[u], c.z[u], c.z[u]});
  }
  return e;
}

using P2 = Eigen::Vector2d;

// Extents (metres) of planar points along the heading `deg` degrees and across it.
std::pair<double, double> extents_at(const std::vector<P2>& pts, int deg) {
  const double ca = std::cos(deg * kPi / 180), sa = std::sin(deg * kPi / 180);
  double u0 = std::numeric_limits<double>::max(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const P2& p : pts) {
    const double u = ca * p.x() + sa * p.y(), v = -sa * p.x() + ca * p.y();
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  return {u1 - u0, v1 - v0};
}

// Headings 3 degrees apart: a quarter turn covers both sides of a rectangle.
constexpr int kStepDeg = 3;

// The smallest width of a piece on the ground plane (a wheel seen from any side is thin).
double thickness(const std::vector<P2>& hull) {
  double best = std::numeric_limits<double>::max();
  for (int d = 0; d < 90; d += kStepDeg) {
    const auto [a, b] = extents_at(hull, d);
    best = std::min({best, a, b});
  }
  return best;
}

// Whether some heading puts the points in a rectangle at most max_l by max_w metres: the
// union of two pieces must fit an object's footprint, not only its diagonal (two cars
// parked side by side a metre apart fit a car's diagonal).
bool fits(const std::vector<P2>& hull, double max_l, double max_w) {
  for (int d = 0; d < 90; d += kStepDeg) {
    const auto [a, b] = extents_at(hull, d);
    if (std::max(a, b) <= max_l && std::min(a, b) <= max_w) return true;
  }
  return false;
}

std::vector<P2> hull_of(const pointcloud::PointCloud& c, const std::vector<int>& idx) {
  std::vector<P2> pts;
  pts.reserve(idx.size());
  for (int i : idx) pts.emplace_back(c.x[static_cast<std::size_t>(i)], c.y[static_cast<std::size_t>(i)]);
  return convex_hull(std::move(pts));
}

std::vector<P2> joined_hull(const std::vector<P2>& a, const std::vector<P2>& b) {
  std::vector<P2> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  return convex_hull(std::move(pts));
}

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

}  // namespace

void merge_fragments(const pointcloud::PointCloud& cloud, std::vector<std::vector<int>>& clusters, const DetectorConfig& cfg) {
  const double gap = cfg.cluster.fragment_gap_m;
  if (gap <= 0 || clusters.size() < 2) return;
  const ClassShape& car = cfg.classify.car;
  const double max_diag = std::hypot(car.length_m[1], car.width_m[1]);
  const double max_height = car.height_m[1] + cfg.ground.distance_threshold_m;
  constexpr std::size_t kMaxPoints = 3000;  // larger clusters are no fragment (and the pair search is quadratic)
  std::vector<Extent> ext;
  std::vector<bool> candidate(clusters.size());
  std::vector<double> across(clusters.size(), 0);  // extent across the line of sight, metres
  std::vector<double> bearing(clusters.size(), 0), bearing_lo(clusters.size(), 0), bearing_hi(clusters.size(), 0);  // radians
  std::vector<double> range(clusters.size(), 0);  // of the box centre, metres
  // A bicycle's wheel: a thin, low piece that the neighbour rule leaves apart from its rider.
  const double wheel_width = cfg.cluster.wheel_max_width_m;
  const double sensor_height_m =
      cfg.ground.sensor_height_m > 0 ? cfg.ground.sensor_height_m : GroundConfig::kFallbackSensorHeightM;
  std::vector<char> wheel(clusters.size(), 0);
  const ClassShape& cyc = cfg.classify.cyclist;
  const double cyclist_diag = std::hypot(cyc.length_m[1], cyc.width_m[1]);
  const double cyclist_height = cyc.height_m[1] + cfg.ground.distance_threshold_m;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    ext.push_back(extent_of(cloud, clusters[k]));
    const double cx = 0.5 * (ext[k].x0 + ext[k].x1), cy = 0.5 * (ext[k].y0 + ext[k].y1), r = std::max(1e-6, std::hypot(cx, cy));
    double lo = 1e9, hi = -1e9, alo = 1e9, ahi = -1e9;
    for (int i : clusters[k]) {
      const auto u = static_cast<std::size_t>(i);
      const double v = (-cy * cloud.x[u] + cx * cloud.y[u]) / r;
      const double along = (cx * cloud.x[u] + cy * cloud.y[u]) / r;
      const double a = std::atan2(v, std::max(along, 1e-6));  // bearing from the centre's
      lo = std::min(lo, v), hi = std::max(hi, v);
      alo = std::min(alo, a), ahi = std::max(ahi, a);
    }
    across[k] = hi - lo;
    bearing[k] = std::atan2(cy, cx), bearing_lo[k] = alo, bearing_hi[k] = ahi, range[k] = r;
    candidate[k] = clusters[k].size() <= kMaxPoints && ext[k].diagonal() <= max_diag && ext[k].height() <= max_height;
    // A wheel (0.7 m across) seen from any side: 0.3 to 0.8 m high, 0.9 m long at most, its
    // foot within 0.45 m of the road under the sensor (the ground filter takes its lowest
    // 0.2 m; a wheel stands on the road) and thin, yet longer than a voxel: a single column
    // of returns (a pole's or a leg's edge) lies within one.
    wheel[k] = wheel_width > 0 && clusters[k].size() <= 300 && ext[k].height() >= 0.3 && ext[k].height() <= 0.8 &&
               ext[k].long_side() > cfg.voxel_leaf_m && ext[k].long_side() <= 0.9 &&
               ext[k].z0 <= -sensor_height_m + 0.45 &&
               thickness(hull_of(cloud, clusters[k])) <= wheel_width;
  }
  struct Pair {
    double d;
    int a, b;
    bool radial;
    bool stacked;  ///< beyond `gap`, joined as stacked faces
  };
  // Two faces of one stepped body seen end on: their bearings span most of the same width,
  // the far one shows above the near one and lies behind it along the line of sight.
  const double stacked_gap = std::max(gap, cfg.cluster.fragment_stacked_gap_m);
  auto stacked = [&](std::size_t a, std::size_t b) {
    if (cfg.cluster.fragment_stacked_gap_m <= 0) return false;
    const std::size_t near = range[a] <= range[b] ? a : b, far = near == a ? b : a;
    if (ext[far].z0 < ext[near].z1 - 0.15) return false;
    const double shift = wrap_angle(bearing[far] - bearing[near]);
    const double lo = std::max(bearing_lo[near], bearing_lo[far] + shift), hi = std::min(bearing_hi[near], bearing_hi[far] + shift);
    const double wider = std::max(bearing_hi[near] - bearing_lo[near], bearing_hi[far] - bearing_lo[far]);
    return wider > 0 && hi - lo >= 0.7 * wider;
  };
  std::vector<Pair> pairs;
  for (std::size_t a = 0; a < clusters.size(); ++a) {
    if (!candidate[a]) continue;
    for (std::size_t b = a + 1; b < clusters.size(); ++b) {
      if (!candidate[b]) continue;
      const Extent &A = ext[a], &B = ext[b];
      const double gx = std::max({0.0f, A.x0 - B.x1, B.x0 - A.x1}), gy = std::max({0.0f, A.y0 - B.y1, B.y0 - A.y1});
      const double box_gap = std::hypot(gx, gy);
      if (box_gap > stacked_gap || (box_gap > gap && !stacked(a, b))) continue;
      Extent u = A;
      u.add(B);
      if (u.diagonal() > max_diag || u.height() > max_height) continue;
      // Closest pair of points on the ground plane.
      double best = stacked_gap * stacked_gap + 1e-9;
      std::size_t pa = 0, pb = 0;
      for (int i : clusters[a])
        for (int j : clusters[b]) {
          const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
          const double dx = cloud.x[ui] - cloud.x[uj], dy = cloud.y[ui] - cloud.y[uj], d2 = dx * dx + dy * dy;
          if (d2 < best) best = d2, pa = ui, pb = uj;
        }
      if (best > stacked_gap * stacked_gap) continue;
      const double dx = cloud.x[pb] - cloud.x[pa], dy = cloud.y[pb] - cloud.y[pa];
      const double rx = 0.5 * (cloud.x[pa] + cloud.x[pb]), ry = 0.5 * (cloud.y[pa] + cloud.y[pb]);
      const double norm = std::hypot(dx, dy) * std::hypot(rx, ry);
      const double max_angle = cfg.cluster.fragment_radial_deg * kPi / 180;
      const bool radial = max_angle > 0 && norm > 0 && std::abs(dx * rx + dy * ry) / norm >= std::cos(max_angle);
      if (best > gap * gap && !(radial && stacked(a, b))) continue;
      pairs.push_back({std::sqrt(best), static_cast<int>(a), static_cast<int>(b), radial, best > gap * gap});
    }
  }
  if (pairs.empty()) return;
  std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
    return p.d != q.d ? p.d < q.d : p.a != q.a ? p.a < q.a : p.b < q.b;
  });
  std::vector<int> parent(clusters.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<Extent> group = ext;
  std::vector<char> has_wheel = wheel;
  std::vector<std::vector<P2>> hull(clusters.size());
  for (const Pair& p : pairs)
    for (int k : {p.a, p.b})
      if (hull[static_cast<std::size_t>(k)].empty()) hull[static_cast<std::size_t>(k)] = hull_of(cloud, clusters[static_cast<std::size_t>(k)]);
  // Twice: a rider's pieces join each other once a wheel has joined one of them.
  for (int pass = 0; pass < 2; ++pass) {
    for (const Pair& p : pairs) {
      const int ra = root(parent, p.a), rb = root(parent, p.b);
      if (ra == rb) continue;
      const Extent &A = group[static_cast<std::size_t>(ra)], &B = group[static_cast<std::size_t>(rb)];
      Extent both = A;
      both.add(B);
      // A wheel and the rest of a bicycle and its rider: the union no larger than a cyclist.
      const bool cyclist_parts = (has_wheel[static_cast<std::size_t>(ra)] || has_wheel[static_cast<std::size_t>(rb)]) &&
                                 p.radial && p.d <= gap && both.diagonal() <= cyclist_diag && both.height() <= cyclist_height;
      if (pass == 1 && !cyclist_parts) continue;
      // A person-sized piece (tall, at most a pedestrian long) joins only along the line of
      // sight, and only when it is a sliver across it (a face seen edge on; a person's front
      // is wider): people beside a car or each other stay apart.
      const double person = cfg.classify.pedestrian.length_m[1];
      auto is_person = [&](const Extent& e, int piece) {
        return e.height() >= 1.0 && e.long_side() <= person && across[static_cast<std::size_t>(piece)] > 0.3;
      };
      auto sliver = [&](const Extent& e) { return e.height() >= 1.0 && e.long_side() <= person; };
      if (!p.stacked && !cyclist_parts) {  // stacked faces were told apart from people on the pieces themselves
        if (is_person(A, p.a) || is_person(B, p.b)) continue;
        if ((sliver(A) || sliver(B)) && !p.radial) continue;
        // Two long faces side by side are not joined: they are two objects (car fronts in a
        // parking row, a cyclist beside a parked car) more often than one split face, which
        // the clustering's merge_gap_m already rejoins.
        const bool flat = A.height() < 0.7 || B.height() < 0.7;
        if (!flat && !p.radial) continue;
      }
      if (both.diagonal() > max_diag || both.height() > max_height) continue;
      std::vector<P2> joined = joined_hull(hull[static_cast<std::size_t>(ra)], hull[static_cast<std::size_t>(rb)]);
      if (!fits(joined, car.length_m[1], car.width_m[1])) continue;
      if (cyclist_parts && !fits(joined, cyc.length_m[1], cyc.width_m[1])) continue;
      const int lo = std::min(ra, rb), hi = std::max(ra, rb);
      hull[static_cast<std::size_t>(lo)] = std::move(joined);
      parent[static_cast<std::size_t>(hi)] = lo;
      group[static_cast<std::size_t>(lo)] = both;
      has_wheel[static_cast<std::size_t>(lo)] = has_wheel[static_cast<std::size_t>(ra)] || has_wheel[static_cast<std::size_t>(rb)];
    }
  }
  std::vector<std::vector<int>> merged;
  std::vector<int> slot(clusters.size(), -1);
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const auto r = static_cast<std::size_t>(root(parent, static_cast<int>(k)));
    if (slot[r] < 0) slot[r] = static_cast<int>(merged.size()), merged.emplace_back();
    auto& m = merged[static_cast<std::size_t>(slot[r])];
    m.insert(m.end(), clusters[k].begin(), clusters[k].end());
  }
  for (auto& m : merged) std::sort(m.begin(), m.end());
  clusters = std::move(merged);
}

}  // namespace mot3d::detect
