#include "mot3d/io/detect_yaml.hpp"

#include "mot3d/field_error.hpp"

#include "mot3d/io/input_file.hpp"
#include "mot3d/io/limits.hpp"
#include "mot3d/io/yaml_reader.hpp"

#include <array>
#include <vector>

namespace mot3d::io {

namespace {

using Field = YamlReader::Field;

struct Fields {
  const YamlReader& r;
  Field num(double& f) const {
    return [this, &f](const YAML::Node& n, const std::string& key) { f = r.number(n, key); };
  }
  Field integer(int& f) const {
    return [this, &f](const YAML::Node& n, const std::string& key) { f = r.integer(n, key, 0, 100000000); };
  }
  Field flag(bool& f) const {
    return [this, &f](const YAML::Node& n, const std::string& key) { f = r.boolean(n, key); };
  }
  template <std::size_t N>
  Field numbers(std::array<double, N>& f) const {
    return [this, &f](const YAML::Node& n, const std::string& key) {
      const auto v = r.numbers(n, key, N);
      for (std::size_t i = 0; i < N; ++i) f[i] = v[i];
    };
  }
  Field list(std::vector<double>& f) const {
    return [this, &f](const YAML::Node& n, const std::string& key) {
      if (!n.IsSequence()) r.fail(n, key, "must be a list of numbers");
      f.clear();
      for (const auto& v : n) f.push_back(r.number(v, key));
    };
  }
};

void apply_class(const Fields& F, const YAML::Node& n, detect::ClassShape& c, const std::string& where) {
  F.r.section(n, where,
                         {{"length_m", F.numbers(c.length_m)},
                          {"width_m", F.numbers(c.width_m)},
                          {"height_m", F.numbers(c.height_m)},
                          {"prior_lwh_m", F.numbers(c.prior_lwh_m)},
                          {"full_score_points", F.num(c.full_score_points)}});
}

void apply_detector(const Fields& F, const YAML::Node& root, detect::DetectorConfig& d) {
  const YamlReader& r = F.r;
  auto& g = d.ground;
  auto& c = d.cluster;
  auto& k = d.classify;
  r.section(root, "detector",
      {{"preset", [](const YAML::Node&, const std::string&) {}},  // applied first, by the caller
       {"crop",
        [&](const YAML::Node& n, const std::string&) {
          r.section(n, "detector.crop",
                                 {{"min_range_m", F.num(d.crop.min_range_m)},
                                  {"max_range_m", F.num(d.crop.max_range_m)},
                                  {"min_z_m", F.num(d.crop.min_z_m)},
                                  {"max_z_m", F.num(d.crop.max_z_m)}});
        }},
       {"voxel_leaf_m", F.num(d.voxel_leaf_m)},
       {"ground",
        [&](const YAML::Node& n, const std::string&) {
          r.section(n, "detector.ground",
              {{"method",
                [&](const YAML::Node& v, const std::string& key) {
                  const auto s = r.text(v, key);
                  if (s == "ransac_bands") g.method = detect::GroundMethod::RansacBands;
                  else if (s == "morphological") g.method = detect::GroundMethod::Morphological;
                  else r.fail(v, key, "ground.method must be ransac_bands or morphological");
                }},
               {"sensor_height_m", F.num(g.sensor_height_m)},
               {"sectors", F.integer(g.sectors)},
               {"band_edges_m", F.list(g.band_edges_m)},
               {"distance_threshold_m", F.num(g.distance_threshold_m)},
               {"max_slope_deg", F.num(g.max_slope_deg)},
               {"max_step_m", F.num(g.max_step_m)},
               {"seed_margin_m", F.num(g.seed_margin_m)},
               {"min_cell_points", F.integer(g.min_cell_points)},
               {"ransac_iterations", F.integer(g.ransac_iterations)},
               {"pmf_cell_m", F.num(g.pmf_cell_m)},
               {"pmf_max_window_m", F.num(g.pmf_max_window_m)},
               {"pmf_slope", F.num(g.pmf_slope)},
               {"pmf_initial_distance_m", F.num(g.pmf_initial_distance_m)},
               {"pmf_max_distance_m", F.num(g.pmf_max_distance_m)}});
        }},
       {"cluster",
        [&](const YAML::Node& n, const std::string&) {
          r.section(n, "detector.cluster",
                                 {{"method",
                                   [&](const YAML::Node& v, const std::string& key) {
                                     const auto s = r.text(v, key);
                                     if (s == "euclidean") c.method = detect::ClusterMethod::Euclidean;
                                     else if (s == "conditional") c.method = detect::ClusterMethod::Conditional;
                                     else r.fail(v, key, "cluster.method must be euclidean or conditional");
                                   }},
                                  {"tolerance_m", F.num(c.tolerance_m)},
                                  {"min_tolerance_m", F.num(c.min_tolerance_m)},
                                  {"tolerance_per_m", F.num(c.tolerance_per_m)},
                                  {"max_tolerance_m", F.num(c.max_tolerance_m)},
                                  {"min_points", F.integer(c.min_points)},
                                  {"min_fragment_points", F.integer(c.min_fragment_points)},
                                  {"max_points", F.integer(c.max_points)},
                                  {"merge_gap_m", F.num(c.merge_gap_m)},
                                  {"merge_min_extent_m", F.num(c.merge_min_extent_m)},
                                  {"fragment_gap_m", F.num(c.fragment_gap_m)},
                                  {"fragment_radial_deg", F.num(c.fragment_radial_deg)},
                                  {"fragment_stacked_gap_m", F.num(c.fragment_stacked_gap_m)},
                                  {"wheel_max_width_m", F.num(c.wheel_max_width_m)},
                                  {"threads", F.integer(c.threads)}});
        }},
       {"classify", [&](const YAML::Node& n, const std::string&) {
          r.section(n, "detector.classify",
              {{"min_score", F.num(k.min_score)},
               {"max_footprint_m", F.num(k.max_footprint_m)},
               {"top_cut_margin_m", F.num(k.top_cut_margin_m)},
               {"fov_top_deg", F.num(k.fov_top_deg)},
               {"beam_step_deg", F.num(k.beam_step_deg)},
               {"car_length_along_sight", F.flag(k.car_length_along_sight)},
               {"car_length_by_profile_m", F.num(k.car_length_by_profile_m)},
               {"car_overlap_min_points", F.integer(k.car_overlap_min_points)},
               {"car_overlap_shrink_m", F.num(k.car_overlap_shrink_m)},
               {"car_min_top_step_m", F.num(k.car_min_top_step_m)},
               {"car_narrow_along_sight_deg", F.num(k.car_narrow_along_sight_deg)},
               {"car_ambiguous_score_factor", F.num(k.car_ambiguous_score_factor)},
               {"cyclist_min_depth_step_m", F.num(k.cyclist_min_depth_step_m)},
               {"cyclist_min_top_step_m", F.num(k.cyclist_min_top_step_m)},
               {"Car", [&](const YAML::Node& v, const std::string&) { apply_class(F, v, k.car, "detector.classify.Car"); }},
               {"Pedestrian", [&](const YAML::Node& v, const std::string&) { apply_class(F, v, k.pedestrian, "detector.classify.Pedestrian"); }},
               {"Cyclist", [&](const YAML::Node& v, const std::string&) { apply_class(F, v, k.cyclist, "detector.classify.Cyclist"); }}});
        }}});
}

void apply_odometry(const Fields& F, const YAML::Node& n, detect::OdometryConfig& o) {
  const YamlReader& r = F.r;
  r.section(n, "odometry",
                         {{"method",
                           [&](const YAML::Node& v, const std::string& key) {
                             const auto s = r.text(v, key);
                             if (s == "ndt") o.method = detect::OdometryMethod::Ndt;
                             else if (s == "gicp") o.method = detect::OdometryMethod::Gicp;
                             else r.fail(v, key, "odometry.method must be ndt or gicp");
                           }},
                          {"min_range_m", F.num(o.min_range_m)},
                          {"max_range_m", F.num(o.max_range_m)},
                          {"ndt_voxel_leaf_m", F.num(o.ndt_voxel_leaf_m)},
                          {"gicp_voxel_leaf_m", F.num(o.gicp_voxel_leaf_m)},
                          {"gicp_ground_margin_m", F.num(o.gicp_ground_margin_m)},
                          {"gicp_ground_voxel_leaf_m", F.num(o.gicp_ground_voxel_leaf_m)},
                          {"object_margin_m", F.num(o.object_margin_m)},
                          {"ndt_resolution_m", F.num(o.ndt_resolution_m)},
                          {"ndt_step_m", F.num(o.ndt_step_m)},
                          {"gicp_max_correspondence_m", F.num(o.gicp_max_correspondence_m)},
                          {"max_iterations", F.integer(o.max_iterations)},
                          {"epsilon_m", F.num(o.epsilon_m)},
                          {"constant_velocity_guess", F.flag(o.constant_velocity_guess)},
                          {"keyframe_distance_m", F.num(o.keyframe_distance_m)},
                          {"keyframe_angle_deg", F.num(o.keyframe_angle_deg)}});
}

}  // namespace

DetectFileConfig apply_detect_config_yaml(const DetectFileConfig& base, const std::string& text, const std::string& name) {
  const YamlReader r(text, name);
  const Fields F{r};
  const YAML::Node& root = r.root();
  DetectFileConfig out = base;
  if (!root || root.IsNull()) return out;
  r.section(root, "",
                         {{"detector",
                           [&](const YAML::Node& n, const std::string&) {
                             if (n.IsMap() && n["preset"]) {
                               try {
                                 out.detector = detect::detector_preset(r.text(n["preset"], "detector.preset"));
                               } catch (const std::invalid_argument& e) {
                                 r.fail(n["preset"], "detector.preset", e.what());
                               }
                             }
                             apply_detector(F, n, out.detector);
                           }},
                          {"odometry", [&](const YAML::Node& n, const std::string&) { apply_odometry(F, n, out.odometry); }}});
  try {
    detect::validate(out.detector);
    detect::validate(out.odometry);
  } catch (const FieldError& e) {
    r.fail_field({e.field()}, e.what());
  }
  return out;
}

DetectFileConfig load_detect_config(const std::string& path, const DetectFileConfig& base) {
  return apply_detect_config_yaml(base, read_input_file(path, limits::kMaxTextFileBytes), path);
}

}  // namespace mot3d::io
