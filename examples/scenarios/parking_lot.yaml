# A parking lot: the ego creeps along an aisle between rows of cars parked at right angles,
# lamp posts on islands, a low wall and a hedge at the edge, a trolley shelter, vans in the
# rows, people walking between the cars and a car leaving its space.
name: parking_lot
description: ego creeps down a parking aisle; perpendicular rows, vans, lamps, walking people
duration_s: 8
frame_rate_hz: 10
seed: 25

ego:
  start: {x_m: 0, y_m: 0, yaw_deg: 0}
  speed_mps: 3

actors:
  - {name: row_r, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 6, y_m: -5.5, yaw_deg: 90},
     repeat: {count: 9, offset_m: [2.7, 0]}}
  - {name: row_l, type: Car, size_m: [4.2, 1.8, 1.45], start: {x_m: 7.5, y_m: 5.5, yaw_deg: -90},
     repeat: {count: 5, offset_m: [2.7, 0]}}
  - {name: row_l2, type: Car, size_m: [4.5, 1.85, 1.55], start: {x_m: 24, y_m: 5.5, yaw_deg: 90},
     repeat: {count: 5, offset_m: [2.7, 0]}}
  - {name: van_r, type: Truck, shape: van, size_m: [5.2, 2.0, 2.4], start: {x_m: 31, y_m: -6.0, yaw_deg: 90}}
  - {name: van_l, type: Truck, shape: van, size_m: [5.0, 2.0, 2.3], start: {x_m: 21.3, y_m: 5.8, yaw_deg: -90}}
  - {name: row_far, type: Car, size_m: [4.3, 1.8, 1.5], start: {x_m: 6, y_m: -17, yaw_deg: 90},
     repeat: {count: 8, offset_m: [2.8, 0]}}
  - {name: leaving, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 37.5, y_m: 5.5, yaw_deg: -90},
     segments: [{duration_s: 2}, {duration_s: 2, speed_mps: 1.5, yaw_rate_deg_s: 40}, {duration_s: 4, speed_mps: 2}]}
  - {name: ped_aisle, type: Pedestrian, start: {x_m: 30, y_m: 1.2, yaw_deg: 180}, speed_mps: 1.2}
  - {name: ped_between, type: Pedestrian, start: {x_m: 15.45, y_m: -9.5, yaw_deg: 90}, speed_mps: 1.0}  # in the gap between two parked cars
  - {name: ped_pair, type: Pedestrian, start: {x_m: 40, y_m: -2.5, yaw_deg: 170}, speed_mps: 1.1,
     repeat: {count: 2, offset_m: [0.3, 0.8]}}
  - {name: ped_at_lamp, type: Pedestrian, start: {x_m: 19.5, y_m: -11.0, yaw_deg: 0}}
  - {name: cyclist, type: Cyclist, start: {x_m: 45, y_m: -11, yaw_deg: 180}, speed_mps: 3}

static:
  - {name: lamp_island, x_m: 19, y_m: -11.3, size_m: [0.3, 0.3, 8], repeat: {count: 3, offset_m: [14, 0]}}
  - {name: island_kerb, x_m: 26, y_m: -11.3, size_m: [30, 1.2, 0.15]}
  - {name: low_wall, x_m: 25, y_m: 14, size_m: [50, 0.3, 0.9]}
  - {name: hedge_edge, x_m: 25, y_m: -23, size_m: [50, 1.0, 1.6]}
  - {name: trolley_shelter, shape: shelter, x_m: 12, y_m: 10.5, size_m: [5, 2.2, 2.2]}
  - {name: pay_station, x_m: 33, y_m: -11.3, size_m: [0.6, 0.4, 1.6]}
  - {name: sign_exit, shape: sign, x_m: 48, y_m: 3.5, yaw_deg: 90, size_m: [0.05, 1.0, 2.4]}
  - {name: store, x_m: 30, y_m: 26, size_m: [60, 18, 8]}
