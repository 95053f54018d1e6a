#include "mot3d/sim/raycast.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/sim/random.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mot3d::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An object with its rotation cached, so a ray costs one 2D rotation plus slab tests.
struct Prepared {
  Eigen::Vector3d centre;
  double c = 1, s = 0;  // cos, sin of yaw
  Part bounds;
  const std::vector<Part>* parts = nullptr;
};

Prepared prepare(const CastObject& o) {
  Prepared p;
  p.centre = Eigen::Vector3d(o.x, o.y, o.z);
  p.c = std::cos(o.yaw);
  p.s = std::sin(o.yaw);
  const Eigen::Vector3d half(0.5 * o.l, 0.5 * o.w, 0.5 * o.h);
  p.bounds = {-half, half};
  p.parts = &o.parts;
  return p;
}

// Entry distance of the ray into an axis-aligned box, if it enters within (0, max_t].
// A ray starting inside the box is not a hit (the sensor is never inside an object).
std::optional<double> slab(const Part& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                           double max_t) {
  double t0 = -kInf, t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < b.min[k] || o[k] > b.max[k]) return std::nullopt;
      continue;
    }
    const double inv = 1.0 / d[k];
    double a = (b.min[k] - o[k]) * inv, c = (b.max[k] - o[k]) * inv;
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return std::nullopt;
  }
  if (t0 <= 1e-9 || t0 > max_t) return std::nullopt;
  return t0;
}

std::optional<double> intersect_prepared(const Prepared& p, const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& dir, double max_t) {
  // Into the object frame: rotate by -yaw about z.
  const Eigen::Vector3d r = origin - p.centre;
  const Eigen::Vector3d o(p.c * r.x() + p.s * r.y(), -p.s * r.x() + p.c * r.y(), r.z());
  const Eigen::Vector3d d(p.c * dir.x() + p.s * dir.y(), -p.s * dir.x() + p.c * dir.y(), dir.z());
  auto hit = slab(p.bounds, o, d, max_t);
  if (!hit || p.parts->empty()) return hit;
  std::optional<double> best;
  for (const auto& part : *p.parts) {
    auto t = slab(part, o, d, best ? *best : max_t);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

// Which columns and beams an object can be hit by (conservative).
struct Cover {
  int c0 = 0, c1 = -1;  // columns c0..c1, taken modulo the column count
  int b0 = 0, b1 = -1;
};

Cover cover(const CastObject& o, const LidarConfig& L, const std::vector<double>& elev) {
  Cover cv;
  const int C = L.columns(), B = static_cast<int>(elev.size());
  const double d = std::hypot(o.x, o.y);
  const double r = 0.5 * std::hypot(o.l, o.w);
  if (d - r > L.max_range) return cv;
  if (d <= r + 1e-6) {  // the sensor is above or inside the footprint: everything
    cv.c0 = 0;
    cv.c1 = C - 1;
    cv.b0 = 0;
    cv.b1 = B - 1;
    return cv;
  }
  const double half = std::asin(std::min(1.0, r / d));
  const double az = std::atan2(o.y, o.x);
  cv.c0 = static_cast<int>(std::floor((az - half) / L.azimuth_step));
  cv.c1 = static_cast<int>(std::ceil((az + half) / L.azimuth_step));
  if (cv.c1 - cv.c0 >= C) {
    cv.c0 = 0;
    cv.c1 = C - 1;
  }
  const double top = o.z + 0.5 * o.h, bottom = o.z - 0.5 * o.h;
  const double dmin = std::max(d - r, 1e-3), dmax = d + r;
  const double el_hi = top >= 0 ? std::atan2(top, dmin) : std::atan2(top, dmax);
  const double el_lo = bottom <= 0 ? std::atan2(bottom, dmin) : std::atan2(bottom, dmax);
  const double eps = 1e-9;
  cv.b0 = static_cast<int>(std::lower_bound(elev.begin(), elev.end(), el_lo - eps) - elev.begin());
  cv.b1 = static_cast<int>(std::upper_bound(elev.begin(), elev.end(), el_hi + eps) - elev.begin()) - 1;
  return cv;
}

std::vector<double> beam_elevations(const LidarConfig& L) {
  std::vector<double> e(static_cast<std::size_t>(L.beams));
  for (int b = 0; b < L.beams; ++b)
    e[static_cast<std::size_t>(b)] =
        L.beams == 1 ? L.elevation_min
                     : L.elevation_min + (L.elevation_max - L.elevation_min) * b / (L.beams - 1);
  return e;
}

}  // namespace

std::optional<double> intersect(const CastObject& o, const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& dir, double max_t) {
  return intersect_prepared(prepare(o), origin, dir, max_t);
}

std::optional<double> intersect_ground(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                       double ground_z, double max_t) {
  if (dir.z() >= -1e-12 || origin.z() <= ground_z) return std::nullopt;
  const double t = (ground_z - origin.z()) / dir.z();
  if (t <= 0 || t > max_t) return std::nullopt;
  return t;
}

Eigen::Vector3d ray_direction(const LidarConfig& L, int beam, int column) {
  const auto elev = beam_elevations(L);
  const double el = elev[static_cast<std::size_t>(beam)], az = column * L.azimuth_step;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Scan cast_scan(const LidarConfig& L, const std::vector<CastObject>& objects, Rng& rng,
               bool with_points) {
  const int C = L.columns(), B = L.beams;
  const auto elev = beam_elevations(L);
  std::vector<double> ce(elev.size()), se(elev.size());
  for (std::size_t b = 0; b < elev.size(); ++b) {
    ce[b] = std::cos(elev[b]);
    se[b] = std::sin(elev[b]);
  }

  // Per-column candidate lists (compressed rows): object index and beam range.
  struct Entry {
    int object, b0, b1;
  };
  std::vector<Prepared> prepared;
  std::vector<Cover> covers;
  prepared.reserve(objects.size());
  std::vector<int> count(static_cast<std::size_t>(C) + 1, 0);
  for (const auto& o : objects) {
    prepared.push_back(prepare(o));
    covers.push_back(cover(o, L, elev));
    const auto& cv = covers.back();
    if (cv.b1 < cv.b0) continue;
    for (int c = cv.c0; c <= cv.c1; ++c) ++count[static_cast<std::size_t>(((c % C) + C) % C) + 1];
  }
  for (int c = 0; c < C; ++c) count[static_cast<std::size_t>(c) + 1] += count[static_cast<std::size_t>(c)];
  std::vector<Entry> entries(static_cast<std::size_t>(count[static_cast<std::size_t>(C)]));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& cv = covers[i];
    if (cv.b1 < cv.b0) continue;
    for (int c = cv.c0; c <= cv.c1; ++c) {
      const int cc = ((c % C) + C) % C;
      entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(cc)]++)] = {static_cast<int>(i), cv.b0, cv.b1};
    }
  }

  Scan scan;
  scan.returned.assign(objects.size(), 0);
  scan.first_hits.assign(objects.size(), 0);
  scan.potential_hits.assign(objects.size(), 0);
  if (with_points) scan.points.reserve(static_cast<std::size_t>(C) * static_cast<std::size_t>(B) * 4);
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const double ground_z = -L.height;

  for (int c = 0; c < C; ++c) {
    const double az = c * L.azimuth_step;
    const double ca = std::cos(az), sa = std::sin(az);
    const Entry* first = entries.data() + count[static_cast<std::size_t>(c)];
    const Entry* last = entries.data() + count[static_cast<std::size_t>(c) + 1];
    for (int b = 0; b < B; ++b) {
      const auto bi = static_cast<std::size_t>(b);
      const Eigen::Vector3d dir(ce[bi] * ca, ce[bi] * sa, se[bi]);
      double best = intersect_ground(origin, dir, ground_z, L.max_range).value_or(kInf);
      double reflect = L.ground_reflectivity;
      int hit = -1;
      for (const Entry* e = first; e != last; ++e) {
        if (b < e->b0 || b > e->b1) continue;
        auto t = intersect_prepared(prepared[static_cast<std::size_t>(e->object)], origin, dir, L.max_range);
        if (!t) continue;
        ++scan.potential_hits[static_cast<std::size_t>(e->object)];
        if (*t < best) {
          best = *t;
          hit = e->object;
        }
      }
      if (best == kInf) continue;
      if (hit >= 0) {
        ++scan.first_hits[static_cast<std::size_t>(hit)];
        reflect = objects[static_cast<std::size_t>(hit)].reflectivity;
      }
      // Always the same three draws per return, so clouds do not depend on with_points.
      const bool lost = rng.bernoulli(L.dropout);
      const double range = best + L.range_noise * rng.normal();
      const double shade = 0.85 + 0.3 * rng.uniform();
      if (lost || range < L.min_range || range > L.max_range) continue;
      if (hit >= 0) ++scan.returned[static_cast<std::size_t>(hit)];
      if (!with_points) continue;
      const Eigen::Vector3d p = dir * range;
      scan.points.push_back(static_cast<float>(p.x()));
      scan.points.push_back(static_cast<float>(p.y()));
      scan.points.push_back(static_cast<float>(p.z()));
      scan.points.push_back(static_cast<float>(std::clamp(reflect * shade, 0.0, 1.0)));
    }
  }
  return scan;
}

}  // namespace mot3d::sim
