# A truck hides a car for 1.3 s (frames 120-132 at occlusion level 3; 11 frames in a
# row without a detection at seed 3). The ego stands still looking across two parallel
# roads. Both vehicles drive from the left (+y) to the right (-y): the car on the far
# road (35 m ahead, 3 m/s), the truck on the near road (16 m ahead, 8 m/s). The truck's
# bearing sweeps faster than the car's, so it catches up with the car in the view and
# covers it completely for a while; the car must keep its track id when it reappears.
#
# Why 12 s of car before the truck, and an accurate detector: the tracker (KITTI preset)
# keeps a tracklet "high" only while mean(exp(affinity)) * exp(-beta * W / L) > tau_c
# (beta 5.35, tau_c 0.45, W missed and L associated frames), and a low tracklet with no
# detection is terminated. Bridging 11-13 missed frames therefore needs L of about 100
# with near-perfect affinities; with the noisier detector of intersection.yaml a track
# survives only about L / 10 missed frames.
name: occlusion
description: a truck on the near road hides a car on the far road for 1.3 s
duration_s: 16.5
frame_rate_hz: 10
seed: 3

detector:
  false_positive_range_m: [5, 50]
  Car: {detection_probability_max: 0.995, points_half: 10, min_points: 5,
        position_sigma_m: 0.02, position_sigma_per_m: 0.001,
        false_positives_per_frame: 0.02}
  Pedestrian: {false_positives_per_frame: 0.02}
  Cyclist: {false_positives_per_frame: 0.0}

ego:
  start: {x_m: 0, y_m: 0, yaw_deg: 0}

actors:
  - {name: car_hidden, type: Car, size_m: [4.4, 1.8, 1.5],
     start: {x_m: 35, y_m: 35, yaw_deg: -90}, speed_mps: 3}
  - {name: truck, type: Truck, size_m: [10, 2.5, 3.4],
     start: {x_m: 16, y_m: 99.52, yaw_deg: -90}, speed_mps: 8}
  - {name: car_parked, type: Car, start: {x_m: 9, y_m: -4.5, yaw_deg: 0}}

static:
  - {name: wall_far, x_m: 45, y_m: 0, size_m: [1, 60, 4]}
