// The detector's YAML section: presets written out, errors with file and line.
#include "mot3d/io/detect_yaml.hpp"
#include "mot3d/io/errors.hpp"

#include <gtest/gtest.h>

#include <array>

namespace mot3d::io {
namespace {

std::string example(const std::string& name) { return std::string(MOT3D_SOURCE_DIR) + "/examples/config/" + name; }

void expect_same(const detect::DetectorConfig& a, const detect::DetectorConfig& b) {
  EXPECT_EQ(a.preset, b.preset);
  EXPECT_EQ(a.crop.max_range_m, b.crop.max_range_m);
  EXPECT_EQ(a.voxel_leaf_m, b.voxel_leaf_m);
  EXPECT_EQ(a.ground.band_edges_m, b.ground.band_edges_m);
  EXPECT_EQ(a.ground.method, b.ground.method);
  EXPECT_EQ(a.ground.min_cell_points, b.ground.min_cell_points);
  EXPECT_EQ(a.cluster.method, b.cluster.method);
  EXPECT_EQ(a.cluster.min_tolerance_m, b.cluster.min_tolerance_m);
  EXPECT_EQ(a.cluster.tolerance_per_m, b.cluster.tolerance_per_m);
  EXPECT_EQ(a.cluster.max_tolerance_m, b.cluster.max_tolerance_m);
  EXPECT_EQ(a.cluster.min_points, b.cluster.min_points);
  EXPECT_EQ(a.cluster.min_fragment_points, b.cluster.min_fragment_points);
  EXPECT_EQ(a.cluster.merge_gap_m, b.cluster.merge_gap_m);
  EXPECT_EQ(a.cluster.merge_min_extent_m, b.cluster.merge_min_extent_m);
  EXPECT_EQ(a.cluster.threads, b.cluster.threads);
  EXPECT_EQ(a.cluster.fragment_gap_m, b.cluster.fragment_gap_m);
  EXPECT_EQ(a.cluster.fragment_radial_deg, b.cluster.fragment_radial_deg);
  EXPECT_EQ(a.cluster.fragment_stacked_gap_m, b.cluster.fragment_stacked_gap_m);
  EXPECT_EQ(a.cluster.wheel_max_width_m, b.cluster.wheel_max_width_m);
  EXPECT_EQ(a.classify.top_cut_margin_m, b.classify.top_cut_margin_m);
  EXPECT_EQ(a.classify.fov_top_deg, b.classify.fov_top_deg);
  EXPECT_EQ(a.classify.beam_step_deg, b.classify.beam_step_deg);
  EXPECT_EQ(a.classify.car_length_along_sight, b.classify.car_length_along_sight);
  EXPECT_EQ(a.classify.car_length_by_profile_m, b.classify.car_length_by_profile_m);
  EXPECT_EQ(a.classify.car_min_top_step_m, b.classify.car_min_top_step_m);
  EXPECT_EQ(a.classify.car_narrow_along_sight_deg, b.classify.car_narrow_along_sight_deg);
  EXPECT_EQ(a.classify.cyclist_min_depth_step_m, b.classify.cyclist_min_depth_step_m);
  EXPECT_EQ(a.classify.cyclist_min_top_step_m, b.classify.cyclist_min_top_step_m);
  EXPECT_EQ(a.classify.cyclist.length_m, b.classify.cyclist.length_m);
  EXPECT_EQ(a.classify.car_ambiguous_score_factor, b.classify.car_ambiguous_score_factor);
  EXPECT_EQ(a.classify.cyclist.width_m, b.classify.cyclist.width_m);
  EXPECT_EQ(a.classify.pedestrian.width_m, b.classify.pedestrian.width_m);
  EXPECT_EQ(a.classify.car.prior_lwh_m, b.classify.car.prior_lwh_m);
  EXPECT_EQ(a.classify.pedestrian.full_score_points, b.classify.pedestrian.full_score_points);
  EXPECT_EQ(a.classify.cyclist.height_m, b.classify.cyclist.height_m);
}

TEST(DetectYaml, ExampleFilesAreThePresets) {
  expect_same(load_detect_config(example("detect_hdl64.yaml")).detector, detect::detector_preset_64());
  expect_same(load_detect_config(example("detect_vlp32.yaml")).detector, detect::detector_preset_16_32());
  const detect::OdometryConfig o = load_detect_config(example("detect_hdl64.yaml")).odometry, d;
  EXPECT_EQ(o.method, detect::OdometryMethod::Gicp);
  EXPECT_EQ(o.ndt_resolution_m, d.ndt_resolution_m);
  EXPECT_EQ(o.keyframe_distance_m, d.keyframe_distance_m);
  EXPECT_EQ(o.keyframe_angle_deg, d.keyframe_angle_deg);
  EXPECT_EQ(o.ndt_voxel_leaf_m, d.ndt_voxel_leaf_m);
  EXPECT_EQ(o.gicp_voxel_leaf_m, d.gicp_voxel_leaf_m);
  EXPECT_EQ(o.gicp_ground_margin_m, d.gicp_ground_margin_m);
  EXPECT_EQ(o.gicp_ground_voxel_leaf_m, d.gicp_ground_voxel_leaf_m);
  EXPECT_EQ(o.object_margin_m, d.object_margin_m);
}

TEST(DetectYaml, OverridesOnTopOfAPreset) {
  const auto c = apply_detect_config_yaml({}, "detector:\n  preset: vlp32\n  cluster: {method: euclidean}\n"
                                              "odometry: {method: ndt, ndt_voxel_leaf_m: 0.4, keyframe_distance_m: 0}\n", "t.yaml");
  EXPECT_EQ(c.detector.cluster.method, detect::ClusterMethod::Euclidean);
  EXPECT_EQ(c.detector.cluster.min_tolerance_m, 0.2);  // from the preset
  EXPECT_EQ(apply_detect_config_yaml({}, "odometry: {object_margin_m: -1}\n", "t.yaml").odometry.object_margin_m, -1);
  EXPECT_EQ(c.odometry.method, detect::OdometryMethod::Ndt);
  EXPECT_EQ(c.odometry.ndt_voxel_leaf_m, 0.4);
  EXPECT_EQ(c.odometry.keyframe_distance_m, 0.0);
  EXPECT_EQ(c.odometry.keyframe_angle_deg, 10.0);  // from the defaults
}

void expect_error(const std::string& yaml, const std::string& what) {
  try {
    apply_detect_config_yaml({}, yaml, "bad.yaml");
    ADD_FAILURE() << "no error for: " << yaml;
  } catch (const ParseError& e) {
    EXPECT_EQ(std::string(e.what()), what);
  }
}

TEST(DetectPresets, Vlp32KeepsTheSceneRulesOffAndHdl64On) {
  // The stages chosen on 64-beam scenes: on in hdl64, off in vlp32, and one function turns
  // them all off (the stage benchmark's "before" row).
  const detect::DetectorConfig vlp = detect::detector_preset_16_32();
  detect::DetectorConfig off = vlp;
  detect::without_scene_rules(off);
  expect_same(vlp, off);
  const detect::DetectorConfig hdl = detect::detector_preset_64();
  EXPECT_GT(hdl.cluster.fragment_gap_m, 0);
  EXPECT_GT(hdl.cluster.wheel_max_width_m, 0);
  EXPECT_LT(hdl.cluster.min_fragment_points, hdl.cluster.min_points);
  EXPECT_GT(hdl.classify.car_length_by_profile_m, 0);
  EXPECT_GT(hdl.classify.cyclist_min_top_step_m, 0);
  detect::DetectorConfig hdl_off = hdl;
  detect::without_scene_rules(hdl_off);
  EXPECT_EQ(hdl_off.cluster.fragment_gap_m, 0);
  EXPECT_EQ(hdl_off.cluster.wheel_max_width_m, 0);
  EXPECT_EQ(hdl_off.cluster.min_fragment_points, hdl_off.cluster.min_points);
  EXPECT_EQ(hdl_off.classify.car_length_by_profile_m, 0);
  EXPECT_EQ(hdl_off.classify.cyclist_min_top_step_m, 0);
  EXPECT_EQ(hdl_off.classify.cyclist.length_m, (std::array<double, 2>{1.2, 2.2}));
}

TEST(DetectYaml, BadInputNamesFileAndLine) {
  expect_error("detector:\n  cluster:\n    tolerence_m: 0.3\n", "bad.yaml:3: unknown key 'detector.cluster.tolerence_m' (known: fragment_gap_m, fragment_radial_deg, fragment_stacked_gap_m, max_points, max_tolerance_m, "
               "merge_gap_m, merge_min_extent_m, method, min_fragment_points, min_points, min_tolerance_m, threads, tolerance_m, tolerance_per_m, wheel_max_width_m)");
  expect_error("detector:\n  cluster: {threads: 1000}\n",
               "bad.yaml:2: key 'detector.cluster.threads': detector.cluster.threads must be in [0, 256]");
  expect_error("detector:\n  ground: {method: flat}\n", "bad.yaml:2: key 'detector.ground.method': ground.method must be ransac_bands or morphological");
  expect_error("detector:\n  voxel_leaf_m: abc\n", "bad.yaml:2: key 'detector.voxel_leaf_m': expected a number, not 'abc'");
  expect_error("detector:\n  preset: hdl128\n", "bad.yaml:2: key 'detector.preset': unknown detector preset 'hdl128' (hdl64 or vlp32)");
  // Rules checked after reading point at the line that set the field, not at line 0.
  expect_error("detector:\n  ground: {band_edges_m: [0, 10, 5]}\n",
               "bad.yaml:2: key 'detector.ground.band_edges_m': detector.ground.band_edges_m must increase");
  expect_error("detector:\n  crop:\n    min_range_m: 1\n    max_range_m: 0.5\n",
               "bad.yaml:4: key 'detector.crop.max_range_m': detector.crop: need 0 <= min_range_m < max_range_m");
  expect_error("odometry:\n  gicp_voxel_leaf_m: 0.5\n  ndt_step_m: 0\n",
               "bad.yaml:3: key 'odometry.ndt_step_m': odometry.ndt_step_m must be > 0");
  expect_error("odometry: {gicp_ground_margin_m: -40}\n",
               "bad.yaml:1: key 'odometry.gicp_ground_margin_m': odometry.gicp_ground_margin_m must be in (-10, 10) m");
  expect_error("odometry: {gicp_ground_voxel_leaf_m: -1}\n",
               "bad.yaml:1: key 'odometry.gicp_ground_voxel_leaf_m': odometry.gicp_ground_voxel_leaf_m must be >= 0 (0: the ground left out)");
  expect_error("odometry: {object_margin_m: 9}\n",
               "bad.yaml:1: key 'odometry.object_margin_m': odometry.object_margin_m must be in [-1, 5] m (negative: objects' points kept)");
  expect_error("odometry: {object_margin_m: .nan}\n",
               "bad.yaml:1: key 'odometry.object_margin_m': expected a number, not '.nan'");
  expect_error("odometry: {keyframe_angle_deg: 200}\n",
               "bad.yaml:1: key 'odometry.keyframe_angle_deg': odometry.keyframe_angle_deg must be in [0, 180] degrees");
  expect_error("tracker: {}\n", "bad.yaml:1: unknown key 'tracker' (known: detector, odometry)");
  expect_error("odometry: {method: icp}\n", "bad.yaml:1: key 'odometry.method': odometry.method must be ndt or gicp");
}

}  // namespace
}  // namespace mot3d::io
