#include "mot3d/detect_config.hpp"

#include "mot3d/field_error.hpp"
#include "mot3d/strings.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace mot3d::detect {

DetectorConfig detector_preset_64() { return DetectorConfig{}; }

DetectorConfig detector_preset_16_32() {
  DetectorConfig c;
  c.preset = "vlp32";
  c.voxel_leaf_m = 0.1;
  c.ground.band_edges_m = {0, 6, 12, 20, 30, 45, 60};
  c.ground.min_cell_points = 10;
  c.cluster.min_tolerance_m = 0.2;
  c.cluster.tolerance_per_m = 0.03;
  c.cluster.max_tolerance_m = 1.0;
  c.cluster.tolerance_m = 0.7;
  c.cluster.min_points = 4;
  c.classify.car.full_score_points = 50;
  c.classify.pedestrian.full_score_points = 12;
  c.classify.cyclist.full_score_points = 15;
  c.classify.fov_top_deg = 15.0;  // VLP-16/32 (HDL-32: +10.7; the crop's max_z_m bounds it anyway)
  c.classify.beam_step_deg = 2.0;  // VLP-16 (HDL-32: 1.33; VLP-32: 0.33 to 1)
  // Measured on 64-beam scenes only (bench/RESULTS.md): off here until measured on 16/32 beams.
  without_scene_rules(c);
  c.classify.car_ambiguous_score_factor = 1;
  return c;
}

void without_scene_rules(DetectorConfig& c) {
  c.cluster.fragment_gap_m = 0;
  c.cluster.fragment_stacked_gap_m = 0;
  c.cluster.wheel_max_width_m = 0;
  c.cluster.min_fragment_points = c.cluster.min_points;
  c.classify.top_cut_margin_m = 0;
  c.classify.car_length_along_sight = false;
  c.classify.car_length_by_profile_m = 0;
  c.classify.car_overlap_min_points = 0;
  c.classify.car_min_top_step_m = 0;
  c.classify.car_narrow_along_sight_deg = 0;
  c.classify.cyclist_min_depth_step_m = 0;
  c.classify.cyclist_min_top_step_m = 0;
  c.classify.cyclist.length_m = {1.2, 2.2};
  c.classify.cyclist.width_m = {0.2, 1.0};
  c.classify.pedestrian.width_m = {0.1, 0.9};
}

DetectorConfig detector_preset(const std::string& name) {
  if (name == "hdl64" || name == "64") return detector_preset_64();
  if (name == "vlp32" || name == "vlp16" || name == "16" || name == "32") return detector_preset_16_32();
  throw std::invalid_argument("unknown detector preset " + quoted_value(name) + " (hdl64 or vlp32)");
}

void validate(const DetectorConfig& c) {
  auto need = [](bool ok, const std::string& field, const char* what) {
    if (!ok) throw FieldError("detector." + field, std::string("detector.") + what);
  };
  need(c.crop.min_range_m >= 0 && c.crop.max_range_m > c.crop.min_range_m, "crop.max_range_m",
       "crop: need 0 <= min_range_m < max_range_m");
  need(c.crop.max_z_m > c.crop.min_z_m, "crop.max_z_m", "crop: need min_z_m < max_z_m");
  need(c.voxel_leaf_m >= 0 && c.voxel_leaf_m <= 2, "voxel_leaf_m", "voxel_leaf_m must be in [0, 2] m");
  need(c.ground.sensor_height_m >= 0 && c.ground.sensor_height_m <= 10, "ground.sensor_height_m",
       "ground.sensor_height_m must be in [0, 10] m (0: measured in each frame)");
  need(c.ground.sectors >= 1 && c.ground.sectors <= 360, "ground.sectors", "ground.sectors must be in [1, 360]");
  need(c.ground.band_edges_m.size() >= 2, "ground.band_edges_m", "ground.band_edges_m needs at least two edges");
  for (std::size_t i = 1; i < c.ground.band_edges_m.size(); ++i)
    need(c.ground.band_edges_m[i] > c.ground.band_edges_m[i - 1], "ground.band_edges_m", "ground.band_edges_m must increase");
  need(c.ground.distance_threshold_m > 0, "ground.distance_threshold_m", "ground.distance_threshold_m must be > 0");
  need(c.ground.max_slope_deg > 0 && c.ground.max_slope_deg < 60, "ground.max_slope_deg",
       "ground.max_slope_deg must be in (0, 60)");
  need(c.ground.ransac_iterations >= 1, "ground.ransac_iterations", "ground.ransac_iterations must be >= 1");
  need(c.ground.min_cell_points >= 3, "ground.min_cell_points", "ground.min_cell_points must be >= 3");
  need(c.ground.pmf_cell_m > 0 && c.ground.pmf_max_window_m >= c.ground.pmf_cell_m, "ground.pmf_cell_m",
       "ground: need 0 < pmf_cell_m <= pmf_max_window_m");
  need(c.cluster.tolerance_m > 0, "cluster.tolerance_m", "cluster.tolerance_m must be > 0");
  need(c.cluster.min_tolerance_m > 0 && c.cluster.max_tolerance_m >= c.cluster.min_tolerance_m, "cluster.min_tolerance_m",
       "cluster: need 0 < min_tolerance_m <= max_tolerance_m");
  need(c.cluster.tolerance_per_m >= 0, "cluster.tolerance_per_m", "cluster.tolerance_per_m must be >= 0");
  need(c.cluster.min_points >= 1 && c.cluster.max_points >= c.cluster.min_points, "cluster.min_points",
       "cluster: need 1 <= min_points <= max_points");
  need(c.cluster.min_fragment_points >= 1 && c.cluster.min_fragment_points <= c.cluster.max_points, "cluster.min_fragment_points",
       "cluster: need 1 <= min_fragment_points <= max_points");
  need(c.cluster.merge_gap_m >= 0 && c.cluster.merge_gap_m <= 1, "cluster.merge_gap_m", "cluster.merge_gap_m must be in [0, 1] m");
  need(c.cluster.merge_min_extent_m >= 0 && c.cluster.merge_min_extent_m <= 100, "cluster.merge_min_extent_m",
       "cluster.merge_min_extent_m must be in [0, 100] m");
  need(c.cluster.fragment_gap_m >= 0 && c.cluster.fragment_gap_m <= 2, "cluster.fragment_gap_m",
       "cluster.fragment_gap_m must be in [0, 2] m");
  need(c.cluster.fragment_stacked_gap_m >= 0 && c.cluster.fragment_stacked_gap_m <= 5, "cluster.fragment_stacked_gap_m",
       "cluster.fragment_stacked_gap_m must be in [0, 5] metres");
  need(c.cluster.wheel_max_width_m >= 0 && c.cluster.wheel_max_width_m <= 0.5, "cluster.wheel_max_width_m",
       "cluster.wheel_max_width_m must be in [0, 0.5] metres");
  need(c.cluster.fragment_radial_deg >= 0 && c.cluster.fragment_radial_deg <= 90, "cluster.fragment_radial_deg",
       "cluster.fragment_radial_deg must be in [0, 90] degrees");
  need(c.cluster.threads >= 0 && c.cluster.threads <= 256, "cluster.threads", "cluster.threads must be in [0, 256]");
  const std::pair<const char*, const ClassShape*> shapes[] = {
      {"Car", &c.classify.car}, {"Pedestrian", &c.classify.pedestrian}, {"Cyclist", &c.classify.cyclist}};
  for (const auto& [name, s] : shapes) {
    const std::string k = std::string("classify.") + name + ".";
    need(s->length_m[0] >= 0 && s->length_m[1] > s->length_m[0], k + "length_m", "classify: each [min, max] window must have min < max");
    need(s->width_m[1] > s->width_m[0], k + "width_m", "classify: each [min, max] window must have min < max");
    need(s->height_m[1] > s->height_m[0], k + "height_m", "classify: each [min, max] window must have min < max");
    need(s->prior_lwh_m[0] > 0 && s->prior_lwh_m[1] > 0 && s->prior_lwh_m[2] > 0, k + "prior_lwh_m",
         "classify: priors must be > 0");
    need(s->full_score_points > 0, k + "full_score_points", "classify: full_score_points must be > 0");
  }
  need(c.classify.min_score > 0 && c.classify.min_score <= 1, "classify.min_score", "classify.min_score must be in (0, 1]");
  need(c.classify.top_cut_margin_m >= 0 && c.classify.top_cut_margin_m <= 1, "classify.top_cut_margin_m",
       "classify.top_cut_margin_m must be in [0, 1] m");
  need(c.classify.car_min_top_step_m >= 0 && c.classify.car_min_top_step_m <= 2, "classify.car_min_top_step_m",
       "classify.car_min_top_step_m must be in [0, 2] m");
  need(c.classify.car_narrow_along_sight_deg >= 0 && c.classify.car_narrow_along_sight_deg <= 90,
       "classify.car_narrow_along_sight_deg", "classify.car_narrow_along_sight_deg must be in [0, 90] degrees");
  need(c.classify.car_ambiguous_score_factor > 0 && c.classify.car_ambiguous_score_factor <= 1,
       "classify.car_ambiguous_score_factor", "classify.car_ambiguous_score_factor must be in (0, 1]");
  need(c.classify.cyclist_min_depth_step_m >= 0 && c.classify.cyclist_min_depth_step_m <= 2, "classify.cyclist_min_depth_step_m",
       "classify.cyclist_min_depth_step_m must be in [0, 2] metres");
  need(c.classify.car_length_by_profile_m >= 0 && c.classify.car_length_by_profile_m <= 1, "classify.car_length_by_profile_m",
       "classify.car_length_by_profile_m must be in [0, 1] metres");
  need(c.classify.cyclist_min_top_step_m >= 0 && c.classify.cyclist_min_top_step_m <= 2, "classify.cyclist_min_top_step_m",
       "classify.cyclist_min_top_step_m must be in [0, 2] metres");
  need(c.classify.car_overlap_min_points >= 0 && c.classify.car_overlap_min_points <= 1000000, "classify.car_overlap_min_points",
       "classify.car_overlap_min_points must be in [0, 1000000] (0: off)");
  need(c.classify.car_overlap_shrink_m >= 0 && c.classify.car_overlap_shrink_m <= 1, "classify.car_overlap_shrink_m",
       "classify.car_overlap_shrink_m must be in [0, 1] metres");
  need(c.classify.beam_step_deg >= 0 && c.classify.beam_step_deg <= 10, "classify.beam_step_deg",
       "classify.beam_step_deg must be in [0, 10] degrees");
  need(c.classify.fov_top_deg > -30 && c.classify.fov_top_deg < 60, "classify.fov_top_deg",
       "classify.fov_top_deg must be in (-30, 60) degrees");
}

void validate(const OdometryConfig& c) {
  auto need = [](bool ok, const std::string& field, const char* what) {
    if (!ok) throw FieldError("odometry." + field, std::string("odometry.") + what);
  };
  need(c.ndt_voxel_leaf_m > 0, "ndt_voxel_leaf_m", "ndt_voxel_leaf_m must be > 0");
  need(c.gicp_voxel_leaf_m > 0, "gicp_voxel_leaf_m", "gicp_voxel_leaf_m must be > 0");
  need(c.max_range_m > c.min_range_m && c.min_range_m >= 0, "max_range_m", "need 0 <= min_range_m < max_range_m");
  need(std::isfinite(c.gicp_ground_margin_m) && c.gicp_ground_margin_m > -10 && c.gicp_ground_margin_m < 10,
       "gicp_ground_margin_m", "gicp_ground_margin_m must be in (-10, 10) m");
  need(c.gicp_ground_voxel_leaf_m >= 0, "gicp_ground_voxel_leaf_m",
       "gicp_ground_voxel_leaf_m must be >= 0 (0: the ground left out)");
  need(c.object_margin_m >= -1 && c.object_margin_m <= 5, "object_margin_m",
       "object_margin_m must be in [-1, 5] m (negative: objects' points kept)");
  need(c.ndt_resolution_m > 0, "ndt_resolution_m", "ndt_resolution_m must be > 0");
  need(c.ndt_step_m > 0, "ndt_step_m", "ndt_step_m must be > 0");
  need(c.gicp_max_correspondence_m > 0, "gicp_max_correspondence_m", "gicp_max_correspondence_m must be > 0");
  need(c.max_iterations >= 1, "max_iterations", "need max_iterations >= 1");
  need(c.epsilon_m > 0, "epsilon_m", "need epsilon_m > 0");
  need(c.keyframe_distance_m >= 0 && c.keyframe_distance_m <= 50, "keyframe_distance_m",
       "keyframe_distance_m must be in [0, 50] m");
  need(c.keyframe_angle_deg >= 0 && c.keyframe_angle_deg <= 180, "keyframe_angle_deg",
       "keyframe_angle_deg must be in [0, 180] degrees");
}

}  // namespace mot3d::detect
