# A tree-lined road: the ego drives at 9 m/s between rows of trees every 8 m, with hedges
# and low garden walls behind them, cars parked between the trunks, cyclists on the road
# edge, people walking under the trees and a van coming the other way.
name: tree_lined_road
description: ego drives down an avenue of trees; parked cars between trunks, cyclists, walkers
duration_s: 8
frame_rate_hz: 10
seed: 31

ego:
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}
  speed_mps: 9
  segments:
    - {duration_s: 4}
    - {duration_s: 4, yaw_rate_deg_s: 2}

actors:
  - {name: car_ahead, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 24, y_m: -1.75, yaw_deg: 0}, speed_mps: 9,
     segments: [{duration_s: 4}, {duration_s: 4, yaw_rate_deg_s: 2}]}
  - {name: van_oncoming, type: Truck, shape: van, size_m: [5.6, 2.0, 2.6], start: {x_m: 60, y_m: 1.9, yaw_deg: 180}, speed_mps: 8}
  - {name: car_oncoming, type: Car, size_m: [4.5, 1.8, 1.5], start: {x_m: 95, y_m: 1.9, yaw_deg: 180}, speed_mps: 10}
  - {name: cyclist_a, type: Cyclist, start: {x_m: 16, y_m: -3.3, yaw_deg: 0}, speed_mps: 5}  # 0.4 m from the parked cars
  - {name: cyclist_b, type: Cyclist, start: {x_m: 45, y_m: 3.7, yaw_deg: 180}, speed_mps: 4.5}
  - {name: parked_r, type: Car, size_m: [4.2, 1.8, 1.5], start: {x_m: 12, y_m: -4.9, yaw_deg: 0},
     repeat: {count: 5, offset_m: [16, 0]}}
  - {name: parked_l, type: Car, size_m: [4.3, 1.8, 1.5], start: {x_m: 20, y_m: 5.2, yaw_deg: 180},
     repeat: {count: 3, offset_m: [16, 0.6]}}
  - {name: walker_r, type: Pedestrian, start: {x_m: 20, y_m: -7.2, yaw_deg: 0}, speed_mps: 1.3,
     repeat: {count: 3, offset_m: [15, 0]}}
  - {name: walker_l, type: Pedestrian, start: {x_m: 40, y_m: 7.6, yaw_deg: 180}, speed_mps: 1.2,
     repeat: {count: 2, offset_m: [1.0, 0.4]}}
  - {name: ped_under_tree, type: Pedestrian, start: {x_m: 28.6, y_m: -6.2, yaw_deg: 90}}

static:
  - {name: tree_r, shape: tree, x_m: 8, y_m: -6.2, size_m: [4.5, 4.5, 9], repeat: {count: 13, offset_m: [8, 0]}}
  - {name: tree_l, shape: tree, x_m: 12, y_m: 7.0, size_m: [5, 5, 10], repeat: {count: 12, offset_m: [8, 0.4]}}
  - {name: hedge_r, x_m: 55, y_m: -10, size_m: [110, 1.0, 1.5]}
  - {name: garden_wall_l, x_m: 55, y_m: 11, size_m: [110, 0.3, 1.0]}
  - {name: house_r, x_m: 20, y_m: -20, size_m: [12, 10, 8], repeat: {count: 5, offset_m: [22, 0]}}
  - {name: sign_speed, shape: sign, x_m: 30, y_m: -5.8, yaw_deg: 90, size_m: [0.05, 0.6, 2.5]}
  - {name: bollard, x_m: 70, y_m: -5.6, size_m: [0.2, 0.2, 0.9], repeat: {count: 3, offset_m: [1.5, 0]}}
