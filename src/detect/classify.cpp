// Class from the box the points fill, a score from how well the size matches the class
// and how many points back it. Partly seen objects are smaller than they are, so only
// sizes *above* a class's prior are penalised; height is seen fully and counts both ways.
#include "mot3d/angles.hpp"
#include "mot3d/detect/detector.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::detect {

namespace {

bool inside(double v, const std::array<double, 2>& w) { return v >= w[0] && v <= w[1]; }

// Shape likelihood in (0, 1]: height both ways, footprint only when larger than the prior.
double shape_score(const ClusterBox& s, const ClassShape& c, double height_sigma_m) {
  const double dh = (s.box.h - c.prior_lwh_m[2]) / height_sigma_m;
  const double dl = std::max(0.0, s.box.l - c.prior_lwh_m[0]) / (0.25 * c.prior_lwh_m[0]);
  const double dw = std::max(0.0, s.box.w - c.prior_lwh_m[1]) / (0.25 * c.prior_lwh_m[1]);
  return std::exp(-0.5 * (dh * dh + dl * dl + dw * dw));
}

// Points expected on an object at range r: beams and columns both thin out as 1/r.
double density_score(const ClusterBox& s, const ClassShape& c) {
  const double r = std::max(s.range_m, 1.0);
  const double expected = c.full_score_points * std::min(1.0, (10.0 / r) * (10.0 / r));
  return std::min(1.0, s.points / std::max(expected, 3.0));
}

// Grows a side of the seen box to `target` metres along unit axis (ax, ay), moving the
// centre away from the sensor: the unseen part of an object is on its far side. An axis
// within 10 degrees of square to the line of sight has no far side: both ends are in view
// as much, so the side grows about its centre.
void grow(Box3D& b, double& side, double target, double ax, double ay) {
  if (side >= target) return;
  const double along = (ax * b.x + ay * b.y) / std::max(std::hypot(b.x, b.y), 1e-9);  // cosine to the sight
  const double sign = std::abs(along) < std::sin(10 * kPi / 180) ? 0.0 : along >= 0 ? 1.0 : -1.0;
  const double shift = 0.5 * (target - side) * sign;
  b.x += shift * ax;
  b.y += shift * ay;
  side = target;
}

// A footprint no larger than a cyclist's whose long side runs along the line of sight.
bool narrow_along_sight(const ClusterBox& s, const ClassifyConfig& cfg) {
  if (cfg.car_narrow_along_sight_deg <= 0 || s.box.l > cfg.cyclist.length_m[1] || s.box.w > cfg.cyclist.width_m[1]) return false;
  const double r = std::hypot(s.box.x, s.box.y);
  if (r <= 0) return false;
  const double cos_angle = std::abs(std::cos(s.box.yaw) * s.box.x + std::sin(s.box.yaw) * s.box.y) / r;
  return cos_angle >= std::cos(cfg.car_narrow_along_sight_deg * kPi / 180);
}

}  // namespace

bool top_cut(double top_z_m, double top_range_m, const DetectorConfig& cfg) {
  const double margin = cfg.classify.top_cut_margin_m;
  if (margin <= 0) return false;
  const double deg = kPi / 180;
  if (top_z_m >= top_range_m * std::tan(cfg.classify.fov_top_deg * deg) - margin) return true;  // the upper beam
  return top_z_m >= cfg.crop.max_z_m - margin - top_range_m * std::tan(cfg.classify.beam_step_deg * deg);  // the crop
}

bool surely_unknown(double extent_x_m, double extent_y_m, double height_m, const ClassifyConfig& cfg) {
  const double min_length = std::max(extent_x_m, extent_y_m) / std::sqrt(2.0) - 1e-6;  // slack: float rounding
  if (min_length > cfg.max_footprint_m) return true;
  for (const ClassShape* c : {&cfg.car, &cfg.pedestrian, &cfg.cyclist})
    if (min_length <= c->length_m[1] && inside(height_m, c->height_m)) return false;
  return true;
}

Detection classify_cluster(const ClusterBox& seen, const ClassifyConfig& cfg, DropRule* dropped_by,
                           std::optional<Box3D>* other_reading) {
  if (other_reading) other_reading->reset();
  Detection d;
  d.box = seen.box;
  auto drop = [&](DropRule why) {
    if (dropped_by) *dropped_by = why;
    return d;
  };
  if (seen.box.l > cfg.max_footprint_m) return drop(DropRule::Footprint);  // walls, building fronts, hedges
  struct Option {
    Category cat;
    const ClassShape* shape;
    double height_sigma_m;
  };
  const Option options[] = {{Category::Car, &cfg.car, 0.3},
                            {Category::Pedestrian, &cfg.pedestrian, 0.25},
                            {Category::Cyclist, &cfg.cyclist, 0.2}};
  double best = 0;
  const Option* pick = nullptr;
  bool car_shape_rule = false;  // the Car window fitted but a car rule said no
  const bool flat_top = cfg.car_min_top_step_m > 0 && seen.box.l >= 2.5 && seen.top_step_m < cfg.car_min_top_step_m;  // a hedge, a wall, a fence
  for (const Option& o : options) {
    const ClassShape& c = *o.shape;
    if (!inside(seen.box.l, c.length_m) || !inside(seen.box.w, c.width_m) || !inside(seen.box.h, c.height_m)) continue;
    if (o.cat == Category::Car && (flat_top || narrow_along_sight(seen, cfg))) {
      car_shape_rule = true;
      continue;
    }
    const double s = shape_score(seen, c, o.height_sigma_m);
    if (s > best) best = s, pick = &o;
  }
  if (!pick) return drop(car_shape_rule ? DropRule::CarShape : DropRule::SizeWindow);
  // A person-sized view whose wheel is nearer than its rider: a cyclist end on.
  const bool cyclist_end_on = pick->cat == Category::Pedestrian && cfg.cyclist_min_depth_step_m > 0 &&
                              seen.depth_step_m >= cfg.cyclist_min_depth_step_m && inside(seen.box.h, cfg.cyclist.height_m);
  // A rider's head a metre above the wheels ahead and behind: a cyclist seen from the side,
  // which the sizes alone give to a car's face or a person mid-stride.
  const ClassShape& cyc = cfg.cyclist;
  const bool rider_step = cfg.cyclist_min_top_step_m > 0 && std::isfinite(seen.top_step_m) &&
                          seen.top_step_m >= cfg.cyclist_min_top_step_m && seen.box.l <= cyc.length_m[1] &&
                          seen.box.w <= cyc.width_m[1] && inside(seen.box.h, cyc.height_m) &&
                          ((pick->cat == Category::Car && seen.box.l < cfg.car.prior_lwh_m[1] + 0.5) ||
                           (pick->cat == Category::Pedestrian && seen.box.l > cfg.pedestrian.prior_lwh_m[0]));
  if (cyclist_end_on || rider_step) {
    pick = std::find_if(std::begin(options), std::end(options), [](const Option& o) { return o.cat == Category::Cyclist; });
    best = shape_score(seen, *pick->shape, pick->height_sigma_m);
  }
  const double score = std::sqrt(best) * (0.3 + 0.7 * density_score(seen, *pick->shape));
  if (!(score >= cfg.min_score)) return drop(DropRule::LowScore);
  d.category = pick->cat;
  d.score = std::clamp(score, 1e-3, 1.0);

  // Complete the footprint with the class prior.
  Box3D& b = d.box;
  const ClassShape& c = *pick->shape;
  if (pick->cat == Category::Car && b.l < c.prior_lwh_m[1] + 0.5) {
    d.score *= cfg.car_ambiguous_score_factor;  // its heading is a guess
    // Both seen sides fit the car's width: which one is its length cannot be told from the
    // sizes. Without the rule, a flat face (under 1 m deep) is a front or back; with it, the
    // length runs along the side nearer the line of sight (cars ahead, behind, oncoming).
    const double along = std::abs(std::cos(b.yaw) * b.x + std::sin(b.yaw) * b.y);   // |l axis . sight|
    const double across = std::abs(-std::sin(b.yaw) * b.x + std::cos(b.yaw) * b.y);  // |w axis . sight|
    bool swap = cfg.car_length_along_sight ? across > along : b.w < 1.0;
    // Before that: the side along which the top steps from bonnet or boot to roof is the
    // length (a car front or back on, as in a parking row, shows the step across its face's
    // depth). Both sides need two 0.4 m slices for a profile.
    const double margin = cfg.car_length_by_profile_m;
    if (margin > 0 && b.w >= 0.8) {
      if (seen.top_step_across_m > seen.top_step_m + margin) swap = true;
      else if (seen.top_step_m > seen.top_step_across_m + margin) swap = false;
    }
    const auto turn = [](Box3D& x) {
      std::swap(x.l, x.w);
      x.yaw = wrap_angle(x.yaw + kPi / 2);
      if (x.yaw > kPi / 2) x.yaw -= kPi;
    };
    Box3D other = b;
    turn(swap ? b : other);
    if (other_reading) {
      const double ox = std::cos(other.yaw), oy = std::sin(other.yaw);
      grow(other, other.l, pick->shape->prior_lwh_m[0], ox, oy);
      grow(other, other.w, pick->shape->prior_lwh_m[1], -oy, ox);
      *other_reading = other;
    }
  }
  if (cyclist_end_on) {  // its length runs along the line of sight
    const double bearing = std::atan2(b.y, b.x), c = std::abs(std::cos(b.yaw - bearing)), s = std::abs(std::sin(b.yaw - bearing));
    const double along = std::max(b.l * c, b.w * s), across = std::max(b.l * s, b.w * c);  // the seen box's larger projections
    b.yaw = bearing;
    if (b.yaw > kPi / 2) b.yaw -= kPi;
    if (b.yaw <= -kPi / 2) b.yaw += kPi;
    b.l = along, b.w = across;
  }
  const double ax = std::cos(b.yaw), ay = std::sin(b.yaw);
  grow(b, b.l, c.prior_lwh_m[0], ax, ay);
  grow(b, b.w, c.prior_lwh_m[1], -ay, ax);
  return d;
}

}  // namespace mot3d::detect
