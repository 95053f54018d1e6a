// YAML -> Scenario, with io's strict YAML reader ("file:line: key 'a.b': message",
// unknown keys rejected).
#include "mot3d/sim/scenario_yaml.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/field_error.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/yaml_reader.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace mot3d::sim {

namespace {

constexpr double kDeg = kPi / 180.0;

using io::NumberRange;
using io::YamlMap;
using io::YamlReader;

const NumberRange kAny{};
const NumberRange kNonNeg{0, std::numeric_limits<double>::infinity(), false};
const NumberRange kPos{0, std::numeric_limits<double>::infinity(), true};
const NumberRange kUnit{0, 1, false};

std::string item(const std::string& list, std::size_t i) { return list + "[" + std::to_string(i) + "]"; }

Pose2D read_pose(YamlMap& m) {
  Pose2D p;
  p.x = m.number("x_m", 0);
  p.y = m.number("y_m", 0);
  p.yaw = wrap_angle(m.number("yaw_deg", 0) * kDeg);
  return p;
}

void read_motion(YamlMap& m, Motion& motion) {
  m.mapping("start", [&](YamlMap& s) { motion.start = read_pose(s); });
  motion.speed = m.number("speed_mps", motion.speed, kNonNeg);
  motion.spawn_time = m.number("spawn_s", motion.spawn_time, kNonNeg);
  if (auto d = m.optional_number("despawn_s", kNonNeg)) motion.despawn_time = *d;
  if (motion.despawn_time < motion.spawn_time) m.fail("despawn_s", "is before spawn_s");
  if (!m.has("segments")) return;
  const auto segs = m.get("segments");
  if (!segs.IsSequence()) m.fail("segments", "expected a list");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    YamlMap s(m.reader(), segs[i], item(m.key("segments"), i));
    MotionSegment seg;
    if (!s.has("duration_s")) s.fail_here("missing key 'duration_s'");
    seg.duration = s.number("duration_s", 0, kPos);
    seg.speed = s.optional_number("speed_mps", kNonNeg);
    if (auto h = s.optional_number("heading_deg")) seg.heading = wrap_angle(*h * kDeg);
    seg.accel = s.number("accel_mps2", 0);
    seg.yaw_rate = s.number("yaw_rate_deg_s", 0) * kDeg;
    motion.segments.push_back(seg);
    s.finish();
  }
}

Shape shape_of(YamlMap& m, const char* key, Shape def) {
  const auto n = m.get(key);
  return n.IsDefined() ? m.reader().choice(n, m.key(key), shape_names()) : def;
}

Eigen::Vector3d typical(ActorType t) {
  switch (t) {
    case ActorType::Car: return {4.2, 1.8, 1.5};
    case ActorType::Truck: return {9.0, 2.5, 3.4};
    case ActorType::Pedestrian: return {0.7, 0.6, 1.75};
    case ActorType::Cyclist: return {1.8, 0.6, 1.75};
  }
  return {1, 1, 1};
}

// repeat: {count, offset_m: [dx, dy], delay_s}: copies shifted in space (and, for actors,
// in time): parked rows, rows of poles or trees, groups of people.
struct Repeat {
  int count = 1;
  double dx = 0, dy = 0, delay = 0;
};

Repeat read_repeat(YamlMap& m, bool with_delay) {
  Repeat rep;
  m.mapping("repeat", [&](YamlMap& r) {
    rep.count = r.integer("count", 1, 1, 1000);
    if (r.has("offset_m")) {
      const auto v = r.numbers("offset_m", 2, kAny);
      rep.dx = v[0];
      rep.dy = v[1];
    }
    if (with_delay) rep.delay = r.number("delay_s", 0, kNonNeg);
  });
  return rep;
}

// A size too large for its shape (but not for every object), reported at the item's size_m line.
void check_shape_size(YamlMap& m, Shape shape, const Eigen::Vector3d& size) {
  const ShapeLimits lim = shape_limits(shape);
  if (size.maxCoeff() > io::limits::kMaxBoxSize_m) return;  // absurd for any object: sim::validate's message
  if (size.x() <= lim.l_m && size.y() <= lim.w_m && size.z() <= lim.h_m) return;
  char b[160];
  std::snprintf(b, sizeof b, "[%g, %g, %g] m is too large for a %s (at most [%g, %g, %g] m)", size.x(), size.y(),
                size.z(), name_in(shape_names(), shape), lim.l_m, lim.w_m, lim.h_m);
  if (m.has("size_m")) m.fail("size_m", b);
  m.fail_here(b);
}

// Returns, per actor, the index of the list item it came from (an item may repeat).
std::vector<std::size_t> read_actors(YamlMap& top, Scenario& s) {
  std::vector<std::size_t> item_of;
  const auto list = top.get("actors");
  if (!list.IsSequence()) top.fail("actors", "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlMap m(top.reader(), list[i], item("actors", i));
    Actor a;
    a.name = m.text("name", "actor" + std::to_string(s.actors.size()));
    if (!m.has("type")) m.fail_here("missing key 'type'");
    a.type = m.reader().choice(m.get("type"), m.key("type"), actor_type_names());
    a.shape = shape_of(m, "shape", a.type == ActorType::Car          ? Shape::Car
                                   : a.type == ActorType::Truck      ? Shape::Truck
                                   : a.type == ActorType::Pedestrian ? Shape::Person
                                                                     : Shape::Cyclist);
    Eigen::Vector3d size = typical(a.type);
    if (m.has("size_m")) {
      const auto v = m.numbers("size_m", 3, kPos);
      size = {v[0], v[1], v[2]};
    }
    a.l = size.x();
    a.w = size.y();
    a.h = size.z();
    check_shape_size(m, a.shape, size);
    a.reflectivity = m.number("reflectivity", a.type == ActorType::Pedestrian ? 0.4 : 0.6, kUnit);
    read_motion(m, a.motion);
    const Repeat rep = read_repeat(m, true);
    m.finish();
    for (int k = 0; k < rep.count; ++k) {
      Actor c = a;
      if (rep.count > 1) c.name += "_" + std::to_string(k);
      c.motion.start.x += k * rep.dx;
      c.motion.start.y += k * rep.dy;
      c.motion.spawn_time += k * rep.delay;
      if (std::isfinite(c.motion.despawn_time)) c.motion.despawn_time += k * rep.delay;
      s.actors.push_back(c);
      item_of.push_back(i);
    }
  }
  return item_of;
}

void read_statics(YamlMap& top, Scenario& s) {
  const auto list = top.get("static");
  if (!list.IsSequence()) top.fail("static", "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    YamlMap m(top.reader(), list[i], item("static", i));
    StaticObject o;
    o.name = m.text("name", "static" + std::to_string(s.statics.size()));
    o.shape = shape_of(m, "shape", Shape::Box);
    o.pose = read_pose(m);
    if (!m.has("size_m")) m.fail_here("missing key 'size_m' ([l, w, h])");
    const auto v = m.numbers("size_m", 3, kPos);
    check_shape_size(m, o.shape, {v[0], v[1], v[2]});
    o.l = v[0];
    o.w = v[1];
    o.h = v[2];
    o.base_z = m.number("base_z_m", 0, kNonNeg);
    o.reflectivity = m.number("reflectivity", o.reflectivity, kUnit);
    const Repeat rep = read_repeat(m, false);
    m.finish();
    for (int k = 0; k < rep.count; ++k) {
      StaticObject c = o;
      if (rep.count > 1) c.name += "_" + std::to_string(k);
      c.pose.x += k * rep.dx;
      c.pose.y += k * rep.dy;
      s.statics.push_back(c);
    }
  }
}

void read_lidar(YamlMap& m, LidarConfig& L) {
  L.beams = m.integer("beams", L.beams, 1, 512);
  L.elevation_min = m.number("elevation_min_deg", L.elevation_min / kDeg, {-89, 89}) * kDeg;
  L.elevation_max = m.number("elevation_max_deg", L.elevation_max / kDeg, {-89, 89}) * kDeg;
  if (L.elevation_max < L.elevation_min) m.fail("elevation_max_deg", "must be >= elevation_min_deg");
  L.azimuth_step = m.number("azimuth_step_deg", L.azimuth_step / kDeg, {0.01, 180}) * kDeg;
  L.max_range = m.number("max_range_m", L.max_range, kPos);
  L.min_range = m.number("min_range_m", L.min_range, kNonNeg);
  if (L.max_range <= L.min_range) m.fail("max_range_m", "must be > min_range_m");
  L.height = m.number("height_m", L.height, kPos);
  L.range_noise = m.number("range_noise_m", L.range_noise, kNonNeg);
  L.dropout = m.number("dropout", L.dropout, kUnit);
  L.ground_reflectivity = m.number("ground_reflectivity", L.ground_reflectivity, kUnit);
}

void read_camera(YamlMap& m, CameraConfig& C) {
  C.fov = m.number("fov_deg", C.fov / kDeg, {1, 179}) * kDeg;
  C.focal = m.number("focal_px", C.focal, kPos);
  C.cx = m.number("cx_px", C.cx);
  C.cy = m.number("cy_px", C.cy);
  C.width = m.number("width_px", C.width, kPos);
  C.height = m.number("height_px", C.height, kPos);
}

void read_detector_class(YamlMap& m, DetectorClassConfig& c) {
  c.p_max = m.number("detection_probability_max", c.p_max, kUnit);
  c.points_half = m.number("points_half", c.points_half, kPos);
  c.min_points = m.integer("min_points", c.min_points, 0, 1000000);
  c.position_sigma = m.number("position_sigma_m", c.position_sigma, kNonNeg);
  c.position_sigma_per_m = m.number("position_sigma_per_m", c.position_sigma_per_m, kNonNeg);
  c.size_sigma_rel = m.number("size_sigma_rel", c.size_sigma_rel, {0, 0.5});
  c.yaw_sigma = m.number("yaw_sigma_deg", c.yaw_sigma / kDeg, kNonNeg) * kDeg;
  c.yaw_sigma_per_m = m.number("yaw_sigma_deg_per_m", c.yaw_sigma_per_m / kDeg, kNonNeg) * kDeg;
  c.flip_probability = m.number("flip_probability", c.flip_probability, kUnit);
  c.false_positives_per_frame = m.number("false_positives_per_frame", c.false_positives_per_frame, {0, 100});
  if (m.has("false_positive_score")) {
    const auto v = m.numbers("false_positive_score", 2, kUnit);
    if (v[0] > v[1]) m.fail("false_positive_score", "min > max");
    c.fp_score_min = v[0];
    c.fp_score_max = v[1];
  }
  c.score_noise = m.number("score_noise", c.score_noise, kNonNeg);
  c.score_error_scale = m.number("score_error_scale_m", c.score_error_scale, kPos);
}

void read_detector(YamlMap& m, DetectorConfig& d) {
  if (m.has("false_positive_range_m")) {
    const auto v = m.numbers("false_positive_range_m", 2, kNonNeg);
    if (v[0] > v[1]) m.fail("false_positive_range_m", "min > max");
    d.fp_range_min = v[0];
    d.fp_range_max = v[1];
  }
  // `all:` first, then per-class overrides.
  for (auto& c : d.classes) m.mapping("all", [&](YamlMap& a) { read_detector_class(a, c); });
  for (const auto& entry : category_names()) {
    const auto k = static_cast<std::size_t>(entry.second);
    m.mapping(entry.first, [&](YamlMap& c) { read_detector_class(c, d.classes[k]); });
  }
}

Scenario from_root(const YamlReader& r) {
  const YAML::Node& root = r.root();
  if (!root || root.IsNull()) r.fail_file("empty scenario");
  Scenario s;
  YamlMap top(r, root, "");
  s.name = top.text("name", s.name);
  s.description = top.text("description", "");
  s.duration = top.number("duration_s", s.duration, {0, 10000, true});
  s.frame_rate = top.number("frame_rate_hz", s.frame_rate, {0, 1000, true});
  if (top.has("seed")) {
    const auto n = top.get("seed");
    const double v = r.number(n, "seed", 0, 9007199254740992.0);
    if (v != std::floor(v)) top.fail("seed", "expected a non-negative integer");
    s.seed = static_cast<std::uint64_t>(v);
  }
  top.mapping("lidar", [&](YamlMap& m) { read_lidar(m, s.lidar); });
  top.mapping("camera", [&](YamlMap& m) { read_camera(m, s.camera); });
  top.mapping("labels", [&](YamlMap& m) { s.labels.max_range = m.number("max_range_m", s.labels.max_range, kPos); });
  top.mapping("detector", [&](YamlMap& m) { read_detector(m, s.detector); });
  top.mapping("ego", [&](YamlMap& m) { read_motion(m, s.ego); });
  std::vector<std::size_t> item_of;
  if (top.has("actors")) item_of = read_actors(top, s);
  if (top.has("static")) read_statics(top, s);
  top.finish();
  try {
    validate(s);
  } catch (const FieldError& e) {
    // "actors.K" names the K-th actor: reported at the list item it came from.
    const std::string prefix = "actors.";
    if (e.field().rfind(prefix, 0) == 0) {
      const std::size_t k = std::stoul(e.field().substr(prefix.size()));
      if (k < item_of.size()) r.fail(top.get("actors")[item_of[k]], item("actors", item_of[k]), e.what());
    }
    r.fail_field({e.field()}, e.what());
  }
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& name) {
  return from_root(YamlReader(text, name));
}

Scenario load_scenario(const std::string& path) {
  // Regular files only, size-checked: a FIFO or directory is refused, never read.
  return parse_scenario(io::read_input_file(path, io::limits::kMaxTextFileBytes), path);
}

Scenario default_scenario() { return parse_scenario(default_scenario_text(), kDefaultScenarioName); }

}  // namespace mot3d::sim
