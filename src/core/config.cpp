#include "mot3d/config.hpp"
#include "mot3d/config_fields.hpp"
#include "mot3d/field_error.hpp"
#include "mot3d/strings.hpp"

#include <stdexcept>
#include <variant>

namespace mot3d {

namespace {

// The paper's / seed code's KITTI values of the confidence and association rules.
void set_kitti_association(ClassConfig& c) {
  c.beta = 5.35;
  c.tau_c = 0.45;
  c.gate_log_affinity = -6.5;
  c.size_window = 15;
  c.termination_constant = 0.6;
}

ClassConfig vehicle_defaults() {
  ClassConfig c;
  c.motion = MotionModelKind::CTRV;
  // Measured on the KITTI train split (README, Configuration): without ego poses tracking
  // runs in the moving camera frame, where a position random walk (sensor_frame_position,
  // 4 m/sqrt(s)) stands in for the ego vehicle's unmodelled motion.
  c.process = {/*accel*/ 6.0, /*yaw_accel*/ 1.5, /*vertical_accel*/ 0.5, /*position*/ 0.1, /*yaw*/ 0.1};
  c.process.sensor_frame_position = 4.0;
  c.measurement = {/*xy*/ 0.5, /*z*/ 0.5, /*yaw*/ 1.0};
  c.initial = {/*speed*/ 10.0, /*yaw_rate*/ 1.0, /*vertical*/ 1.0};
  // One score source for every class (the detection's, as the seed code): the per-class choice
  // it replaces was fitted to a handful of trajectories and lost the cross-validated mean on the
  // simulator scenes and on KITTI (bench/RESULTS.md).
  c.score = ReportScore::Detection;
  return c;
}

ClassConfig pedestrian_defaults() {
  ClassConfig c;
  c.motion = MotionModelKind::CV;
  c.process = {/*accel*/ 2.0, /*yaw_accel*/ 3.0, /*vertical_accel*/ 0.5, /*position*/ 0.1, /*yaw*/ 0.3};
  c.process.sensor_frame_position = 2.0;
  c.measurement = {/*xy*/ 0.4, /*z*/ 0.2, /*yaw*/ 1.5};
  c.initial = {/*speed*/ 2.0, /*yaw_rate*/ 1.0, /*vertical*/ 0.5};
  c.score = ReportScore::Detection;
  return c;
}

}  // namespace

TrackerConfig ground_preset() {
  TrackerConfig t;
  t.classes[static_cast<int>(Category::Car)] = vehicle_defaults();
  t.classes[static_cast<int>(Category::Pedestrian)] = pedestrian_defaults();
  // Cyclists: CV measured far better than CTRV on the KITTI train split (README, Tuning).
  ClassConfig cyc = vehicle_defaults();
  cyc.motion = MotionModelKind::CV;
  cyc.process.accel = 2.0;
  cyc.process.sensor_frame_position = 3.0;
  cyc.initial.speed = 5.0;
  t.classes[static_cast<int>(Category::Cyclist)] = cyc;
  for (auto& c : t.classes) {
    set_kitti_association(c);
    // With ego poses: a detection beyond the tracklet's own footprint plus 3 m/s of velocity
    // error per second since its last association is another object's. Cross-validated on the
    // simulator scenes and checked on the nuScenes synthetic cases (bench/RESULTS.md); 1-8 m/s
    // all win there, 3 is the middle of that range.
    c.footprint_gate_speed = 3.0;
  }
  return t;
}

namespace {

// The seed code's per-class variances (its nuScenes-derived tables, which it also uses on
// KITTI; Cyclist takes the bicycle row), in its axes x, y, z, yaw, per 0.1 s frame step.
ClassConfig seed_class(MotionModelKind motion, std::array<double, 4> p0_and_r, std::array<double, 4> q) {
  ClassConfig c;
  c.motion = motion;
  c.step.step_seconds = 0.1;
  c.step.initial = p0_and_r;
  c.step.measurement = p0_and_r;
  c.step.initial_rate = 10.0;
  c.step.process = q;
  c.step.process_rate = q;        // the rates take the same values as the poses
  c.step.process_speed = 2 * q[0];
  c.process.sensor_frame_position = 0.0;
  c.size_form = SizeAffinityForm::Sum;
  c.size_update = SizeUpdate::Recursive;
  c.tracklet_affinity = TrackletAffinity::MeanVelocity;
  set_kitti_association(c);
  c.birth_confidence_factor = 0.9;
  // The seed code ends tracklets only through the termination block; this cap is a memory
  // bound only (a tracklet unseen this long has long fallen below tau_c).
  c.max_missed_seconds = 600.0;
  c.score = ReportScore::Detection;
  return c;
}

}  // namespace

TrackerConfig seed_preset() {
  TrackerConfig t;
  t.of(Category::Car) = seed_class(MotionModelKind::SeedCtrv, {0.08900372, 0.09412005, 0.03265469, 1.00535696},
                                   {1.58918523e-01, 1.24935318e-01, 5.35573165e-03, 9.22800791e-02});
  t.of(Category::Pedestrian) = seed_class(MotionModelKind::SeedCv, {0.03855275, 0.0377111, 0.02482115, 2.0751833},
                                          {3.34814566e-02, 2.47354921e-02, 5.94592529e-03, 4.24962535e-01});
  t.of(Category::Cyclist) = seed_class(MotionModelKind::SeedCtrv, {0.05390982, 0.05039431, 0.01863044, 1.29464435},
                                       {1.98881347e-02, 1.36552276e-02, 5.10175742e-03, 1.33430252e-01});
  t.solver = LapSolverKind::Greedy;
  t.termination = TerminationCost::SeedCode;
  t.output = OutputPolicy{};  // not born this frame, associated this frame
  t.output.image_box = ImageBoxSource::Projection;
  return t;
}

TrackerConfig kitti_preset() {
  // The seed code's rules with the changes that won the leave-one-sequence-out cross-validation
  // (bench/RESULTS.md, bench/CANDIDATES.md): the detector's own 2D boxes, which the evaluator's
  // 25 px and DontCare rules read, instead of the seed code's doubly rectified projection; and
  // (admitted by the rule over the class x IoU cells) the seed's constant-velocity filter for Car
  // and Cyclist with the associated detection's 3D box written: PointRCNN's boxes are better
  // placed than the filter's, which lags and smooths (Car at IoU 0.7 +14 points).
  TrackerConfig t = seed_preset();
  t.output.image_box = ImageBoxSource::Detection;
  t.output.box = ReportedBox::Detection;
  t.of(Category::Car).motion = MotionModelKind::SeedCv;
  t.of(Category::Cyclist).motion = MotionModelKind::SeedCv;
  return t;
}

TrackerConfig nuscenes_preset() {
  TrackerConfig t = ground_preset();
  for (auto& c : t.classes) {
    c.beta = 1.35;
    c.tau_c = 0.45;
    c.gate_log_affinity = -4.5;
    c.size_window = 5;
    c.termination_constant = 0.05;
    // nuScenes detectors estimate each box's velocity; 0.5 m/s per axis is the error
    // measured on the synthetic reference detections (docs/nuscenes.md), one value for all.
    c.measurement.velocity = 0.5;
  }
  return t;
}

TrackerConfig lidar_preset() {
  TrackerConfig t = ground_preset();
  for (auto& c : t.classes) c.score = ReportScore::Product;
  t.class_handover_m = 1.0;
  // Chosen by leave one scene out on the simulator scenes (bench/RESULTS.md): 10 for Car in
  // every fold; a window lowers Pedestrian and Cyclist.
  t.of(Category::Car).confidence_window = 10;
  return t;
}

TrackerConfig preset(const std::string& name) {
  if (name == "kitti") return kitti_preset();
  if (name == "ground") return ground_preset();
  if (name == "seed") return seed_preset();
  if (name == "nuscenes") return nuscenes_preset();
  if (name == "lidar") return lidar_preset();
  throw std::invalid_argument("unknown preset " + quoted_value(name) + " (kitti, ground, seed, nuscenes or lidar)");
}

std::string default_preset_name(bool with_ego_poses) { return with_ego_poses ? "ground" : "kitti"; }

void validate(const TrackerConfig& t) {
  // Each rule names the YAML key it concerns (FieldError), so a file reader can give its line.
  TrackerConfig copy = t;  // ConfigField::at hands out mutable members; they are only read here
  auto check = [&copy](const ConfigField& f, std::size_t i) {
    const FieldBounds& b = f.bounds;
    const FieldRef ref = f.at(copy, i);
    bool ok = true;
    if (const auto* d = std::get_if<double*>(&ref)) ok = b.contains(**d);
    if (const auto* n = std::get_if<int*>(&ref)) ok = b.contains(**n);
    if (const auto* a = std::get_if<std::array<double, 4>*>(&ref))
      for (double v : **a) ok = ok && b.contains(v);
    if (ok) return;
    const std::string name = f.scope == FieldScope::PerClass
                                 ? std::string(to_string(static_cast<Category>(i))) + "." + std::string(f.key)
                                 : std::string(f.key);
    throw FieldError(field_key(f, i), "invalid configuration: " + name + " must be " + b.text() +
                                          (f.unit.empty() ? "" : " " + std::string(f.unit)));
  };
  for (std::size_t i = 0; i < t.classes.size(); ++i)
    for (const ConfigField& f : config_fields())
      if (f.scope == FieldScope::PerClass) check(f, i);
  for (const ConfigField& f : config_fields())
    if (f.scope == FieldScope::Global) check(f, 0);
}

TrackerConfig resolved_for_frame_rate(TrackerConfig config, double frame_rate_hz) {
  if (!(frame_rate_hz > 0)) throw std::invalid_argument("frame rate must be > 0 Hz");
  if (config.predict_dt == TrackerConfig::kOneFramePeriod) config.predict_dt = 1.0 / frame_rate_hz;
  return config;
}

}  // namespace mot3d
