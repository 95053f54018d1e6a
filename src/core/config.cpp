#include "mot3d/config.hpp"
#include "mot3d/config_limits.hpp"

#include <cmath>
#include <stdexcept>

namespace mot3d {

namespace {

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

TrackerConfig kitti_preset() {
  TrackerConfig t;
  t.classes[static_cast<int>(Category::Car)] = vehicle_defaults();
  t.classes[static_cast<int>(Category::Pedestrian)] = pedestrian_defaults();
  // Cyclists: CV measured far better than CTRV on the KITTI train split (README, Tuning).
  ClassConfig cyc = vehicle_defaults();
  cyc.motion = MotionModelKind::CV;
  cyc.process.accel = 2.0;
  cyc.process.sensor_frame_position = 3.0;
  cyc.initial.speed = 5.0;
  cyc.score = ReportScore::Confidence;
  t.classes[static_cast<int>(Category::Cyclist)] = cyc;
  for (auto& c : t.classes) {
    c.beta = 5.35;
    c.tau_c = 0.45;
    c.gate_log_affinity = -6.5;
    c.size_window = 15;
    c.termination_constant = 0.6;
  }
  t.predict_dt = 0.1;
  return t;
}

TrackerConfig nuscenes_preset() {
  TrackerConfig t = kitti_preset();
  for (auto& c : t.classes) {
    c.beta = 1.35;
    c.tau_c = 0.45;
    c.gate_log_affinity = -4.5;
    c.size_window = 5;
    c.termination_constant = 0.05;
  }
  t.predict_dt = 0.5;
  return t;
}

TrackerConfig preset(const std::string& name) {
  if (name == "kitti") return kitti_preset();
  if (name == "nuscenes") return nuscenes_preset();
  throw std::invalid_argument("unknown preset '" + name + "' (kitti or nuscenes)");
}

namespace {
// Upper bounds keep memory and time per frame bounded whatever a configuration says.
constexpr double kMaxSeconds = 3600.0;
constexpr double kMaxNoise = 1e6;
}  // namespace

void validate(const TrackerConfig& t) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("invalid configuration: " + what);
  };
  for (int i = 0; i < kNumCategories; ++i) {
    const ClassConfig& c = t.classes[static_cast<std::size_t>(i)];
    const std::string p = std::string(to_string(static_cast<Category>(i))) + ".";
    need(std::isfinite(c.beta) && c.beta >= 0, p + "beta must be >= 0");
    need(c.tau_c > 0 && c.tau_c < 1, p + "tau_c must be in (0, 1)");
    need(std::isfinite(c.gate_log_affinity) && c.gate_log_affinity < 0, p + "gate_log_affinity must be < 0");
    need(c.size_window >= 1 && c.size_window <= kMaxSizeWindow,
         p + "size_window must be in [1, " + std::to_string(kMaxSizeWindow) + "]");
    need(c.termination_constant > 0, p + "termination_constant must be > 0");
    need(c.birth_confidence_factor > 0 && c.birth_confidence_factor <= 1,
         p + "birth_confidence_factor must be in (0, 1]");
    need(c.measurement.xy > 0 && c.measurement.z > 0 && c.measurement.yaw > 0,
         p + "measurement noise must be > 0");
    need(c.process.accel >= 0 && c.process.yaw_accel >= 0 && c.process.vertical_accel >= 0 &&
             c.process.position >= 0 && c.process.yaw >= 0 && c.process.sensor_frame_position >= 0,
         p + "process noise must be >= 0");
    need(c.initial.speed > 0 && c.initial.yaw_rate > 0 && c.initial.vertical > 0,
         p + "initial uncertainty must be > 0");
    need(c.max_missed_seconds > 0 && c.max_missed_seconds <= kMaxSeconds,
         p + "max_missed_seconds must be in (0, 3600]");
    const double noise[] = {c.measurement.xy, c.measurement.z, c.measurement.yaw, c.process.accel,
                            c.process.yaw_accel, c.process.vertical_accel, c.process.position, c.process.yaw,
                            c.process.sensor_frame_position, c.initial.speed, c.initial.yaw_rate,
                            c.initial.vertical, c.beta, c.termination_constant};
    for (double v : noise) need(std::isfinite(v) && v <= kMaxNoise, p + "noise, beta and termination constants must be <= 1e6");
  }
  need(t.history_length >= 2 && t.history_length <= kMaxHistoryLength,
       "history_length must be in [2, " + std::to_string(kMaxHistoryLength) + "]");
  need(t.max_dt > 0 && t.max_dt <= kMaxSeconds, "max_dt must be in (0, 3600] s");
  need(t.predict_dt > 0 && t.predict_dt <= kMaxSeconds, "predict_dt must be in (0, 3600] s");
}

}  // namespace mot3d
