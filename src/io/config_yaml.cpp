#include "mot3d/io/config_yaml.hpp"

#include "mot3d/config_limits.hpp"
#include "mot3d/field_error.hpp"
#include "mot3d/io/errors.hpp"
#include "mot3d/io/yaml_reader.hpp"
#include "mot3d/names.hpp"
#include "text_fields.hpp"

#include <map>

namespace mot3d::io {

namespace {

// Names of the seed-code options in the YAML schema.
const std::vector<std::pair<std::string, SizeAffinityForm>> kSizeForms{{"product", SizeAffinityForm::Product},
                                                                      {"sum", SizeAffinityForm::Sum}};
const std::vector<std::pair<std::string, SizeUpdate>> kSizeUpdates{{"window_mean", SizeUpdate::WindowMean},
                                                                   {"recursive", SizeUpdate::Recursive}};
const std::vector<std::pair<std::string, TrackletAffinity>> kTrackletAffinities{
    {"filter", TrackletAffinity::Filter}, {"mean_velocity", TrackletAffinity::MeanVelocity}};
const std::vector<std::pair<std::string, PositionAffinity>> kPositionAffinities{
    {"mahalanobis", PositionAffinity::Mahalanobis}, {"giou", PositionAffinity::Giou}};
const std::vector<std::pair<std::string, ImageBoxSource>> kImageBoxes{{"detection", ImageBoxSource::Detection},
                                                                      {"projection", ImageBoxSource::Projection}};
const std::vector<std::pair<std::string, ReportedBox>> kReportedBoxes{{"filter", ReportedBox::Filter},
                                                                     {"detection", ReportedBox::Detection}};

using Field = YamlReader::Field;

void apply_class(const YamlReader& r, const YAML::Node& node, ClassConfig& c, const std::string& path) {
  auto num = [&r](double& field) { return Field([&r, &field](const YAML::Node& v, const std::string& k) { field = r.number(v, k); }); };
  r.section(node, path,
            {{"motion", [&](const YAML::Node& v, const std::string& k) { c.motion = r.choice(v, k, motion_model_names()); }},
             {"beta", num(c.beta)},
             {"tau_c", num(c.tau_c)},
             {"gate_log_affinity", num(c.gate_log_affinity)},
             {"giou_weight", num(c.giou_weight)},
             {"position_affinity",
              [&](const YAML::Node& v, const std::string& k) { c.position_affinity = r.choice(v, k, kPositionAffinities); }},
             {"position_giou_scale", num(c.position_giou_scale)},
             {"position_giou_min", num(c.position_giou_min)},
             {"footprint_gate_speed", num(c.footprint_gate_speed)},
             {"size_window", [&](const YAML::Node& v, const std::string& k) { c.size_window = r.integer(v, k, 1, kMaxSizeWindow); }},
             {"termination_constant", num(c.termination_constant)},
             {"birth_confidence_factor", num(c.birth_confidence_factor)},
             {"min_report_confidence", num(c.min_report_confidence)},
             {"max_missed_seconds", num(c.max_missed_seconds)},
             {"score", [&](const YAML::Node& v, const std::string& k) { c.score = r.choice(v, k, score_names()); }},
             {"size_form", [&](const YAML::Node& v, const std::string& k) { c.size_form = r.choice(v, k, kSizeForms); }},
             {"size_update", [&](const YAML::Node& v, const std::string& k) { c.size_update = r.choice(v, k, kSizeUpdates); }},
             {"tracklet_affinity",
              [&](const YAML::Node& v, const std::string& k) { c.tracklet_affinity = r.choice(v, k, kTrackletAffinities); }},
             {"step", [&](const YAML::Node& n, const std::string& p) {
                auto four = [&r](std::array<double, 4>& field) {
                  return Field([&r, &field](const YAML::Node& v, const std::string& k) {
                    const auto x = r.numbers(v, k, 4);
                    for (std::size_t i = 0; i < 4; ++i) field[i] = x[i];
                  });
                };
                r.section(n, p,
                          {{"seconds", num(c.step.step_seconds)},
                           {"initial", four(c.step.initial)},
                           {"initial_rate", num(c.step.initial_rate)},
                           {"process", four(c.step.process)},
                           {"process_rate", four(c.step.process_rate)},
                           {"process_speed", num(c.step.process_speed)},
                           {"measurement", four(c.step.measurement)}});
              }},
             {"process",
              [&](const YAML::Node& n, const std::string& p) {
                r.section(n, p,
                          {{"accel", num(c.process.accel)},
                           {"yaw_accel", num(c.process.yaw_accel)},
                           {"vertical_accel", num(c.process.vertical_accel)},
                           {"position", num(c.process.position)},
                           {"yaw", num(c.process.yaw)},
                           {"sensor_frame_position", num(c.process.sensor_frame_position)}});
              }},
             {"measurement",
              [&](const YAML::Node& n, const std::string& p) {
                r.section(n, p, {{"xy", num(c.measurement.xy)}, {"z", num(c.measurement.z)}, {"yaw", num(c.measurement.yaw)},
                                 {"velocity", num(c.measurement.velocity)}});
              }},
             {"initial", [&](const YAML::Node& n, const std::string& p) {
                r.section(n, p,
                          {{"speed", num(c.initial.speed)},
                           {"yaw_rate", num(c.initial.yaw_rate)},
                           {"vertical", num(c.initial.vertical)}});
              }}});
}

void apply_root(const YamlReader& r, TrackerConfig& t) {
  const YAML::Node& root = r.root();
  if (!root || root.IsNull()) return;
  auto flag = [&r](bool& field) { return Field([&r, &field](const YAML::Node& v, const std::string& k) { field = r.boolean(v, k); }); };
  r.section(
      root, "",
      {{"preset", [](const YAML::Node&, const std::string&) {}},  // handled by the caller
       {"solver", [&](const YAML::Node& v, const std::string& k) { t.solver = r.choice(v, k, solver_names()); }},
       {"termination", [&](const YAML::Node& v, const std::string& k) { t.termination = r.choice(v, k, termination_names()); }},
       {"history_length", [&](const YAML::Node& v, const std::string& k) { t.history_length = r.integer(v, k, 2, kMaxHistoryLength); }},
       {"max_dt", [&](const YAML::Node& v, const std::string& k) { t.max_dt = r.number(v, k); }},
       {"predict_dt", [&](const YAML::Node& v, const std::string& k) { t.predict_dt = r.number(v, k); }},
       {"detection_nms_iou", [&](const YAML::Node& v, const std::string& k) { t.detection_nms_iou = r.number(v, k); }},
       {"report_prediction", flag(t.report_prediction)},
       {"output",
        [&](const YAML::Node& n, const std::string& p) {
          r.section(n, p,
                    {{"skip_newborn", flag(t.output.skip_newborn)},
                     {"image_box", [&](const YAML::Node& v, const std::string& k) { t.output.image_box = r.choice(v, k, kImageBoxes); }},
                     {"box", [&](const YAML::Node& v, const std::string& k) { t.output.box = r.choice(v, k, kReportedBoxes); }},
                     {"only_associated", flag(t.output.only_associated)},
                     {"only_high", flag(t.output.only_high)},
                     {"score", [&](const YAML::Node& v, const std::string& k) {  // every class at once
                        const ReportScore s = r.choice(v, k, score_names());
                        for (auto& c : t.classes) c.score = s;
                      }}});
        }},
       {"ablation",
        [&](const YAML::Node& n, const std::string& p) {
          r.section(n, p,
                    {{"reidentification", flag(t.ablation.reidentification)},
                     {"local_stage", flag(t.ablation.local_stage)},
                     {"force_cv", flag(t.ablation.force_cv)},
                     {"size_affinity", flag(t.ablation.size_affinity)}});
        }},
       {"classes", [&](const YAML::Node& n, const std::string& p) {
          // "all" first, then each class, whatever their order in the file.
          std::map<std::string, YamlReader::Field> classes{
              {"all", [&](const YAML::Node& v, const std::string& k) {
                 for (auto& c : t.classes) apply_class(r, v, c, k);
               }}};
          for (const auto& [name, cat] : category_names()) {
            const Category c = cat;
            classes[name] = [&r, &t, c](const YAML::Node& v, const std::string& k) { apply_class(r, v, t.of(c), k); };
          }
          if (n.IsMap() && n["all"]) classes.at("all")(n["all"], p + ".all");
          auto later = classes;
          later["all"] = [](const YAML::Node&, const std::string&) {};
          r.section(n, p, later);
        }}});
}

}  // namespace

TrackerConfig apply_tracker_config_yaml(const TrackerConfig& base, const std::string& yaml_text,
                                        const std::string& name) {
  const YamlReader r(yaml_text, name);
  const YAML::Node& root = r.root();
  TrackerConfig t = base;
  if (root && root.IsMap() && root["preset"]) {
    const std::string p = r.text(root["preset"], "preset");
    try {
      t = preset(p);
    } catch (const std::invalid_argument& e) {
      r.fail(root["preset"], "preset", e.what());
    }
  }
  apply_root(r, t);
  try {
    validate(t);
  } catch (const FieldError& e) {
    // A class's field may have been set for every class at once under `classes.all`.
    std::vector<std::string> keys{e.field()};
    const std::string cls = "classes.";
    if (e.field().rfind(cls, 0) == 0) {
      const auto dot = e.field().find('.', cls.size());
      if (dot != std::string::npos) keys.push_back(cls + "all" + e.field().substr(dot));
    }
    r.fail_field(keys, e.what());
  }
  return t;
}

TrackerConfig load_tracker_config(const std::string& path) {
  return apply_tracker_config_yaml(kitti_preset(), detail::read_text_file(path), path);
}

void apply_override(TrackerConfig& cfg, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ParseError("--set " + assignment, 0, "expected key=value");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  // a.b.c=v  ->  {a: {b: {c: v}}}, then the normal loader.
  std::string yaml, indent;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (dot == std::string::npos) {
      yaml += indent + part + ": " + value + "\n";
      break;
    }
    yaml += indent + part + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  cfg = apply_tracker_config_yaml(cfg, yaml, "--set " + assignment);
}

std::string tracker_config_to_yaml(const TrackerConfig& t) {
  YAML::Emitter e;
  auto b = [](bool v) { return v ? "true" : "false"; };
  e << YAML::BeginMap;
  e << YAML::Key << "solver" << YAML::Value << name_in(solver_names(), t.solver);
  e << YAML::Key << "termination" << YAML::Value << name_in(termination_names(), t.termination);
  e << YAML::Key << "history_length" << YAML::Value << t.history_length;
  e << YAML::Key << "max_dt" << YAML::Value << t.max_dt;
  e << YAML::Key << "predict_dt" << YAML::Value << t.predict_dt;
  if (t.detection_nms_iou > 0) e << YAML::Key << "detection_nms_iou" << YAML::Value << t.detection_nms_iou;
  e << YAML::Key << "report_prediction" << YAML::Value << b(t.report_prediction);
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "skip_newborn" << YAML::Value << b(t.output.skip_newborn);
  e << YAML::Key << "only_associated" << YAML::Value << b(t.output.only_associated);
  e << YAML::Key << "only_high" << YAML::Value << b(t.output.only_high);
  e << YAML::Key << "image_box" << YAML::Value
    << (t.output.image_box == ImageBoxSource::Projection ? "projection" : "detection");
  e << YAML::Key << "box" << YAML::Value << (t.output.box == ReportedBox::Detection ? "detection" : "filter");
  e << YAML::EndMap;
  e << YAML::Key << "ablation" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "reidentification" << YAML::Value << b(t.ablation.reidentification);
  e << YAML::Key << "local_stage" << YAML::Value << b(t.ablation.local_stage);
  e << YAML::Key << "force_cv" << YAML::Value << b(t.ablation.force_cv);
  e << YAML::Key << "size_affinity" << YAML::Value << b(t.ablation.size_affinity) << YAML::EndMap;
  e << YAML::Key << "classes" << YAML::Value << YAML::BeginMap;
  for (int i = 0; i < kNumCategories; ++i) {
    const ClassConfig& c = t.classes[static_cast<std::size_t>(i)];
    e << YAML::Key << to_string(static_cast<Category>(i)) << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "motion" << YAML::Value << name_in(motion_model_names(), c.motion);
    e << YAML::Key << "size_form" << YAML::Value << name_in(kSizeForms, c.size_form);
    e << YAML::Key << "size_update" << YAML::Value << name_in(kSizeUpdates, c.size_update);
    e << YAML::Key << "tracklet_affinity" << YAML::Value << name_in(kTrackletAffinities, c.tracklet_affinity);
    e << YAML::Key << "beta" << YAML::Value << c.beta;
    e << YAML::Key << "tau_c" << YAML::Value << c.tau_c;
    e << YAML::Key << "gate_log_affinity" << YAML::Value << c.gate_log_affinity;
    e << YAML::Key << "giou_weight" << YAML::Value << c.giou_weight;
    e << YAML::Key << "position_affinity" << YAML::Value << name_in(kPositionAffinities, c.position_affinity);
    e << YAML::Key << "position_giou_scale" << YAML::Value << c.position_giou_scale;
    e << YAML::Key << "position_giou_min" << YAML::Value << c.position_giou_min;
    e << YAML::Key << "footprint_gate_speed" << YAML::Value << c.footprint_gate_speed;
    e << YAML::Key << "size_window" << YAML::Value << c.size_window;
    e << YAML::Key << "termination_constant" << YAML::Value << c.termination_constant;
    e << YAML::Key << "birth_confidence_factor" << YAML::Value << c.birth_confidence_factor;
    e << YAML::Key << "min_report_confidence" << YAML::Value << c.min_report_confidence;
    e << YAML::Key << "max_missed_seconds" << YAML::Value << c.max_missed_seconds;
    e << YAML::Key << "score" << YAML::Value << name_in(score_names(), c.score);
    e << YAML::Key << "process" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "accel" << YAML::Value << c.process.accel << YAML::Key << "yaw_accel" << YAML::Value
      << c.process.yaw_accel << YAML::Key << "vertical_accel" << YAML::Value << c.process.vertical_accel
      << YAML::Key << "position" << YAML::Value << c.process.position << YAML::Key << "yaw" << YAML::Value
      << c.process.yaw << YAML::Key << "sensor_frame_position" << YAML::Value << c.process.sensor_frame_position
      << YAML::EndMap;
    e << YAML::Key << "measurement" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "xy" << YAML::Value << c.measurement.xy << YAML::Key << "z" << YAML::Value
      << c.measurement.z << YAML::Key << "yaw" << YAML::Value << c.measurement.yaw;
    if (c.measurement.velocity > 0) e << YAML::Key << "velocity" << YAML::Value << c.measurement.velocity;
    e << YAML::EndMap;
    e << YAML::Key << "initial" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "speed" << YAML::Value << c.initial.speed << YAML::Key << "yaw_rate" << YAML::Value
      << c.initial.yaw_rate << YAML::Key << "vertical" << YAML::Value << c.initial.vertical << YAML::EndMap;
    auto four = [&](const char* key, const std::array<double, 4>& v) {
      e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << v[3]
        << YAML::EndSeq;
    };
    e << YAML::Key << "step" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "seconds" << YAML::Value << c.step.step_seconds;
    four("initial", c.step.initial);
    e << YAML::Key << "initial_rate" << YAML::Value << c.step.initial_rate;
    four("process", c.step.process);
    four("process_rate", c.step.process_rate);
    e << YAML::Key << "process_speed" << YAML::Value << c.step.process_speed;
    four("measurement", c.step.measurement);
    e << YAML::EndMap;
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace mot3d::io
