// The scenario of `mot3d demo` / `mot3d simulate` without --scenario, compiled in so that
// a fresh build runs it without examples/. A copy of examples/scenarios/intersection.yaml:
// regenerate with src/sim/embed_default_scenario.sh (test DefaultScenario.MatchesExample).
#include "mot3d/sim/scenario_yaml.hpp"

namespace mot3d::sim {

const std::string& default_scenario_text() {
  static const std::string text = R"mot3d_yaml(# Four-way intersection seen by an ego car that brakes to a stop before it. Cars turn
# left (R 12 m, 38 deg/s) and right (R 7-8 m, 43-49 deg/s) in front of the ego, so a
# constant turn rate model (CTRV) should predict them better than constant velocity.
# Corner buildings hide cross traffic until it reaches the intersection; parked cars
# line the kerbs; a few pedestrians cross on the far side. The default of `mot3d demo`.
# World frame: ego starts at the origin heading +x (metres, degrees, seconds).
name: intersection
description: ego brakes before a 4-way intersection; cars turn left and right in front of it
duration_s: 10
frame_rate_hz: 10
seed: 7

lidar:            # HDL-64-like spinning sensor, 1.73 m above the ground (KITTI)
  beams: 64
  elevation_min_deg: -24.9
  elevation_max_deg: 2.0
  azimuth_step_deg: 0.2
  max_range_m: 120
  min_range_m: 1.0
  height_m: 1.73
  range_noise_m: 0.02
  dropout: 0.05

camera:           # KITTI camera-2 intrinsics; labels only within +-fov/2 of forward
  fov_deg: 90
  focal_px: 721.5377
  cx_px: 609.5593
  cy_px: 172.854
  width_px: 1242
  height_px: 375

labels:
  max_range_m: 80

detector:
  false_positive_range_m: [5, 50]
  Car: {detection_probability_max: 0.95, points_half: 15, min_points: 5,
        position_sigma_m: 0.05, position_sigma_per_m: 0.004, size_sigma_rel: 0.04,
        yaw_sigma_deg: 2.0, yaw_sigma_deg_per_m: 0.05, flip_probability: 0.02,
        false_positives_per_frame: 0.3, false_positive_score: [0.05, 0.45], score_noise: 0.05}
  Pedestrian: {detection_probability_max: 0.9, points_half: 8, min_points: 4,
        position_sigma_m: 0.05, position_sigma_per_m: 0.003, size_sigma_rel: 0.06,
        yaw_sigma_deg: 10, yaw_sigma_deg_per_m: 0.2, flip_probability: 0.1,
        false_positives_per_frame: 0.2, false_positive_score: [0.05, 0.4], score_noise: 0.05}
  Cyclist: {detection_probability_max: 0.9, points_half: 10, min_points: 4,
        position_sigma_m: 0.05, position_sigma_per_m: 0.004, size_sigma_rel: 0.05,
        yaw_sigma_deg: 5, yaw_sigma_deg_per_m: 0.1, flip_probability: 0.05,
        false_positives_per_frame: 0.05, false_positive_score: [0.05, 0.4], score_noise: 0.05}

ego:              # 4 m/s, braking at 1 m/s^2: stops at x = 8 m after 4 s
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}
  speed_mps: 4
  segments:
    - {duration_s: 4, accel_mps2: -1}
    - {duration_s: 6, speed_mps: 0}

actors:
  # Oncoming car turning left (its left is -y) into the cross street, R = 12 m.
  - {name: car_left_turn, type: Car, size_m: [4.4, 1.8, 1.5],
     start: {x_m: 75, y_m: 1.75, yaw_deg: 180}, speed_mps: 8,
     segments: [{duration_s: 4.094}, {duration_s: 2.356, yaw_rate_deg_s: 38.2}]}
  # Car from the left on the cross street turning right towards the ego, R = 8 m.
  - {name: car_right_turn, type: Car, size_m: [4.0, 1.7, 1.45],
     start: {x_m: 30.25, y_m: 30, yaw_deg: -90}, speed_mps: 6,
     segments: [{duration_s: 3.375}, {duration_s: 2.094, yaw_rate_deg_s: -42.97}]}
  # Car ahead of the ego turning right into the cross street, R = 7 m.
  - {name: car_ahead_right, type: Car, size_m: [4.5, 1.85, 1.55],
     start: {x_m: 16, y_m: -1.75, yaw_deg: 0}, speed_mps: 6,
     segments: [{duration_s: 1.208}, {duration_s: 1.833, yaw_rate_deg_s: -49.1}]}
  # Cross traffic from the right going straight, hidden by the building at first.
  - {name: car_cross, type: Car, size_m: [4.2, 1.75, 1.5],
     start: {x_m: 33.75, y_m: -60, yaw_deg: 90}, speed_mps: 9}
  # Oncoming car going straight past the ego.
  - {name: car_oncoming, type: Car, size_m: [4.6, 1.85, 1.6],
     start: {x_m: 110, y_m: 1.75, yaw_deg: 180}, speed_mps: 10}
  # Cyclist in the bike lane ahead, same direction as the ego.
  - {name: cyclist, type: Cyclist, start: {x_m: 12, y_m: -3.4, yaw_deg: 0}, speed_mps: 5}  # across before the left turn
  # Parked cars on both kerbs.
  - {name: parked_right_1, type: Car, size_m: [4.3, 1.8, 1.5], start: {x_m: 14, y_m: -5.4, yaw_deg: 0}}
  - {name: parked_right_2, type: Car, size_m: [4.1, 1.75, 1.45], start: {x_m: 20, y_m: -5.4, yaw_deg: 2}}
  - {name: parked_left_1, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 46, y_m: 5.4, yaw_deg: 180}}
  - {name: parked_left_2, type: Car, size_m: [4.0, 1.7, 1.5], start: {x_m: 52, y_m: 5.4, yaw_deg: 181}}
  # Pedestrians on the far crosswalk and sidewalk; one stops half-way.
  # Each crosses a lane when no car is in it.
  - {name: ped_cross_north, type: Pedestrian, start: {x_m: 41, y_m: -7, yaw_deg: 90}, speed_mps: 1.6}
  - {name: ped_cross_south, type: Pedestrian, start: {x_m: 41.8, y_m: 7, yaw_deg: -90}, speed_mps: 0.55}
  - {name: ped_wait, type: Pedestrian, start: {x_m: 40.0, y_m: -6, yaw_deg: 90}, speed_mps: 1.2,
     segments: [{duration_s: 4}, {duration_s: 3, speed_mps: 0}, {duration_s: 3, speed_mps: 1.2}]}
  # Towards the ego along the near corner's sidewalk, clear of the turning cars.
  - {name: ped_sidewalk, type: Pedestrian, start: {x_m: 26.5, y_m: -7.0, yaw_deg: 180}, speed_mps: 1.4}

static:
  # Corner buildings (they hide cross traffic) and traffic-light poles.
  - {name: building_near_right, x_m: 16, y_m: -20, size_m: [14, 22, 12]}
  - {name: building_near_left, x_m: 16, y_m: 20, size_m: [14, 22, 12]}
  - {name: building_far_right, x_m: 50, y_m: -20, size_m: [18, 22, 15]}
  - {name: building_far_left, x_m: 50, y_m: 20, size_m: [18, 22, 15]}
  - {name: pole_1, x_m: 24.5, y_m: -7.8, size_m: [0.3, 0.3, 5]}
  - {name: pole_2, x_m: 24.5, y_m: 7.8, size_m: [0.3, 0.3, 5]}
  - {name: pole_3, x_m: 39.5, y_m: 7.8, size_m: [0.3, 0.3, 5]}
  - {name: pole_4, x_m: 39.5, y_m: -7.8, size_m: [0.3, 0.3, 5]}
)mot3d_yaml";
  return text;
}

}  // namespace mot3d::sim
