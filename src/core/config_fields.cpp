#include "mot3d/config_fields.hpp"

#include "mot3d/config_limits.hpp"
#include "mot3d/names.hpp"

#include <cmath>
#include <cstdio>

namespace mot3d {

namespace {

template <auto Table, class E>
ChoiceRef choice_ref(E& e) {
  return {&e, [](const void* p) { return name_in(Table(), *static_cast<const E*>(p)); },
          [](void* p, std::string_view name) {
            const auto v = parse_name(Table(), name);
            if (v) *static_cast<E*>(p) = *v;
            return v.has_value();
          },
          [] { return joined_names(Table()); }};
}

constexpr double kInf = std::numeric_limits<double>::infinity();
// Upper bounds keep memory and time per frame bounded whatever a configuration says.
constexpr double kMaxSeconds = 3600.0;
constexpr double kMaxNoise = 1e6;

constexpr FieldBounds in_closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr FieldBounds in_left_open(double lo, double hi) { return {lo, hi, true, false}; }
constexpr FieldBounds in_right_open(double lo, double hi) { return {lo, hi, false, true}; }
constexpr FieldBounds in_open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr FieldBounds kNone{};
constexpr FieldBounds kNoise = in_closed(0, kMaxNoise);           // may be zero
constexpr FieldBounds kPositiveNoise = in_left_open(0, kMaxNoise);

// The member of a global / per-class field, as ConfigField::at.
#define MOT3D_GLOBAL(member) [](TrackerConfig& t, std::size_t) -> FieldRef { return &t.member; }
#define MOT3D_CLASS(member) [](TrackerConfig& t, std::size_t i) -> FieldRef { return &t.classes[i].member; }
#define MOT3D_GLOBAL_CHOICE(member, table) \
  [](TrackerConfig& t, std::size_t) -> FieldRef { return choice_ref<table>(t.member); }
#define MOT3D_CLASS_CHOICE(member, table) \
  [](TrackerConfig& t, std::size_t i) -> FieldRef { return choice_ref<table>(t.classes[i].member); }

constexpr auto G = FieldScope::Global;
constexpr auto C = FieldScope::PerClass;

const std::vector<ConfigField>& all_fields() {
  static const std::vector<ConfigField> fields{
      {"solver", G, kNone, "", "linear assignment solver of both association stages",
       MOT3D_GLOBAL_CHOICE(solver, solver_names)},
      {"termination", G, kNone, "",
       "cost of terminating a low tracklet (global block B): seed -log(max(c - conf, 1e-20)), paper -log(1 - conf)",
       MOT3D_GLOBAL_CHOICE(termination, termination_names)},
      {"history_length", G, in_closed(2, kMaxHistoryLength), "", "states kept per tracklet (bounded history)",
       MOT3D_GLOBAL(history_length)},
      {"max_dt", G, in_left_open(0, kMaxSeconds), "s", "larger gaps between frames are predicted as this", MOT3D_GLOBAL(max_dt)},
      {"predict_dt", G, in_closed(0, kMaxSeconds), "s",
       "horizon of the reported prediction (and of nuScenes velocities); 0: one frame period (1 / --frame-rate, "
       "0.5 s on nuScenes keyframes)",
       MOT3D_GLOBAL(predict_dt)},
      {"detection_nms_iou", G, in_right_open(0, 1), "",
       "drop the lower-scored of two same-class detections whose bird's-eye IoU exceeds this; 0: off",
       MOT3D_GLOBAL(detection_nms_iou)},
      {"class_handover_m", G, in_closed(0, 10), "m",
       "a Pedestrian or Cyclist detection this close to a high tracklet of the other class, and to none of its own, "
       "takes that class; 0: off",
       MOT3D_GLOBAL(class_handover_m)},
      {"report_prediction", G, kNone, "", "report each tracklet's prediction predict_dt ahead",
       MOT3D_GLOBAL(report_prediction)},
      {"output.skip_newborn", G, kNone, "", "do not report a tracklet born this frame", MOT3D_GLOBAL(output.skip_newborn)},
      {"output.only_associated", G, kNone, "", "report only tracklets associated this frame",
       MOT3D_GLOBAL(output.only_associated)},
      {"output.only_high", G, kNone, "", "report only high-confidence tracklets", MOT3D_GLOBAL(output.only_high)},
      {"output.image_box", G, kNone, "",
       "2D box written: the detection's (coasting: the 3D box projected, clipped) or always the projection (seed code)",
       MOT3D_GLOBAL_CHOICE(output.image_box, image_box_names)},
      {"output.box", G, kNone, "",
       "3D box written: the filter's, the associated detection's, or the two blended by the tracklet's confidence "
       "(the filter's weight; coasting: the filter's)",
       MOT3D_GLOBAL_CHOICE(output.box, reported_box_names)},
      {"output.score", FieldScope::EveryClass, kNone, "", "sets `classes.CLASS.score` of every class",
       MOT3D_CLASS_CHOICE(score, score_names)},
      {"ablation.reidentification", G, kNone, "", "re-identification: merge low into high tracklets (global block A)",
       MOT3D_GLOBAL(ablation.reidentification)},
      {"ablation.local_stage", G, kNone, "", "false: global association only (every tracklet is low)",
       MOT3D_GLOBAL(ablation.local_stage)},
      {"ablation.force_cv", G, kNone, "", "constant velocity for every class", MOT3D_GLOBAL(ablation.force_cv)},
      {"ablation.size_affinity", G, kNone, "", "add the size term to the affinity", MOT3D_GLOBAL(ablation.size_affinity)},

      {"motion", C, kNone, "", "motion model", MOT3D_CLASS_CHOICE(motion, motion_model_names)},
      {"size_form", C, kNone, "", "size affinity: product of relative differences (paper eq. 11) or their sum (seed code)",
       MOT3D_CLASS_CHOICE(size_form, size_form_names)},
      {"size_update", C, kNone, "",
       "box size: mean of the last size_window detections, or recursive (seed code)",
       MOT3D_CLASS_CHOICE(size_update, size_update_names)},
      {"tracklet_affinity", C, kNone, "",
       "re-identification affinity: propagate both filters, or the mean velocity (seed code)",
       MOT3D_CLASS_CHOICE(tracklet_affinity, tracklet_affinity_names)},
      {"beta", C, kNoise, "", "confidence decay with missed frames and length (paper eq. 2)", MOT3D_CLASS(beta)},
      {"tau_c", C, in_open(0, 1), "", "a tracklet is high when its confidence exceeds this", MOT3D_CLASS(tau_c)},
      {"gate_log_affinity", C, {-kInf, 0, false, true}, "", "pairs with affinity <= this are infeasible",
       MOT3D_CLASS(gate_log_affinity)},
      {"giou_weight", C, in_closed(0, 10), "", "weight w of an extra w * (3D GIoU - 1) affinity term; 0: none",
       MOT3D_CLASS(giou_weight)},
      {"position_affinity", C, kNone, "",
       "position term of tracklet-detection affinities: -d^2/2 (Mahalanobis) or s * (GIoU - 1)",
       MOT3D_CLASS_CHOICE(position_affinity, position_affinity_names)},
      {"position_giou_scale", C, in_left_open(0, 100), "", "s of position_affinity giou", MOT3D_CLASS(position_giou_scale)},
      {"position_giou_min", C, in_right_open(-1, 1), "", "position_affinity giou: pairs need a GIoU above this",
       MOT3D_CLASS(position_giou_min)},
      {"footprint_gate_speed", C, in_closed(0, 100), "m/s",
       "with ego poses, a detection farther than half the footprint diagonal plus this speed times the time since "
       "the last association is infeasible; 0: off",
       MOT3D_CLASS(footprint_gate_speed)},
      {"size_window", C, in_closed(1, kMaxSizeWindow), "", "associated sizes the box size follows", MOT3D_CLASS(size_window)},
      {"confidence_window", C, in_closed(0, kMaxConfidenceWindow), "",
       "associations whose mean exp(affinity) is the confidence; 0: the tracklet's whole life (paper)",
       MOT3D_CLASS(confidence_window)},
      {"termination_constant", C, kPositiveNoise, "", "c of termination seed", MOT3D_CLASS(termination_constant)},
      {"birth_confidence_factor", C, in_left_open(0, 1), "", "a newborn tracklet's confidence is this * tau_c",
       MOT3D_CLASS(birth_confidence_factor)},
      {"min_report_confidence", C, in_closed(0, 1), "", "tracklets below this confidence are not reported",
       MOT3D_CLASS(min_report_confidence)},
      {"max_missed_seconds", C, in_left_open(0, kMaxSeconds), "s", "tracklets unseen longer are dropped (memory bound)",
       MOT3D_CLASS(max_missed_seconds)},
      {"score", C, kNone, "", "score written for this class's boxes (mean_detection: mean over the track so far)",
       MOT3D_CLASS_CHOICE(score, score_names)},
      {"process.accel", C, kNoise, "m/s^2", "longitudinal (ctrv) or planar per-axis (cv) acceleration noise",
       MOT3D_CLASS(process.accel)},
      {"process.yaw_accel", C, kNoise, "rad/s^2", "yaw acceleration noise", MOT3D_CLASS(process.yaw_accel)},
      {"process.vertical_accel", C, kNoise, "m/s^2", "vertical acceleration noise", MOT3D_CLASS(process.vertical_accel)},
      {"process.position", C, kNoise, "m/sqrt(s)", "extra position random walk (model mismatch)",
       MOT3D_CLASS(process.position)},
      {"process.yaw", C, kNoise, "rad/sqrt(s)", "extra yaw random walk", MOT3D_CLASS(process.yaw)},
      {"process.sensor_frame_position", C, kNoise, "m/sqrt(s)",
       "position random walk added without ego poses, for the ego's own motion", MOT3D_CLASS(process.sensor_frame_position)},
      {"measurement.xy", C, kPositiveNoise, "m", "standard deviation of a detection's x and y", MOT3D_CLASS(measurement.xy)},
      {"measurement.z", C, kPositiveNoise, "m", "standard deviation of a detection's z", MOT3D_CLASS(measurement.z)},
      {"measurement.yaw", C, kPositiveNoise, "rad", "standard deviation of a detection's yaw", MOT3D_CLASS(measurement.yaw)},
      {"measurement.velocity", C, kNoise, "m/s",
       "standard deviation of a detection's own velocity, per axis (ctrv, cv); 0: such velocities are ignored",
       MOT3D_CLASS(measurement.velocity)},
      {"initial.speed", C, kPositiveNoise, "m/s", "initial standard deviation of the speed", MOT3D_CLASS(initial.speed)},
      {"initial.yaw_rate", C, kPositiveNoise, "rad/s", "initial standard deviation of the yaw rate",
       MOT3D_CLASS(initial.yaw_rate)},
      {"initial.vertical", C, kPositiveNoise, "m/s", "initial standard deviation of the vertical speed",
       MOT3D_CLASS(initial.vertical)},
      {"step.seconds", C, {0, kInf, true, false}, "s", "seed_ctrv, seed_cv: one filter step", MOT3D_CLASS(step.step_seconds)},
      {"step.initial", C, kPositiveNoise, "m^2, yaw rad^2",
       "seed_ctrv, seed_cv: P0 of x, y, z, yaw (KITTI camera axes)", MOT3D_CLASS(step.initial)},
      {"step.initial_rate", C, kPositiveNoise, "(m/step)^2, yaw (rad/step)^2", "seed_ctrv, seed_cv: P0 of every rate state",
       MOT3D_CLASS(step.initial_rate)},
      {"step.process", C, kNoise, "m^2, yaw rad^2", "seed_ctrv, seed_cv: Q of x, y, z, yaw per step", MOT3D_CLASS(step.process)},
      {"step.process_rate", C, kNoise, "(m/step)^2, yaw (rad/step)^2", "seed_cv: Q of dx, dy, dz, dyaw per step",
       MOT3D_CLASS(step.process_rate)},
      {"step.process_speed", C, kNoise, "(m/step)^2", "seed_ctrv: Q of the speed per step", MOT3D_CLASS(step.process_speed)},
      {"step.measurement", C, kPositiveNoise, "m^2, yaw rad^2", "seed_ctrv, seed_cv: R of x, y, z, yaw",
       MOT3D_CLASS(step.measurement)},
  };
  return fields;
}

#undef MOT3D_GLOBAL
#undef MOT3D_CLASS
#undef MOT3D_GLOBAL_CHOICE
#undef MOT3D_CLASS_CHOICE

// "1e6" rather than "1e+06": the bounds read as they are written here.
std::string bound_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  std::string s = buf;
  const auto e = s.find("e+");
  if (e != std::string::npos) {
    std::size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') ++digits;
    s = s.substr(0, e + 1) + s.substr(digits);
  }
  return s;
}

}  // namespace

bool FieldBounds::contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string FieldBounds::text() const {
  if (std::isinf(lo) && std::isinf(hi)) return "any";
  if (std::isinf(hi)) return std::string(lo_open ? "> " : ">= ") + bound_text(lo);
  if (std::isinf(lo)) return std::string(hi_open ? "< " : "<= ") + bound_text(hi);
  return (lo_open ? "in (" : "in [") + bound_text(lo) + ", " + bound_text(hi) + (hi_open ? ")" : "]");
}

const std::vector<ConfigField>& config_fields() { return all_fields(); }

std::string field_key(const ConfigField& field, std::size_t class_index) {
  if (field.scope != FieldScope::PerClass) return std::string(field.key);
  return std::string("classes.") + to_string(static_cast<Category>(class_index)) + "." + std::string(field.key);
}

}  // namespace mot3d
