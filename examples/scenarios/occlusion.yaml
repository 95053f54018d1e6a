# A truck hides a car for about 1.6 s (frames 42-58 at seed 3, occlusion level 3).
# The ego stands still looking across two parallel roads. Both vehicles drive from the
# left (+y) to the right (-y): the truck on the near road (16 m ahead, 8 m/s), the car on
# the far road (35 m ahead, 7 m/s). The truck's bearing sweeps faster than the car's, so
# it catches up with the car and covers it completely for a while; the car must keep its
# track id when it reappears (re-identification in the global association), although
# no detection is possible while it is hidden. Later a parked car hides it partly.
name: occlusion
description: a truck on the near road hides a car on the far road for about 1.6 s
duration_s: 10
frame_rate_hz: 10
seed: 3

detector:
  false_positive_range_m: [5, 50]
  Car: {detection_probability_max: 0.95, points_half: 15, min_points: 5,
        false_positives_per_frame: 0.2}
  Pedestrian: {false_positives_per_frame: 0.1}
  Cyclist: {false_positives_per_frame: 0.0}

ego:
  start: {x_m: 0, y_m: 0, yaw_deg: 0}

actors:
  - {name: car_hidden, type: Car, size_m: [4.4, 1.8, 1.5],
     start: {x_m: 35, y_m: 35, yaw_deg: -90}, speed_mps: 7}
  - {name: truck, type: Truck, size_m: [10, 2.5, 3.4],
     start: {x_m: 16, y_m: 40, yaw_deg: -90}, speed_mps: 8}
  - {name: car_parked, type: Car, start: {x_m: 9, y_m: -4.5, yaw_deg: 0}}

static:
  - {name: wall_far, x_m: 45, y_m: 0, size_m: [1, 60, 4]}
