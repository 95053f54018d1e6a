// YAML -> Scenario. Small reader helpers keep "file:line: message" for every value and
// reject unknown keys.
#include "mot3d/sim/scenario_yaml.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/io/errors.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace mot3d::sim {

namespace {

using io::ParseError;

constexpr double kDeg = kPi / 180.0;

std::size_t line_of(const YAML::Node& n) {
  const auto m = n.Mark();
  return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
}

struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false;
};
const Range kAny{};
const Range kNonNeg{0, 1e300, false};
const Range kPos{0, 1e300, true};
const Range kUnit{0, 1, false};

class Map {
 public:
  Map(const YAML::Node& node, const std::string& file, std::string what)
      : node_(node), file_(file), what_(std::move(what)) {
    if (!node.IsMap()) fail(node, what_ + " must be a mapping (key: value)");
  }
  // Unknown keys are reported when a mapping has been read completely, i.e. when its
  // reader goes out of scope (not while another error is already propagating).
  ~Map() noexcept(false) {
    if (std::uncaught_exceptions() > 0) return;
    for (const auto& kv : node_) {
      const auto key = kv.first.as<std::string>();
      if (!used_.count(key)) fail(kv.first, "unknown key '" + key + "' in " + what_);
    }
  }
  Map(const Map&) = delete;

  bool has(const char* key) {
    used_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  YAML::Node get(const char* key) {
    used_.insert(key);
    return node_[key];
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw ParseError(file_, line_of(n), msg);
  }

  double number(const YAML::Node& n, const std::string& key, Range r = kAny) const {
    if (!n.IsScalar()) fail(n, key + " must be a number");
    const auto s = n.as<std::string>();
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
      fail(n, key + ": '" + s + "' is not a finite number");
    if (v < r.lo || v > r.hi || (r.lo_open && v <= r.lo)) {
      std::ostringstream o;
      o << key << " = " << s << " is out of range (must be " << (r.lo_open ? "> " : ">= ") << r.lo;
      if (r.hi < 1e300) o << " and <= " << r.hi;
      o << ")";
      fail(n, o.str());
    }
    return v;
  }
  double num(const char* key, double def, Range r = kAny) {
    auto n = get(key);
    return n ? number(n, key, r) : def;
  }
  std::optional<double> opt(const char* key, Range r = kAny) {
    auto n = get(key);
    if (!n) return std::nullopt;
    return number(n, key, r);
  }
  int integer(const char* key, int def, int lo, int hi) {
    auto n = get(key);
    if (!n) return def;
    const double v = number(n, key, {static_cast<double>(lo), static_cast<double>(hi)});
    if (v != std::floor(v)) fail(n, std::string(key) + " must be an integer");
    return static_cast<int>(v);
  }
  std::string str(const char* key, const std::string& def) {
    auto n = get(key);
    if (!n) return def;
    if (!n.IsScalar()) fail(n, std::string(key) + " must be a string");
    return n.as<std::string>();
  }
  /// A list of exactly `count` numbers, e.g. size_m: [4.2, 1.8, 1.5].
  std::vector<double> numbers(const char* key, std::size_t count, Range r) {
    auto n = get(key);
    if (!n.IsSequence() || n.size() != count)
      fail(n, std::string(key) + " must be a list of " + std::to_string(count) + " numbers");
    std::vector<double> v;
    for (const auto& e : n) v.push_back(number(e, key, r));
    return v;
  }
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }

 private:
  YAML::Node node_;
  const std::string& file_;
  std::string what_;
  std::set<std::string> used_;
};

Pose2D read_pose(Map& m) {
  Pose2D p;
  p.x = m.num("x_m", 0);
  p.y = m.num("y_m", 0);
  p.yaw = wrap_angle(m.num("yaw_deg", 0) * kDeg);
  return p;
}

void read_motion(Map& m, Motion& motion) {
  if (m.has("start")) {
    Map s(m.get("start"), m.file(), "start");
    motion.start = read_pose(s);
  }
  motion.speed = m.num("speed_mps", motion.speed, kNonNeg);
  motion.spawn_time = m.num("spawn_s", motion.spawn_time, kNonNeg);
  if (auto d = m.opt("despawn_s", kNonNeg)) motion.despawn_time = *d;
  if (motion.despawn_time < motion.spawn_time) m.fail(m.get("despawn_s"), "despawn_s is before spawn_s");
  if (!m.has("segments")) return;
  const auto segs = m.get("segments");
  if (!segs.IsSequence()) m.fail(segs, "segments must be a list");
  for (const auto& n : segs) {
    Map s(n, m.file(), "segment");
    MotionSegment seg;
    if (!s.has("duration_s")) s.fail(n, "segment needs duration_s");
    seg.duration = s.num("duration_s", 0, kPos);
    seg.speed = s.opt("speed_mps", kNonNeg);
    if (auto h = s.opt("heading_deg")) seg.heading = wrap_angle(*h * kDeg);
    seg.accel = s.num("accel_mps2", 0);
    seg.yaw_rate = s.num("yaw_rate_deg_s", 0) * kDeg;
    motion.segments.push_back(seg);
  }
}

ActorType actor_type(Map& m, const YAML::Node& n, const std::string& s) {
  if (s == "Car") return ActorType::Car;
  if (s == "Truck") return ActorType::Truck;
  if (s == "Pedestrian") return ActorType::Pedestrian;
  if (s == "Cyclist") return ActorType::Cyclist;
  m.fail(n, "unknown actor type '" + s + "' (Car, Truck, Pedestrian, Cyclist)");
}

Shape shape_of(Map& m, const char* key, Shape def) {
  const auto n = m.get(key);
  if (!n) return def;
  const auto s = m.str(key, "");
  if (s == "box") return Shape::Box;
  if (s == "car") return Shape::Car;
  if (s == "truck") return Shape::Truck;
  m.fail(n, "unknown shape '" + s + "' (box, car, truck)");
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

void read_actors(Map& top, Scenario& s) {
  const auto list = top.get("actors");
  if (!list.IsSequence()) top.fail(list, "actors must be a list");
  for (const auto& n : list) {
    Map m(n, top.file(), "actor");
    Actor a;
    a.name = m.str("name", "actor" + std::to_string(s.actors.size()));
    if (!m.has("type")) m.fail(n, "actor '" + a.name + "' needs a type");
    a.type = actor_type(m, m.get("type"), m.str("type", ""));
    a.shape = shape_of(m, "shape", a.type == ActorType::Car     ? Shape::Car
                                   : a.type == ActorType::Truck ? Shape::Truck
                                                                : Shape::Box);
    Eigen::Vector3d size = typical(a.type);
    if (m.has("size_m")) {
      const auto v = m.numbers("size_m", 3, kPos);
      size = {v[0], v[1], v[2]};
    }
    a.l = size.x();
    a.w = size.y();
    a.h = size.z();
    a.reflectivity = m.num("reflectivity", a.type == ActorType::Pedestrian ? 0.4 : 0.6, kUnit);
    read_motion(m, a.motion);
    // repeat: {count, offset_m: [dx, dy], delay_s}: copies shifted in space and time.
    int count = 1;
    double dx = 0, dy = 0, delay = 0;
    if (m.has("repeat")) {
      Map r(m.get("repeat"), top.file(), "repeat");
      count = r.integer("count", 1, 1, 1000);
      if (r.has("offset_m")) {
        const auto v = r.numbers("offset_m", 2, kAny);
        dx = v[0];
        dy = v[1];
      }
      delay = r.num("delay_s", 0, kNonNeg);
    }
    for (int i = 0; i < count; ++i) {
      Actor c = a;
      if (count > 1) c.name += "_" + std::to_string(i);
      c.motion.start.x += i * dx;
      c.motion.start.y += i * dy;
      c.motion.spawn_time += i * delay;
      if (std::isfinite(c.motion.despawn_time)) c.motion.despawn_time += i * delay;
      s.actors.push_back(c);
    }
  }
}

void read_statics(Map& top, Scenario& s) {
  const auto list = top.get("static");
  if (!list.IsSequence()) top.fail(list, "static must be a list");
  for (const auto& n : list) {
    Map m(n, top.file(), "static object");
    StaticObject o;
    o.name = m.str("name", "static" + std::to_string(s.statics.size()));
    o.shape = shape_of(m, "shape", Shape::Box);
    o.pose = read_pose(m);
    if (!m.has("size_m")) m.fail(n, "static object '" + o.name + "' needs size_m: [l, w, h]");
    const auto v = m.numbers("size_m", 3, kPos);
    o.l = v[0];
    o.w = v[1];
    o.h = v[2];
    o.base_z = m.num("base_z_m", 0, kNonNeg);
    o.reflectivity = m.num("reflectivity", o.reflectivity, kUnit);
    s.statics.push_back(o);
  }
}

void read_lidar(Map& m, LidarConfig& L) {
  L.beams = m.integer("beams", L.beams, 1, 512);
  L.elevation_min = m.num("elevation_min_deg", L.elevation_min / kDeg, {-89, 89}) * kDeg;
  L.elevation_max = m.num("elevation_max_deg", L.elevation_max / kDeg, {-89, 89}) * kDeg;
  if (L.elevation_max < L.elevation_min) m.fail(m.node(), "elevation_max_deg < elevation_min_deg");
  L.azimuth_step = m.num("azimuth_step_deg", L.azimuth_step / kDeg, {0.01, 180}) * kDeg;
  L.max_range = m.num("max_range_m", L.max_range, kPos);
  L.min_range = m.num("min_range_m", L.min_range, kNonNeg);
  if (L.max_range <= L.min_range) m.fail(m.node(), "max_range_m must be > min_range_m");
  L.height = m.num("height_m", L.height, kPos);
  L.range_noise = m.num("range_noise_m", L.range_noise, kNonNeg);
  L.dropout = m.num("dropout", L.dropout, kUnit);
  L.ground_reflectivity = m.num("ground_reflectivity", L.ground_reflectivity, kUnit);
}

void read_camera(Map& m, CameraConfig& C) {
  C.fov = m.num("fov_deg", C.fov / kDeg, {1, 179}) * kDeg;
  C.focal = m.num("focal_px", C.focal, kPos);
  C.cx = m.num("cx_px", C.cx);
  C.cy = m.num("cy_px", C.cy);
  C.width = m.num("width_px", C.width, kPos);
  C.height = m.num("height_px", C.height, kPos);
}

void read_detector_class(Map& m, DetectorClassConfig& c) {
  c.p_max = m.num("detection_probability_max", c.p_max, kUnit);
  c.points_half = m.num("points_half", c.points_half, kPos);
  c.min_points = m.integer("min_points", c.min_points, 0, 1000000);
  c.position_sigma = m.num("position_sigma_m", c.position_sigma, kNonNeg);
  c.position_sigma_per_m = m.num("position_sigma_per_m", c.position_sigma_per_m, kNonNeg);
  c.size_sigma_rel = m.num("size_sigma_rel", c.size_sigma_rel, {0, 0.5});
  c.yaw_sigma = m.num("yaw_sigma_deg", c.yaw_sigma / kDeg, kNonNeg) * kDeg;
  c.yaw_sigma_per_m = m.num("yaw_sigma_deg_per_m", c.yaw_sigma_per_m / kDeg, kNonNeg) * kDeg;
  c.flip_probability = m.num("flip_probability", c.flip_probability, kUnit);
  c.false_positives_per_frame = m.num("false_positives_per_frame", c.false_positives_per_frame, {0, 100});
  if (m.has("false_positive_score")) {
    const auto v = m.numbers("false_positive_score", 2, kUnit);
    if (v[0] > v[1]) m.fail(m.get("false_positive_score"), "false_positive_score: min > max");
    c.fp_score_min = v[0];
    c.fp_score_max = v[1];
  }
  c.score_noise = m.num("score_noise", c.score_noise, kNonNeg);
  c.score_error_scale = m.num("score_error_scale_m", c.score_error_scale, kPos);
}

void read_detector(Map& m, DetectorConfig& d) {
  if (m.has("false_positive_range_m")) {
    const auto v = m.numbers("false_positive_range_m", 2, kNonNeg);
    if (v[0] > v[1]) m.fail(m.get("false_positive_range_m"), "false_positive_range_m: min > max");
    d.fp_range_min = v[0];
    d.fp_range_max = v[1];
  }
  // `all:` first, then per-class overrides.
  if (m.has("all")) {
    for (auto& c : d.classes) {
      Map a(m.get("all"), m.file(), "detector.all");
      read_detector_class(a, c);
    }
  }
  for (int k = 0; k < kNumCategories; ++k) {
    const char* name = to_string(static_cast<Category>(k));
    if (!m.has(name)) continue;
    Map c(m.get(name), m.file(), std::string("detector.") + name);
    read_detector_class(c, d.classes[static_cast<std::size_t>(k)]);
  }
}

Scenario from_root(const YAML::Node& root, const std::string& file) {
  if (!root || root.IsNull()) throw ParseError(file, 0, "empty scenario");
  Scenario s;
  Map top(root, file, "scenario");
  s.name = top.str("name", s.name);
  s.description = top.str("description", "");
  s.duration = top.num("duration_s", s.duration, {0, 10000, true});
  s.frame_rate = top.num("frame_rate_hz", s.frame_rate, {0, 1000, true});
  if (top.has("seed")) {
    const auto n = top.get("seed");
    const double v = top.number(n, "seed", {0, 9007199254740992.0});
    if (v != std::floor(v)) top.fail(n, "seed must be a non-negative integer");
    s.seed = static_cast<std::uint64_t>(v);
  }
  if (top.has("lidar")) {
    Map m(top.get("lidar"), file, "lidar");
    read_lidar(m, s.lidar);
  }
  if (top.has("camera")) {
    Map m(top.get("camera"), file, "camera");
    read_camera(m, s.camera);
  }
  if (top.has("labels")) {
    Map m(top.get("labels"), file, "labels");
    s.labels.max_range = m.num("max_range_m", s.labels.max_range, kPos);
  }
  if (top.has("detector")) {
    Map m(top.get("detector"), file, "detector");
    read_detector(m, s.detector);
  }
  if (top.has("ego")) {
    Map m(top.get("ego"), file, "ego");
    read_motion(m, s.ego);
  }
  if (top.has("actors")) read_actors(top, s);
  if (top.has("static")) read_statics(top, s);
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw ParseError(file, 0, e.what());
  }
  return s;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(name, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
  try {
    return from_root(root, name);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a string
    throw ParseError(name, e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, e.msg);
  }
}

Scenario load_scenario(const std::string& path) {
  // Regular files only, size-checked: a FIFO or directory is refused, never read.
  return parse_scenario(io::read_input_file(path, io::limits::kMaxTextFileBytes), path);
}

Scenario default_scenario() { return parse_scenario(default_scenario_text(), kDefaultScenarioName); }

}  // namespace mot3d::sim
