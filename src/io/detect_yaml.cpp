#include "mot3d/io/detect_yaml.hpp"

#include "text_fields.hpp"
#include "yaml_fields.hpp"

namespace mot3d::io {

namespace {

using detail::YamlCtx;
using detail::YamlSetter;

struct Fields {
  const YamlCtx& ctx;
  YamlSetter num(double& f, const std::string& key) const {
    return [this, &f, key](const YAML::Node& n) { f = ctx.number(n, key); };
  }
  YamlSetter integer(int& f, const std::string& key) const {
    return [this, &f, key](const YAML::Node& n) { f = ctx.as<int>(n, key); };
  }
  YamlSetter flag(bool& f, const std::string& key) const {
    return [this, &f, key](const YAML::Node& n) { f = ctx.as<bool>(n, key); };
  }
  template <std::size_t N>
  YamlSetter numbers(std::array<double, N>& f, const std::string& key) const {
    return [this, &f, key](const YAML::Node& n) {
      if (!n.IsSequence() || n.size() != N) ctx.fail(n, "'" + key + "' must be a list of " + std::to_string(N) + " numbers");
      for (std::size_t i = 0; i < N; ++i) f[i] = ctx.number(n[i], key);
    };
  }
  YamlSetter list(std::vector<double>& f, const std::string& key) const {
    return [this, &f, key](const YAML::Node& n) {
      if (!n.IsSequence()) ctx.fail(n, "'" + key + "' must be a list of numbers");
      f.clear();
      for (const auto& v : n) f.push_back(ctx.number(v, key));
    };
  }
};

void apply_class(const Fields& F, const YAML::Node& n, detect::ClassShape& c, const std::string& where) {
  detail::apply_yaml_map(F.ctx, n, where,
                         {{"length_m", F.numbers(c.length_m, "length_m")},
                          {"width_m", F.numbers(c.width_m, "width_m")},
                          {"height_m", F.numbers(c.height_m, "height_m")},
                          {"prior_lwh_m", F.numbers(c.prior_lwh_m, "prior_lwh_m")},
                          {"full_score_points", F.num(c.full_score_points, "full_score_points")}});
}

void apply_detector(const Fields& F, const YAML::Node& root, detect::DetectorConfig& d) {
  const YamlCtx& ctx = F.ctx;
  auto& g = d.ground;
  auto& c = d.cluster;
  auto& k = d.classify;
  detail::apply_yaml_map(
      ctx, root, "detector",
      {{"preset", [](const YAML::Node&) {}},  // applied first, by the caller
       {"crop",
        [&](const YAML::Node& n) {
          detail::apply_yaml_map(ctx, n, "detector.crop",
                                 {{"min_range_m", F.num(d.crop.min_range_m, "min_range_m")},
                                  {"max_range_m", F.num(d.crop.max_range_m, "max_range_m")},
                                  {"min_z_m", F.num(d.crop.min_z_m, "min_z_m")},
                                  {"max_z_m", F.num(d.crop.max_z_m, "max_z_m")}});
        }},
       {"voxel_leaf_m", F.num(d.voxel_leaf_m, "voxel_leaf_m")},
       {"ground",
        [&](const YAML::Node& n) {
          detail::apply_yaml_map(
              ctx, n, "detector.ground",
              {{"method",
                [&](const YAML::Node& v) {
                  const auto s = ctx.as<std::string>(v, "method");
                  if (s == "ransac_bands") g.method = detect::GroundMethod::RansacBands;
                  else if (s == "morphological") g.method = detect::GroundMethod::Morphological;
                  else ctx.fail(v, "ground.method must be ransac_bands or morphological");
                }},
               {"sensor_height_m", F.num(g.sensor_height_m, "sensor_height_m")},
               {"sectors", F.integer(g.sectors, "sectors")},
               {"band_edges_m", F.list(g.band_edges_m, "band_edges_m")},
               {"distance_threshold_m", F.num(g.distance_threshold_m, "distance_threshold_m")},
               {"max_slope_deg", F.num(g.max_slope_deg, "max_slope_deg")},
               {"max_step_m", F.num(g.max_step_m, "max_step_m")},
               {"seed_margin_m", F.num(g.seed_margin_m, "seed_margin_m")},
               {"min_cell_points", F.integer(g.min_cell_points, "min_cell_points")},
               {"ransac_iterations", F.integer(g.ransac_iterations, "ransac_iterations")},
               {"pmf_cell_m", F.num(g.pmf_cell_m, "pmf_cell_m")},
               {"pmf_max_window_m", F.num(g.pmf_max_window_m, "pmf_max_window_m")},
               {"pmf_slope", F.num(g.pmf_slope, "pmf_slope")},
               {"pmf_initial_distance_m", F.num(g.pmf_initial_distance_m, "pmf_initial_distance_m")},
               {"pmf_max_distance_m", F.num(g.pmf_max_distance_m, "pmf_max_distance_m")}});
        }},
       {"cluster",
        [&](const YAML::Node& n) {
          detail::apply_yaml_map(ctx, n, "detector.cluster",
                                 {{"method",
                                   [&](const YAML::Node& v) {
                                     const auto s = ctx.as<std::string>(v, "method");
                                     if (s == "euclidean") c.method = detect::ClusterMethod::Euclidean;
                                     else if (s == "conditional") c.method = detect::ClusterMethod::Conditional;
                                     else ctx.fail(v, "cluster.method must be euclidean or conditional");
                                   }},
                                  {"tolerance_m", F.num(c.tolerance_m, "tolerance_m")},
                                  {"min_tolerance_m", F.num(c.min_tolerance_m, "min_tolerance_m")},
                                  {"tolerance_per_m", F.num(c.tolerance_per_m, "tolerance_per_m")},
                                  {"max_tolerance_m", F.num(c.max_tolerance_m, "max_tolerance_m")},
                                  {"min_points", F.integer(c.min_points, "min_points")},
                                  {"max_points", F.integer(c.max_points, "max_points")}});
        }},
       {"classify", [&](const YAML::Node& n) {
          detail::apply_yaml_map(
              ctx, n, "detector.classify",
              {{"min_score", F.num(k.min_score, "min_score")},
               {"max_footprint_m", F.num(k.max_footprint_m, "max_footprint_m")},
               {"Car", [&](const YAML::Node& v) { apply_class(F, v, k.car, "detector.classify.Car"); }},
               {"Pedestrian", [&](const YAML::Node& v) { apply_class(F, v, k.pedestrian, "detector.classify.Pedestrian"); }},
               {"Cyclist", [&](const YAML::Node& v) { apply_class(F, v, k.cyclist, "detector.classify.Cyclist"); }}});
        }}});
}

void apply_odometry(const Fields& F, const YAML::Node& n, detect::OdometryConfig& o) {
  const YamlCtx& ctx = F.ctx;
  detail::apply_yaml_map(ctx, n, "odometry",
                         {{"method",
                           [&](const YAML::Node& v) {
                             const auto s = ctx.as<std::string>(v, "method");
                             if (s == "ndt") o.method = detect::OdometryMethod::Ndt;
                             else if (s == "gicp") o.method = detect::OdometryMethod::Gicp;
                             else ctx.fail(v, "odometry.method must be ndt or gicp");
                           }},
                          {"voxel_leaf_m", F.num(o.voxel_leaf_m, "voxel_leaf_m")},
                          {"min_range_m", F.num(o.min_range_m, "min_range_m")},
                          {"max_range_m", F.num(o.max_range_m, "max_range_m")},
                          {"ndt_resolution_m", F.num(o.ndt_resolution_m, "ndt_resolution_m")},
                          {"ndt_step_m", F.num(o.ndt_step_m, "ndt_step_m")},
                          {"gicp_max_correspondence_m", F.num(o.gicp_max_correspondence_m, "gicp_max_correspondence_m")},
                          {"max_iterations", F.integer(o.max_iterations, "max_iterations")},
                          {"epsilon_m", F.num(o.epsilon_m, "epsilon_m")},
                          {"constant_velocity_guess", F.flag(o.constant_velocity_guess, "constant_velocity_guess")}});
}

}  // namespace

DetectFileConfig apply_detect_config_yaml(const DetectFileConfig& base, const std::string& text, const std::string& name) {
  const YamlCtx ctx{name};
  const Fields F{ctx};
  const YAML::Node root = detail::parse_yaml_text(text, name);
  DetectFileConfig out = base;
  if (!root || root.IsNull()) return out;
  detail::apply_yaml_map(ctx, root, "",
                         {{"detector",
                           [&](const YAML::Node& n) {
                             if (n.IsMap() && n["preset"]) {
                               try {
                                 out.detector = detect::detector_preset(ctx.as<std::string>(n["preset"], "preset"));
                               } catch (const std::invalid_argument& e) {
                                 ctx.fail(n["preset"], e.what());
                               }
                             }
                             apply_detector(F, n, out.detector);
                           }},
                          {"odometry", [&](const YAML::Node& n) { apply_odometry(F, n, out.odometry); }}});
  try {
    detect::validate(out.detector);
    detect::validate(out.odometry);
  } catch (const std::invalid_argument& e) {
    throw ParseError(name, 0, e.what());
  }
  return out;
}

DetectFileConfig load_detect_config(const std::string& path, const DetectFileConfig& base) {
  return apply_detect_config_yaml(base, detail::read_text_file(path), path);
}

}  // namespace mot3d::io
