#include "mot3d/io/config_yaml.hpp"

#include "mot3d/io/errors.hpp"
#include "text_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <sstream>

namespace mot3d::io {

namespace {

struct Ctx {
  std::string name;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    throw ParseError(name, static_cast<std::size_t>(n.Mark().line + 1), msg);
  }
  template <class T>
  T as(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, "bad value for '" + key + "'");
    }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    const double v = as<double>(n, key);
    if (!std::isfinite(v)) fail(n, "'" + key + "' must be finite");
    return v;
  }
};

using Setter = std::function<void(const YAML::Node&)>;

ReportScore parse_score(const Ctx& ctx, const YAML::Node& n) {
  const auto v = ctx.as<std::string>(n, "score");
  if (v == "detection") return ReportScore::Detection;
  if (v == "confidence") return ReportScore::Confidence;
  if (v == "product") return ReportScore::Product;
  if (v == "mean_detection") return ReportScore::MeanDetection;
  ctx.fail(n, "score must be detection, confidence, product or mean_detection");
}

const char* motion_name(MotionModelKind m) {
  switch (m) {
    case MotionModelKind::CTRV: return "ctrv";
    case MotionModelKind::CV: return "cv";
    case MotionModelKind::SeedCtrv: return "seed_ctrv";
    case MotionModelKind::SeedCv: return "seed_cv";
  }
  return "ctrv";
}

const char* score_name(ReportScore s) {
  switch (s) {
    case ReportScore::Detection: return "detection";
    case ReportScore::Confidence: return "confidence";
    case ReportScore::Product: return "product";
    case ReportScore::MeanDetection: return "mean_detection";
  }
  return "product";
}

void apply_map(const Ctx& ctx, const YAML::Node& node, const std::string& where,
               const std::map<std::string, Setter>& setters) {
  if (!node.IsMap()) ctx.fail(node, "'" + where + "' must be a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    auto it = setters.find(key);
    if (it == setters.end()) ctx.fail(kv.first, "unknown key '" + where + (where.empty() ? "" : ".") + key + "'");
    it->second(kv.second);
  }
}

void apply_class(const Ctx& ctx, const YAML::Node& node, ClassConfig& c, const std::string& where) {
  auto num = [&](double& field, const std::string& key) {
    return Setter([&ctx, &field, key](const YAML::Node& n) { field = ctx.number(n, key); });
  };
  apply_map(ctx, node, where,
            {{"motion",
              [&](const YAML::Node& n) {
                const auto s = ctx.as<std::string>(n, "motion");
                if (s == "ctrv" || s == "CTRV") c.motion = MotionModelKind::CTRV;
                else if (s == "cv" || s == "CV") c.motion = MotionModelKind::CV;
                else if (s == "seed_ctrv") c.motion = MotionModelKind::SeedCtrv;
                else if (s == "seed_cv") c.motion = MotionModelKind::SeedCv;
                else ctx.fail(n, "motion must be ctrv, cv, seed_ctrv or seed_cv");
              }},
             {"size_form",
              [&](const YAML::Node& n) {
                const auto s = ctx.as<std::string>(n, "size_form");
                if (s == "product") c.size_form = SizeAffinityForm::Product;
                else if (s == "sum") c.size_form = SizeAffinityForm::Sum;
                else ctx.fail(n, "size_form must be product or sum");
              }},
             {"size_update",
              [&](const YAML::Node& n) {
                const auto s = ctx.as<std::string>(n, "size_update");
                if (s == "window_mean") c.size_update = SizeUpdate::WindowMean;
                else if (s == "recursive") c.size_update = SizeUpdate::Recursive;
                else ctx.fail(n, "size_update must be window_mean or recursive");
              }},
             {"tracklet_affinity",
              [&](const YAML::Node& n) {
                const auto s = ctx.as<std::string>(n, "tracklet_affinity");
                if (s == "filter") c.tracklet_affinity = TrackletAffinity::Filter;
                else if (s == "mean_velocity") c.tracklet_affinity = TrackletAffinity::MeanVelocity;
                else ctx.fail(n, "tracklet_affinity must be filter or mean_velocity");
              }},
             {"step",
              [&](const YAML::Node& n) {
                auto four = [&](std::array<double, 4>& field, const std::string& key) {
                  return Setter([&ctx, &field, key](const YAML::Node& v) {
                    if (!v.IsSequence() || v.size() != 4) ctx.fail(v, "'" + key + "' must be a list of 4 numbers");
                    for (std::size_t i = 0; i < 4; ++i) field[i] = ctx.number(v[i], key);
                  });
                };
                apply_map(ctx, n, where + ".step",
                          {{"seconds", num(c.step.step_seconds, "seconds")},
                           {"initial", four(c.step.initial, "initial")},
                           {"initial_rate", num(c.step.initial_rate, "initial_rate")},
                           {"process", four(c.step.process, "process")},
                           {"process_rate", four(c.step.process_rate, "process_rate")},
                           {"process_speed", num(c.step.process_speed, "process_speed")},
                           {"measurement", four(c.step.measurement, "measurement")}});
              }},
             {"beta", num(c.beta, "beta")},
             {"tau_c", num(c.tau_c, "tau_c")},
             {"gate_log_affinity", num(c.gate_log_affinity, "gate_log_affinity")},
             {"size_window", [&](const YAML::Node& n) { c.size_window = ctx.as<int>(n, "size_window"); }},
             {"termination_constant", num(c.termination_constant, "termination_constant")},
             {"birth_confidence_factor", num(c.birth_confidence_factor, "birth_confidence_factor")},
             {"min_report_confidence", num(c.min_report_confidence, "min_report_confidence")},
             {"max_missed_seconds", num(c.max_missed_seconds, "max_missed_seconds")},
             {"score", [&](const YAML::Node& s) { c.score = parse_score(ctx, s); }},
             {"process",
              [&](const YAML::Node& n) {
                apply_map(ctx, n, where + ".process",
                          {{"accel", num(c.process.accel, "accel")},
                           {"yaw_accel", num(c.process.yaw_accel, "yaw_accel")},
                           {"vertical_accel", num(c.process.vertical_accel, "vertical_accel")},
                           {"position", num(c.process.position, "position")},
                           {"yaw", num(c.process.yaw, "yaw")},
                           {"sensor_frame_position", num(c.process.sensor_frame_position, "sensor_frame_position")}});
              }},
             {"measurement",
              [&](const YAML::Node& n) {
                apply_map(ctx, n, where + ".measurement",
                          {{"xy", num(c.measurement.xy, "xy")},
                           {"z", num(c.measurement.z, "z")},
                           {"yaw", num(c.measurement.yaw, "yaw")}});
              }},
             {"initial", [&](const YAML::Node& n) {
                apply_map(ctx, n, where + ".initial",
                          {{"speed", num(c.initial.speed, "speed")},
                           {"yaw_rate", num(c.initial.yaw_rate, "yaw_rate")},
                           {"vertical", num(c.initial.vertical, "vertical")}});
              }}});
}

void apply_root(const Ctx& ctx, const YAML::Node& root, TrackerConfig& t) {
  if (!root || root.IsNull()) return;
  auto flag = [&](bool& field, const std::string& key) {
    return Setter([&ctx, &field, key](const YAML::Node& n) { field = ctx.as<bool>(n, key); });
  };
  apply_map(
      ctx, root, "",
      {{"preset", [&](const YAML::Node&) {}},  // handled by the caller
       {"solver",
        [&](const YAML::Node& n) {
          const auto s = ctx.as<std::string>(n, "solver");
          if (s == "greedy") t.solver = LapSolverKind::Greedy;
          else if (s == "hungarian") t.solver = LapSolverKind::Hungarian;
          else ctx.fail(n, "solver must be greedy or hungarian");
        }},
       {"termination",
        [&](const YAML::Node& n) {
          const auto s = ctx.as<std::string>(n, "termination");
          if (s == "seed") t.termination = TerminationCost::SeedCode;
          else if (s == "paper") t.termination = TerminationCost::Paper;
          else ctx.fail(n, "termination must be seed or paper");
        }},
       {"history_length", [&](const YAML::Node& n) { t.history_length = ctx.as<int>(n, "history_length"); }},
       {"max_dt", [&](const YAML::Node& n) { t.max_dt = ctx.number(n, "max_dt"); }},
       {"predict_dt", [&](const YAML::Node& n) { t.predict_dt = ctx.number(n, "predict_dt"); }},
       {"report_prediction", flag(t.report_prediction, "report_prediction")},
       {"output",
        [&](const YAML::Node& n) {
          apply_map(ctx, n, "output",
                    {{"skip_newborn", flag(t.output.skip_newborn, "skip_newborn")},
                     {"image_box",
                      [&](const YAML::Node& v) {
                        const auto s = ctx.as<std::string>(v, "image_box");
                        if (s == "detection") t.output.image_box = ImageBoxSource::Detection;
                        else if (s == "projection") t.output.image_box = ImageBoxSource::Projection;
                        else ctx.fail(v, "image_box must be detection or projection");
                      }},
                     {"only_associated", flag(t.output.only_associated, "only_associated")},
                     {"only_high", flag(t.output.only_high, "only_high")},
                     {"score", [&](const YAML::Node& s) {  // every class at once
                        const ReportScore v = parse_score(ctx, s);
                        for (auto& c : t.classes) c.score = v;
                      }}});
        }},
       {"ablation",
        [&](const YAML::Node& n) {
          apply_map(ctx, n, "ablation",
                    {{"reidentification", flag(t.ablation.reidentification, "reidentification")},
                     {"local_stage", flag(t.ablation.local_stage, "local_stage")},
                     {"force_cv", flag(t.ablation.force_cv, "force_cv")},
                     {"size_affinity", flag(t.ablation.size_affinity, "size_affinity")}});
        }},
       {"classes", [&](const YAML::Node& n) {
          if (!n.IsMap()) ctx.fail(n, "'classes' must be a mapping");
          if (n["all"])
            for (auto& c : t.classes) apply_class(ctx, n["all"], c, "classes.all");
          for (const auto& kv : n) {
            const std::string key = kv.first.as<std::string>();
            if (key == "all") continue;
            const Category cat = category_from_string(key);
            if (cat == Category::Unknown) ctx.fail(kv.first, "unknown class '" + key + "' (all, Car, Pedestrian, Cyclist)");
            apply_class(ctx, kv.second, t.of(cat), "classes." + key);
          }
        }}});
}

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ParseError(name, static_cast<std::size_t>(e.mark.line + 1), e.msg);
  }
}

}  // namespace

TrackerConfig apply_tracker_config_yaml(const TrackerConfig& base, const std::string& yaml_text,
                                        const std::string& name) {
  const Ctx ctx{name};
  const YAML::Node root = parse_yaml(yaml_text, name);
  TrackerConfig t = base;
  if (root && root.IsMap() && root["preset"]) {
    const auto p = ctx.as<std::string>(root["preset"], "preset");
    try {
      t = preset(p);
    } catch (const std::invalid_argument& e) {
      ctx.fail(root["preset"], e.what());
    }
  }
  apply_root(ctx, root, t);
  try {
    validate(t);
  } catch (const std::invalid_argument& e) {
    throw ParseError(name, 0, e.what());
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
  e << YAML::Key << "solver" << YAML::Value << (t.solver == LapSolverKind::Greedy ? "greedy" : "hungarian");
  e << YAML::Key << "termination" << YAML::Value << (t.termination == TerminationCost::SeedCode ? "seed" : "paper");
  e << YAML::Key << "history_length" << YAML::Value << t.history_length;
  e << YAML::Key << "max_dt" << YAML::Value << t.max_dt;
  e << YAML::Key << "predict_dt" << YAML::Value << t.predict_dt;
  e << YAML::Key << "report_prediction" << YAML::Value << b(t.report_prediction);
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "skip_newborn" << YAML::Value << b(t.output.skip_newborn);
  e << YAML::Key << "only_associated" << YAML::Value << b(t.output.only_associated);
  e << YAML::Key << "only_high" << YAML::Value << b(t.output.only_high);
  e << YAML::Key << "image_box" << YAML::Value
    << (t.output.image_box == ImageBoxSource::Projection ? "projection" : "detection");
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
    e << YAML::Key << "motion" << YAML::Value << motion_name(c.motion);
    e << YAML::Key << "size_form" << YAML::Value << (c.size_form == SizeAffinityForm::Sum ? "sum" : "product");
    e << YAML::Key << "size_update" << YAML::Value
      << (c.size_update == SizeUpdate::Recursive ? "recursive" : "window_mean");
    e << YAML::Key << "tracklet_affinity" << YAML::Value
      << (c.tracklet_affinity == TrackletAffinity::MeanVelocity ? "mean_velocity" : "filter");
    e << YAML::Key << "beta" << YAML::Value << c.beta;
    e << YAML::Key << "tau_c" << YAML::Value << c.tau_c;
    e << YAML::Key << "gate_log_affinity" << YAML::Value << c.gate_log_affinity;
    e << YAML::Key << "size_window" << YAML::Value << c.size_window;
    e << YAML::Key << "termination_constant" << YAML::Value << c.termination_constant;
    e << YAML::Key << "birth_confidence_factor" << YAML::Value << c.birth_confidence_factor;
    e << YAML::Key << "min_report_confidence" << YAML::Value << c.min_report_confidence;
    e << YAML::Key << "max_missed_seconds" << YAML::Value << c.max_missed_seconds;
    e << YAML::Key << "score" << YAML::Value << score_name(c.score);
    e << YAML::Key << "process" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "accel" << YAML::Value << c.process.accel << YAML::Key << "yaw_accel" << YAML::Value
      << c.process.yaw_accel << YAML::Key << "vertical_accel" << YAML::Value << c.process.vertical_accel
      << YAML::Key << "position" << YAML::Value << c.process.position << YAML::Key << "yaw" << YAML::Value
      << c.process.yaw << YAML::Key << "sensor_frame_position" << YAML::Value << c.process.sensor_frame_position
      << YAML::EndMap;
    e << YAML::Key << "measurement" << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "xy" << YAML::Value << c.measurement.xy << YAML::Key << "z" << YAML::Value
      << c.measurement.z << YAML::Key << "yaw" << YAML::Value << c.measurement.yaw << YAML::EndMap;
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
