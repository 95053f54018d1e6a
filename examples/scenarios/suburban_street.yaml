# A suburban street: detached houses set back behind hedges and front gardens, street lamps,
# trees, a row of parked cars and a van on the right kerb, a parked truck, people on the
# sidewalks (one next to a lamp post), a cyclist and oncoming traffic. Made to check the
# point-cloud detector on scenery it was not tuned on (docs/detect.md).
# World frame: the ego starts at the origin heading +x (metres, degrees, seconds).
name: suburban_street
description: ego drives down a suburban street; houses, hedges, lamps, trees, parked rows, a truck
duration_s: 8
frame_rate_hz: 10
seed: 21

ego:
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}
  speed_mps: 8

actors:
  - {name: car_ahead, type: Car, size_m: [4.5, 1.8, 1.5], start: {x_m: 18, y_m: -1.75, yaw_deg: 0}, speed_mps: 8.5}
  - {name: car_oncoming, type: Car, size_m: [4.3, 1.8, 1.45], start: {x_m: 70, y_m: 1.75, yaw_deg: 180}, speed_mps: 9,
     repeat: {count: 2, offset_m: [25, 0], delay_s: 0}}
  - {name: cyclist, type: Cyclist, start: {x_m: 12, y_m: -3.3, yaw_deg: 0}, speed_mps: 4.5}  # 0.5 m from the parked cars
  - {name: parked_right, type: Car, size_m: [4.3, 1.8, 1.5], start: {x_m: 14, y_m: -5.0, yaw_deg: 0},
     repeat: {count: 6, offset_m: [6.5, 0.0]}}
  - {name: van_parked, type: Truck, shape: van, size_m: [5.4, 2.0, 2.5], start: {x_m: 58, y_m: -4.7, yaw_deg: 0}}
  - {name: truck_parked, type: Truck, size_m: [8.5, 2.5, 3.4], start: {x_m: 40, y_m: 4.8, yaw_deg: 180}}
  - {name: parked_left, type: Car, size_m: [4.1, 1.75, 1.45], start: {x_m: 55, y_m: 4.6, yaw_deg: 180},
     repeat: {count: 3, offset_m: [7.0, 0.0]}}
  - {name: ped_right, type: Pedestrian, start: {x_m: 10, y_m: -7.0, yaw_deg: 0}, speed_mps: 1.3,
     repeat: {count: 3, offset_m: [17.0, 0.0]}}
  - {name: ped_left, type: Pedestrian, start: {x_m: 35, y_m: 7.2, yaw_deg: 180}, speed_mps: 1.2,
     repeat: {count: 2, offset_m: [22.0, 0.0]}}
  - {name: ped_at_lamp, type: Pedestrian, size_m: [0.6, 0.5, 1.7], start: {x_m: 31.1, y_m: -6.3, yaw_deg: 90}}

static:
  - {name: house_r, x_m: 8, y_m: -17, size_m: [11, 9, 7], repeat: {count: 6, offset_m: [18, 0]}}
  - {name: house_l, x_m: 14, y_m: 17, size_m: [12, 9, 6.5], repeat: {count: 5, offset_m: [20, 0.5]}}
  - {name: hedge_r, x_m: 8, y_m: -9.5, size_m: [12, 0.8, 1.3], repeat: {count: 6, offset_m: [18, 0]}}
  - {name: hedge_l, x_m: 14, y_m: 9.5, size_m: [13, 0.9, 1.1], repeat: {count: 5, offset_m: [20, 0]}}
  - {name: lamp_r, x_m: 6, y_m: -6.2, size_m: [0.25, 0.25, 6], repeat: {count: 5, offset_m: [24.5, 0]}}
  - {name: lamp_l, x_m: 18, y_m: 6.3, size_m: [0.25, 0.25, 6], repeat: {count: 4, offset_m: [26, 0]}}
  - {name: tree_r, shape: tree, x_m: 20, y_m: -8.2, size_m: [3.5, 3.5, 7], repeat: {count: 4, offset_m: [30, 0]}}
  - {name: tree_l, shape: tree, x_m: 28, y_m: 8.4, size_m: [4, 4, 8], repeat: {count: 3, offset_m: [33, 0]}}
  - {name: mailbox, x_m: 47, y_m: -6.4, size_m: [0.5, 0.4, 1.2]}
  - {name: sign_stop, shape: sign, x_m: 75, y_m: -6.0, yaw_deg: 90, size_m: [0.05, 0.75, 2.6]}
