# The ego drives 120 m down a street at 10 m/s, with a gentle bend: buildings with gaps on
# both sides, poles, parked cars, pedestrians on the sidewalks, a cyclist and traffic.
# Made for the LiDAR odometry drift and the point-cloud detector (docs/detect.md).
# World frame: ego starts at the origin heading +x (metres, degrees, seconds).
name: street_drive
description: ego drives 120 m down a lined street with a bend; parked cars, pedestrians, a cyclist
duration_s: 12
frame_rate_hz: 10
seed: 5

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

ego:
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}
  speed_mps: 10
  segments:
    - {duration_s: 5}
    - {duration_s: 4, yaw_rate_deg_s: 4}
    - {duration_s: 3}

actors:
  - {name: car_ahead, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 20, y_m: -1.75, yaw_deg: 0}, speed_mps: 10,
     segments: [{duration_s: 5}, {duration_s: 4, yaw_rate_deg_s: 4}, {duration_s: 3}]}
  # In the left lane, round the bend the other way: straight, the arc (radius 139.7 m), straight.
  - {name: car_oncoming, type: Car, size_m: [4.6, 1.85, 1.6], start: {x_m: 117.3, y_m: 15.5, yaw_deg: 196}, speed_mps: 8,
     segments: [{duration_s: 3.75}, {duration_s: 4.9, yaw_rate_deg_s: -3.27}, {duration_s: 3.35}]}
  - {name: cyclist, type: Cyclist, start: {x_m: 15, y_m: -3.6, yaw_deg: 0}, speed_mps: 5}  # 0.4 m from the parked cars
  - {name: ped_right, type: Pedestrian, start: {x_m: 30, y_m: -7, yaw_deg: 0}, speed_mps: 1.3,
     repeat: {count: 3, offset_m: [18.0, 0.0]}}
  - {name: ped_left, type: Pedestrian, start: {x_m: 45, y_m: 5.5, yaw_deg: 180}, speed_mps: 1.2,
     repeat: {count: 3, offset_m: [20.0, 1.5]}}
  - {name: parked_right, type: Car, size_m: [4.3, 1.8, 1.5], start: {x_m: 25, y_m: -5.2, yaw_deg: 0},
     repeat: {count: 5, offset_m: [16.0, 0.0]}}
  - {name: parked_left, type: Car, size_m: [4.1, 1.75, 1.45], start: {x_m: 35, y_m: 4.0, yaw_deg: 180},
     repeat: {count: 3, offset_m: [18.0, 1.2]}}

static:
  - {name: block_r1, x_m: 10, y_m: -16, size_m: [16, 14, 12]}
  - {name: block_r2, x_m: 34, y_m: -16, size_m: [20, 14, 9]}
  - {name: block_r3, x_m: 62, y_m: -15, size_m: [22, 14, 14]}
  - {name: block_r4, x_m: 92, y_m: -12, size_m: [18, 14, 10]}
  - {name: block_l1, x_m: 18, y_m: 15, size_m: [22, 14, 10]}
  - {name: block_l2, x_m: 48, y_m: 16, size_m: [18, 14, 15]}
  - {name: block_l3, x_m: 76, y_m: 19, size_m: [20, 14, 11]}
  - {name: block_l4, x_m: 104, y_m: 24, size_m: [18, 14, 12]}
  - {name: pole_1, x_m: 22, y_m: -8, size_m: [0.3, 0.3, 5]}
  - {name: pole_2, x_m: 52, y_m: -8, size_m: [0.3, 0.3, 5]}
  - {name: pole_3, x_m: 40, y_m: 7.5, size_m: [0.3, 0.3, 5]}
  - {name: pole_4, x_m: 80, y_m: 9, size_m: [0.3, 0.3, 5]}
