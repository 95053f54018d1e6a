#include "mot3d/config.hpp"
#include "mot3d/config_limits.hpp"
#include "mot3d/field_error.hpp"

#include <cmath>
#include <stdexcept>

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
  t.predict_dt = 0.1;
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
  t.predict_dt = 0.1;
  return t;
}

TrackerConfig kitti_preset() {
  // The seed code's rules, with the one change that won the leave-one-sequence-out
  // cross-validation (higher mean in every class, more folds won than lost; bench/RESULTS.md):
  // the detector's own 2D boxes,
  // which the evaluator's 25 px and DontCare rules read, instead of the seed code's doubly
  // rectified projection.
  TrackerConfig t = seed_preset();
  t.output.image_box = ImageBoxSource::Detection;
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
  t.predict_dt = 0.5;
  return t;
}

TrackerConfig preset(const std::string& name) {
  if (name == "kitti") return kitti_preset();
  if (name == "ground") return ground_preset();
  if (name == "seed") return seed_preset();
  if (name == "nuscenes") return nuscenes_preset();
  throw std::invalid_argument("unknown preset '" + name + "' (kitti, ground, seed or nuscenes)");
}

std::string default_preset_name(bool with_ego_poses) { return with_ego_poses ? "ground" : "kitti"; }

namespace {
// Upper bounds keep memory and time per frame bounded whatever a configuration says.
constexpr double kMaxSeconds = 3600.0;
constexpr double kMaxNoise = 1e6;
}  // namespace

void validate(const TrackerConfig& t) {
  // Each rule names the YAML key it concerns (FieldError), so a file reader can give its line.
  auto need = [](bool ok, const std::string& field, const std::string& what) {
    if (!ok) throw FieldError(field, "invalid configuration: " + what);
  };
  for (int i = 0; i < kNumCategories; ++i) {
    const ClassConfig& c = t.classes[static_cast<std::size_t>(i)];
    const std::string name = to_string(static_cast<Category>(i));
    const std::string p = name + ".", k = "classes." + name + ".";
    auto bounded = [&](double v, const std::string& key, bool positive) {
      need(std::isfinite(v) && (positive ? v > 0 : v >= 0) && v <= kMaxNoise, k + key,
           p + key + (positive ? " must be in (0, 1e6]" : " must be in [0, 1e6]"));
    };
    bounded(c.beta, "beta", false);
    need(c.tau_c > 0 && c.tau_c < 1, k + "tau_c", p + "tau_c must be in (0, 1)");
    need(std::isfinite(c.gate_log_affinity) && c.gate_log_affinity < 0, k + "gate_log_affinity",
         p + "gate_log_affinity must be < 0");
    need(c.giou_weight >= 0 && c.giou_weight <= 10, k + "giou_weight", p + "giou_weight must be in [0, 10]");
    need(c.position_giou_scale > 0 && c.position_giou_scale <= 100, k + "position_giou_scale",
         p + "position_giou_scale must be in (0, 100]");
    need(c.position_giou_min >= -1 && c.position_giou_min < 1, k + "position_giou_min",
         p + "position_giou_min must be in [-1, 1)");
    need(std::isfinite(c.footprint_gate_speed) && c.footprint_gate_speed >= 0 && c.footprint_gate_speed <= 100,
         k + "footprint_gate_speed", p + "footprint_gate_speed must be in [0, 100] m/s");
    need(c.size_window >= 1 && c.size_window <= kMaxSizeWindow, k + "size_window",
         p + "size_window must be in [1, " + std::to_string(kMaxSizeWindow) + "]");
    bounded(c.termination_constant, "termination_constant", true);
    need(c.birth_confidence_factor > 0 && c.birth_confidence_factor <= 1, k + "birth_confidence_factor",
         p + "birth_confidence_factor must be in (0, 1]");
    bounded(c.measurement.xy, "measurement.xy", true);
    bounded(c.measurement.z, "measurement.z", true);
    bounded(c.measurement.yaw, "measurement.yaw", true);
    bounded(c.measurement.velocity, "measurement.velocity", false);
    bounded(c.process.accel, "process.accel", false);
    bounded(c.process.yaw_accel, "process.yaw_accel", false);
    bounded(c.process.vertical_accel, "process.vertical_accel", false);
    bounded(c.process.position, "process.position", false);
    bounded(c.process.yaw, "process.yaw", false);
    bounded(c.process.sensor_frame_position, "process.sensor_frame_position", false);
    bounded(c.initial.speed, "initial.speed", true);
    bounded(c.initial.yaw_rate, "initial.yaw_rate", true);
    bounded(c.initial.vertical, "initial.vertical", true);
    need(c.max_missed_seconds > 0 && c.max_missed_seconds <= kMaxSeconds, k + "max_missed_seconds",
         p + "max_missed_seconds must be in (0, 3600]");
    const StepNoise& s = c.step;
    need(std::isfinite(s.step_seconds) && s.step_seconds > 0, k + "step.seconds", p + "step.seconds must be > 0");
    bounded(s.initial_rate, "step.initial_rate", true);
    bounded(s.process_speed, "step.process_speed", false);
    for (int u = 0; u < 4; ++u) {
      const std::size_t j = static_cast<std::size_t>(u);
      bounded(s.initial[j], "step.initial", true);
      bounded(s.measurement[j], "step.measurement", true);
      bounded(s.process[j], "step.process", false);
      bounded(s.process_rate[j], "step.process_rate", false);
    }
  }
  need(t.history_length >= 2 && t.history_length <= kMaxHistoryLength, "history_length",
       "history_length must be in [2, " + std::to_string(kMaxHistoryLength) + "]");
  need(t.max_dt > 0 && t.max_dt <= kMaxSeconds, "max_dt", "max_dt must be in (0, 3600] s");
  need(t.predict_dt > 0 && t.predict_dt <= kMaxSeconds, "predict_dt", "predict_dt must be in (0, 3600] s");
  need(t.detection_nms_iou >= 0 && t.detection_nms_iou < 1, "detection_nms_iou",
       "detection_nms_iou must be in [0, 1) (0: off)");
}

}  // namespace mot3d
