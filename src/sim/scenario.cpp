#include "mot3d/sim/scenario.hpp"

#include "mot3d/field_error.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/footprint.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/strings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mot3d::sim {

namespace {

// Advances a state by dt at constant speed and yaw rate (exact CTRV step).
void ctrv_step(MotionState& s, double dt) {
  const double v = s.speed, w = s.yaw_rate, th = s.pose.yaw;
  if (std::abs(w) < 1e-9) {
    s.pose.x += v * std::cos(th) * dt;
    s.pose.y += v * std::sin(th) * dt;
  } else {
    s.pose.x += v / w * (std::sin(th + w * dt) - std::sin(th));
    s.pose.y += v / w * (std::cos(th) - std::cos(th + w * dt));
  }
  s.pose.yaw = wrap_angle(th + w * dt);
}

// Advances through (part of) a segment. With acceleration there is no closed form, so
// small sub-steps use the mid-step speed (error ~ (a dt)^2, far below a millimetre).
void advance(MotionState& s, double accel, double dt) {
  if (accel == 0) {
    ctrv_step(s, dt);
    return;
  }
  const double sub = 0.01;  // seconds
  double done = 0;
  while (done < dt) {
    const double h = std::min(sub, dt - done);
    const double v0 = s.speed;
    const double v1 = std::max(0.0, v0 + accel * h);
    s.speed = 0.5 * (v0 + v1);
    ctrv_step(s, h);
    s.speed = v1;
    done += h;
  }
}

}  // namespace

std::optional<MotionState> motion_state(const Motion& m, double t) {
  if (t < m.spawn_time - 1e-9 || t > m.despawn_time + 1e-9) return std::nullopt;
  MotionState s;
  s.pose = m.start;
  s.speed = m.speed;
  double remaining = std::max(0.0, t - m.spawn_time);
  for (const auto& seg : m.segments) {
    if (seg.speed) s.speed = *seg.speed;
    if (seg.heading) s.pose.yaw = wrap_angle(*seg.heading);
    s.yaw_rate = seg.yaw_rate;
    const double dt = std::min(remaining, seg.duration);
    advance(s, seg.accel, dt);
    remaining -= dt;
    if (remaining <= 0) return s;
  }
  s.yaw_rate = 0;
  ctrv_step(s, remaining);
  return s;
}

const NameTable<ActorType>& actor_type_names() {
  static const NameTable<ActorType> t{{"Car", ActorType::Car}, {"Truck", ActorType::Truck},
                                      {"Pedestrian", ActorType::Pedestrian}, {"Cyclist", ActorType::Cyclist}};
  return t;
}

const NameTable<Shape>& shape_names() {
  static const NameTable<Shape> t{{"box", Shape::Box},   {"car", Shape::Car},   {"truck", Shape::Truck},
                                  {"van", Shape::Van},   {"tree", Shape::Tree}, {"sign", Shape::Sign},
                                  {"shelter", Shape::Shelter}, {"person", Shape::Person}, {"cyclist", Shape::Cyclist}};
  return t;
}

ShapeLimits shape_limits(Shape shape) {
  const double any = io::limits::kMaxSensorCoordinate_m;
  switch (shape) {
    case Shape::Box: return {any, any, any};
    case Shape::Car: return {8, 3, 3};          // the largest SUVs and pick-ups
    case Shape::Truck: return {io::limits::kMaxBoxSize_m, 3.5, 5};  // road legal width and height
    case Shape::Van: return {8, 3, 3.5};
    case Shape::Tree: return {20, 20, 40};      // crown diameter, height
    case Shape::Sign: return {1, 4, 8};         // plate thickness, width, height with post
    case Shape::Shelter: return {20, 5, 5};
    case Shape::Person: return {1.5, 1.5, 2.5};
    case Shape::Cyclist: return {3, 1.5, 2.5};  // a cargo or tandem bicycle
  }
  return {any, any, any};
}

const char* to_string(ActorType t) { return name_in(actor_type_names(), t); }

std::optional<Category> detected_category(ActorType t) {
  switch (t) {
    case ActorType::Car: return Category::Car;
    case ActorType::Pedestrian: return Category::Pedestrian;
    case ActorType::Cyclist: return Category::Cyclist;
    case ActorType::Truck: return std::nullopt;
  }
  return std::nullopt;
}

int LidarConfig::columns() const {
  return std::max(1, static_cast<int>(std::lround(2.0 * kPi / azimuth_step)));
}

int Scenario::num_frames() const {
  return std::max(1, static_cast<int>(std::floor(duration * frame_rate + 1e-9)));
}

namespace {

// Each rule names the YAML key it concerns (FieldError), so the scenario reader can give
// its line. Actors and static objects are named by their list ("actors", "static"): one
// item of the file may stand for several (repeat).
void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw FieldError(field, what);
}

// Sizes are bounded by physics, whatever is simulated (clouds or only labels): an actor is
// at most io::limits::kMaxBoxSize_m a side, as every box a label file may hold (the longest
// road vehicles are < 60 m), so what the simulator writes can be read back; a static object
// (a wall, a building) at most the sensor range bound, io::limits::kMaxSensorCoordinate_m.
std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

void validate_size(double l, double w, double h, double max_m, const std::string& field, const std::string& who) {
  require(l > 0 && w > 0 && h > 0, field, who + ": size must be > 0");
  require(l <= max_m && w <= max_m && h <= max_m, field,
          who + ": size [" + metres(l) + ", " + metres(w) + ", " + metres(h) + "] m exceeds " + metres(max_m) + " m a side");
}

void validate_shape_size(Shape shape, double l, double w, double h, const std::string& field, const std::string& who) {
  const ShapeLimits m = shape_limits(shape);
  require(l <= m.l_m && w <= m.w_m && h <= m.h_m, field,
          who + ": a " + name_in(shape_names(), shape) + " of [" + metres(l) + ", " + metres(w) + ", " + metres(h) +
              "] m exceeds [" + metres(m.l_m) + ", " + metres(m.w_m) + ", " + metres(m.h_m) + "] m");
}

void validate_motion(const Motion& m, const std::string& field, const std::string& who) {
  require(std::isfinite(m.start.x) && std::isfinite(m.start.y) && std::isfinite(m.start.yaw), field,
          who + ": start pose must be finite");
  require(m.speed >= 0 && std::isfinite(m.speed), field, who + ": speed must be >= 0");
  require(m.despawn_time >= m.spawn_time, field, who + ": despawn time before spawn time");
  for (const auto& s : m.segments) {
    require(s.duration > 0 && std::isfinite(s.duration), field, who + ": segment duration must be > 0");
    require(!s.speed || *s.speed >= 0, field, who + ": segment speed must be >= 0");
  }
}

// Two actors may not stand in one place: a cyclist riding through parked cars or a car
// through a crowd is a scene no sensor can see, and its clusters merge. Checked at every
// frame; boxes may touch (overlap under 0.01 square metres). Statics are not checked: a
// person under a shelter's roof or a tree's crown is inside its box.
void check_no_overlap(const Scenario& s) {
  constexpr double kMaxOverlap_m2 = 0.01;
  struct Placed {
    std::size_t actor;
    Box3D box;
    double radius;  // half the footprint diagonal, metres
  };
  std::vector<Placed> here;
  for (int f = 0; f < s.num_frames(); ++f) {
    const double t = f / s.frame_rate;
    here.clear();
    for (std::size_t i = 0; i < s.actors.size(); ++i) {
      const Actor& a = s.actors[i];
      const auto st = motion_state(a.motion, t);
      if (!st) continue;
      Box3D b;
      b.x = st->pose.x, b.y = st->pose.y, b.l = a.l, b.w = a.w, b.h = a.h, b.yaw = st->pose.yaw;
      here.push_back({i, b, 0.5 * std::hypot(a.l, a.w)});
    }
    for (std::size_t i = 0; i < here.size(); ++i)
      for (std::size_t j = i + 1; j < here.size(); ++j) {
        const Box3D &a = here[i].box, &b = here[j].box;
        if (std::hypot(a.x - b.x, a.y - b.y) >= here[i].radius + here[j].radius) continue;
        std::array<double, 4> ax, ay, bx, by;
        footprint_corners(a, ax, ay);
        footprint_corners(b, bx, by);
        const double area = convex_quad_intersection(ax, ay, bx, by);
        if (area <= kMaxOverlap_m2) continue;
        char m[256];
        std::snprintf(m, sizeof m, "actors %s and %s overlap by %.2f m^2 at t = %.2f s (around x %.1f m, y %.1f m)",
                      quoted_value(s.actors[here[i].actor].name).c_str(), quoted_value(s.actors[here[j].actor].name).c_str(),
                      area, t, 0.5 * (a.x + b.x), 0.5 * (a.y + b.y));
        require(false, "actors." + std::to_string(here[j].actor), m);
      }
  }
}

}  // namespace

void validate(const Scenario& s) {
  require(s.duration > 0, "duration_s", "duration must be > 0");
  require(s.frame_rate > 0 && s.frame_rate <= 1000, "frame_rate_hz", "frame rate must be in (0, 1000] Hz");
  require(s.num_frames() <= 100000, "duration_s", "too many frames (duration x frame rate > 100000)");
  validate_motion(s.ego, "ego", "ego");
  for (const auto& a : s.actors) {
    validate_size(a.l, a.w, a.h, io::limits::kMaxBoxSize_m, "actors", "actor " + quoted_value(a.name));
    validate_shape_size(a.shape, a.l, a.w, a.h, "actors", "actor " + quoted_value(a.name));
    validate_motion(a.motion, "actors", "actor " + a.name);
  }
  check_no_overlap(s);
  for (const auto& o : s.statics) {
    validate_size(o.l, o.w, o.h, io::limits::kMaxSensorCoordinate_m, "static", "static " + quoted_value(o.name));
    validate_shape_size(o.shape, o.l, o.w, o.h, "static", "static " + quoted_value(o.name));
  }
  const auto& L = s.lidar;
  require(L.beams >= 1 && L.beams <= 512, "lidar.beams", "lidar beams must be in [1, 512]");
  require(L.elevation_max >= L.elevation_min, "lidar.elevation_max_deg", "lidar elevation max < min");
  require(L.elevation_min > -kPi / 2 && L.elevation_max < kPi / 2, "lidar.elevation_min_deg",
          "lidar elevations within +-90 deg");
  require(L.azimuth_step > 1e-4 && L.azimuth_step <= kPi, "lidar.azimuth_step_deg", "lidar azimuth step out of range");
  require(L.max_range > L.min_range && L.min_range >= 0, "lidar.max_range_m", "lidar ranges: need 0 <= min < max");
  require(L.height > 0, "lidar.height_m", "lidar height must be > 0");
  require(L.range_noise >= 0, "lidar.range_noise_m", "lidar range noise must be >= 0");
  require(L.dropout >= 0 && L.dropout <= 1, "lidar.dropout", "lidar dropout must be in [0, 1]");
  const auto& C = s.camera;
  require(C.fov > 0 && C.fov < kPi, "camera.fov_deg", "camera fov must be in (0, 180) deg");
  require(C.focal > 0 && C.width > 0 && C.height > 0, "camera", "camera focal, width, height must be > 0");
  require(s.labels.max_range > 0, "labels.max_range_m", "labels max range must be > 0");
  require(s.detector.fp_range_max >= s.detector.fp_range_min && s.detector.fp_range_min >= 0,
          "detector.false_positive_range_m", "detector false positive range: need 0 <= min <= max");
  for (const auto& d : s.detector.classes) {
    require(d.p_max >= 0 && d.p_max <= 1, "detector", "detector p_max must be in [0, 1]");
    require(d.points_half > 0, "detector", "detector points_half must be > 0");
    require(d.min_points >= 0, "detector", "detector min_points must be >= 0");
    require(d.position_sigma >= 0 && d.position_sigma_per_m >= 0 && d.size_sigma_rel >= 0 &&
                d.yaw_sigma >= 0 && d.yaw_sigma_per_m >= 0 && d.score_noise >= 0,
            "detector", "detector noise levels must be >= 0");
    require(d.flip_probability >= 0 && d.flip_probability <= 1, "detector", "detector flip probability in [0, 1]");
    require(d.false_positives_per_frame >= 0 && d.false_positives_per_frame <= 100, "detector",
            "detector false positives per frame in [0, 100]");
    require(d.fp_score_min <= d.fp_score_max, "detector", "detector false positive score: min > max");
    require(d.score_error_scale > 0, "detector", "detector score error scale must be > 0");
  }
}

}  // namespace mot3d::sim
