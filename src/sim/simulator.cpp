#include "mot3d/sim/simulator.hpp"

#include "mot3d/angles.hpp"
#include "mot3d/sim/random.hpp"

#include <algorithm>
#include <cmath>

namespace mot3d::sim {

io::KittiCalib make_calib(const CameraConfig& cam) {
  io::KittiCalib k;
  k.P2 << cam.focal, 0, cam.cx, 0,  //
      0, cam.focal, cam.cy, 0,      //
      0, 0, 1, 0;
  k.R_rect.setIdentity();
  // camera x = -velo y, camera y = -velo z, camera z = velo x (same as ground_to_camera).
  k.Tr_velo_cam << 0, -1, 0, 0,  //
      0, 0, -1, 0,               //
      1, 0, 0, 0;
  return k;
}

int occlusion_level(int first_hits, int potential_hits) {
  if (first_hits <= 0 || potential_hits <= 0) return 3;
  const double visible = static_cast<double>(first_hits) / potential_hits;
  if (visible >= 0.75) return 0;
  if (visible >= 0.35) return 1;
  return 2;
}

namespace {

struct Projection {
  std::optional<Box2D> clipped;
  int truncation = 0;  // KITTI tracking levels 0 / 1 / 2
};

// Clipped image box plus how much of the unclipped box lies outside the image.
Projection project(const io::CameraBox& b, const io::KittiCalib& calib, const CameraConfig& cam) {
  Projection p;
  p.clipped = io::project_to_image(b, calib, cam.width, cam.height);
  if (!p.clipped) return p;
  const double c = std::cos(b.ry), s = std::sin(b.ry);
  double x1 = 1e18, y1 = 1e18, x2 = -1e18, y2 = -1e18;
  bool behind = false;
  for (int i = 0; i < 8; ++i) {
    const double u = ((i & 1) ? 0.5 : -0.5) * b.l, v = ((i & 2) ? 0.5 : -0.5) * b.w;
    const Eigen::Vector4d q(b.x + c * u + s * v, b.y - ((i & 4) ? b.h : 0.0), b.z - s * u + c * v, 1);
    const Eigen::Vector3d im = calib.P2 * q;
    if (im.z() <= 0.1) {
      behind = true;
      continue;
    }
    x1 = std::min(x1, im.x() / im.z());
    x2 = std::max(x2, im.x() / im.z());
    y1 = std::min(y1, im.y() / im.z());
    y2 = std::max(y2, im.y() / im.z());
  }
  const auto& k = *p.clipped;
  const double full = std::max(1e-9, (x2 - x1) * (y2 - y1));
  const double inside = std::max(0.0, k.x2 - k.x1) * std::max(0.0, k.y2 - k.y1);
  const double outside = behind ? 1.0 : 1.0 - inside / full;
  p.truncation = outside < 1e-3 ? 0 : (outside < 0.5 ? 1 : 2);
  return p;
}

bool has_area(const Box2D& b) { return b.x2 - b.x1 > 0.5 && b.y2 - b.y1 > 0.5; }

}  // namespace

Simulator::Simulator(Scenario scenario, std::uint64_t seed)
    : scenario_(std::move(scenario)), seed_(seed), calib_(make_calib(scenario_.camera)) {
  validate(scenario_);
}

SimFrame Simulator::frame(int index, bool with_points) const {
  const auto& S = scenario_;
  SimFrame f;
  f.frame = index;
  f.time = index / S.frame_rate;
  const MotionState ego = motion_state(S.ego, f.time).value_or(MotionState{S.ego.start, 0, 0});
  f.ego = {ego.pose.x, ego.pose.y, S.lidar.height, ego.pose.yaw};
  const double ce = std::cos(ego.pose.yaw), se = std::sin(ego.pose.yaw);
  auto to_sensor = [&](const Pose2D& p, double centre_z, double l, double w, double h) {
    const double dx = p.x - ego.pose.x, dy = p.y - ego.pose.y;
    Box3D b;
    b.x = ce * dx + se * dy;
    b.y = -se * dx + ce * dy;
    b.z = centre_z - S.lidar.height;
    b.l = l;
    b.w = w;
    b.h = h;
    b.yaw = wrap_angle(p.yaw - ego.pose.yaw);
    return b;
  };
  auto cast_object = [](const Box3D& b, Shape shape, double reflectivity) {
    CastObject o;
    o.x = b.x;
    o.y = b.y;
    o.z = b.z;
    o.yaw = b.yaw;
    o.l = b.l;
    o.w = b.w;
    o.h = b.h;
    o.parts = make_parts(shape, b.l, b.w, b.h);
    o.reflectivity = reflectivity;
    return o;
  };

  std::vector<CastObject> cast;
  for (std::size_t i = 0; i < S.actors.size(); ++i) {
    const auto& a = S.actors[i];
    const auto st = motion_state(a.motion, f.time);
    if (!st) continue;
    ObjectTruth t;
    t.actor = static_cast<int>(i);
    t.box = to_sensor(st->pose, 0.5 * a.h, a.l, a.w, a.h);
    t.speed = st->speed;
    f.objects.push_back(t);
    cast.push_back(cast_object(t.box, a.shape, a.reflectivity));
  }
  for (const auto& o : S.statics) {
    f.statics.push_back(to_sensor(o.pose, o.base_z + 0.5 * o.h, o.l, o.w, o.h));
    cast.push_back(cast_object(f.statics.back(), o.shape, o.reflectivity));
  }

  Rng scan_rng(derive_seed(seed_, static_cast<std::uint64_t>(index), 1));
  f.scan = cast_scan(S.lidar, cast, scan_rng, with_points);

  std::vector<TruthObservation> observed;
  for (std::size_t k = 0; k < f.objects.size(); ++k) {
    auto& t = f.objects[k];
    t.returned = f.scan.returned[k];
    t.first_hits = f.scan.first_hits[k];
    t.potential_hits = f.scan.potential_hits[k];
    const double range = std::hypot(t.box.x, t.box.y);
    const double az = std::atan2(t.box.y, t.box.x);
    if (t.box.x <= 0 || std::abs(az) > 0.5 * S.camera.fov || range > S.labels.max_range) continue;
    const auto cam = io::ground_to_camera(t.box);
    const auto proj = project(cam, calib_, S.camera);
    if (!proj.clipped || !has_area(*proj.clipped)) continue;
    t.in_view = true;
    const auto& actor = S.actors[static_cast<std::size_t>(t.actor)];
    io::KittiObject label;
    label.frame = index;
    label.track_id = t.actor;
    label.type = to_string(actor.type);
    label.truncated = proj.truncation;
    label.occluded = occlusion_level(t.first_hits, t.potential_hits);
    label.alpha = io::observation_angle(cam);
    label.image_box = *proj.clipped;
    label.box = cam;
    f.labels.push_back(label);
    if (const auto cat = detected_category(actor.type))
      observed.push_back({t.box, *cat, t.returned, t.actor});
  }

  Rng det_rng(derive_seed(seed_, static_cast<std::uint64_t>(index), 2));
  for (auto& d : detect(S.detector, S.camera, -S.lidar.height, observed, det_rng)) {
    const auto proj = project(io::ground_to_camera(d.detection.box), calib_, S.camera);
    if (!proj.clipped || !has_area(*proj.clipped)) continue;
    d.detection.image_box = *proj.clipped;
    f.detections.push_back(d);
  }
  return f;
}

}  // namespace mot3d::sim
