# A highway: the ego drives at 25 m/s in the middle of three lanes among faster and slower
# cars and trucks; guard rails, a noise wall, sign gantry posts and lamp posts at the side.
# No pedestrians: most clutter is long and flat (rails, walls) or tall and thin (posts).
name: highway
description: ego at 25 m/s on a three-lane highway; cars, trucks, rails, noise wall, posts
duration_s: 8
frame_rate_hz: 10
seed: 27

ego:
  start: {x_m: 0, y_m: 0, yaw_deg: 0}
  speed_mps: 25

actors:
  - {name: car_ahead, type: Car, size_m: [4.6, 1.85, 1.5], start: {x_m: 22, y_m: 0, yaw_deg: 0}, speed_mps: 24}
  - {name: car_left_fast, type: Car, size_m: [4.8, 1.9, 1.45], start: {x_m: -15, y_m: 3.6, yaw_deg: 0}, speed_mps: 30}
  - {name: car_left_ahead, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 35, y_m: 3.6, yaw_deg: 0}, speed_mps: 27}
  - {name: car_right, type: Car, size_m: [4.2, 1.8, 1.5], start: {x_m: 12, y_m: -3.6, yaw_deg: 0}, speed_mps: 22}
  - {name: car_right_far, type: Car, size_m: [4.5, 1.8, 1.5], start: {x_m: 48, y_m: -3.6, yaw_deg: 0}, speed_mps: 23,
     segments: [{duration_s: 3}, {duration_s: 2, yaw_rate_deg_s: 4}, {duration_s: 2, yaw_rate_deg_s: -4}]}
  - {name: truck_right, type: Truck, size_m: [12, 2.5, 3.8], start: {x_m: 30, y_m: -3.6, yaw_deg: 0}, speed_mps: 21}
  - {name: van_left, type: Truck, shape: van, size_m: [5.5, 2.0, 2.6], start: {x_m: 60, y_m: 3.6, yaw_deg: 0}, speed_mps: 26}
  - {name: car_behind, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: -20, y_m: 0, yaw_deg: 0}, speed_mps: 25.5}
  - {name: oncoming, type: Car, size_m: [4.5, 1.8, 1.5], start: {x_m: 200, y_m: 13, yaw_deg: 180}, speed_mps: 28,
     repeat: {count: 3, offset_m: [40, 3.6], delay_s: 0}}

static:
  - {name: rail_right, x_m: 100, y_m: -6.2, size_m: [260, 0.3, 0.8]}
  - {name: median_barrier, x_m: 100, y_m: 7.0, size_m: [260, 0.5, 1.0]}
  - {name: noise_wall, x_m: 100, y_m: -11, size_m: [260, 0.4, 4.5]}
  - {name: gantry_post_r, x_m: 60, y_m: -7.0, size_m: [0.5, 0.5, 7], repeat: {count: 2, offset_m: [90, 0]}}
  - {name: gantry_post_l, x_m: 60, y_m: 7.8, size_m: [0.5, 0.5, 7], repeat: {count: 2, offset_m: [90, 0]}}
  - {name: lamp_median, x_m: 10, y_m: 7.0, size_m: [0.25, 0.25, 10], repeat: {count: 8, offset_m: [30, 0]}}
  - {name: exit_sign, shape: sign, x_m: 120, y_m: -7.5, yaw_deg: 0, size_m: [0.1, 3.0, 4.5]}
  - {name: bush, shape: tree, x_m: 35, y_m: -14, size_m: [4, 4, 5], repeat: {count: 6, offset_m: [35, -1]}}
