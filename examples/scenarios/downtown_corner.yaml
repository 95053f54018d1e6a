# A downtown corner: the ego drives up to a junction lined by building corners and turns
# right; a bus shelter, bollards, signs and trees at the kerbs, a delivery truck, people
# waiting at the corner (some beside poles), crossing cars and a cyclist.
name: downtown_corner
description: ego turns right at a downtown corner; buildings, shelter, bollards, signs, trees, a truck
duration_s: 8
frame_rate_hz: 10
seed: 23

ego:
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}
  speed_mps: 7
  segments:
    - {duration_s: 3}
    - {duration_s: 1.6, speed_mps: 5, yaw_rate_deg_s: -56}
    - {duration_s: 3.4, speed_mps: 6}

actors:
  - {name: car_cross, type: Car, size_m: [4.6, 1.85, 1.5], start: {x_m: 33.5, y_m: 30, yaw_deg: -90}, speed_mps: 7}
  - {name: car_cross_back, type: Car, size_m: [4.2, 1.8, 1.45], start: {x_m: 37.5, y_m: -40, yaw_deg: 90}, speed_mps: 6}
  - {name: car_waiting, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: 44, y_m: 1.75, yaw_deg: 180}}
  - {name: taxi_parked, type: Car, size_m: [4.7, 1.85, 1.55], start: {x_m: 12, y_m: -4.9, yaw_deg: 0},
     repeat: {count: 2, offset_m: [6.0, 0]}}
  - {name: delivery_truck, type: Truck, size_m: [7.5, 2.4, 3.2], start: {x_m: 26, y_m: 4.8, yaw_deg: 180}}
  # Past the taxis, then right into the cross street, beside the car coming down it.
  - {name: cyclist, type: Cyclist, start: {x_m: 20, y_m: -3.4, yaw_deg: 0}, speed_mps: 4,
     segments: [{duration_s: 2.5}, {duration_s: 2, yaw_rate_deg_s: -45}, {duration_s: 3.5}]}
  - {name: crowd_corner, type: Pedestrian, start: {x_m: 27.5, y_m: -7.2, yaw_deg: 0},
     repeat: {count: 4, offset_m: [0.8, 0.3]}}
  - {name: crowd_far, type: Pedestrian, start: {x_m: 41, y_m: 7.4, yaw_deg: 180},
     repeat: {count: 3, offset_m: [0.9, -0.2]}}
  - {name: ped_walking, type: Pedestrian, start: {x_m: 8, y_m: 7.0, yaw_deg: 0}, speed_mps: 1.4}
  - {name: ped_crossing, type: Pedestrian, start: {x_m: 42, y_m: -9, yaw_deg: 90}, speed_mps: 1.3, spawn_s: 1}
  - {name: ped_at_sign, type: Pedestrian, start: {x_m: 16.5, y_m: -6.8, yaw_deg: 90}}

static:
  - {name: corner_sw, x_m: 10, y_m: -22, size_m: [36, 28, 18]}
  - {name: corner_nw, x_m: 12, y_m: 19, size_m: [30, 22, 24]}
  - {name: corner_se, x_m: 62, y_m: -22, size_m: [26, 28, 15]}
  - {name: corner_ne, x_m: 60, y_m: 22, size_m: [24, 28, 20]}
  - {name: wall_fragment, x_m: 30, y_m: -10.5, size_m: [3, 0.4, 2.2]}
  - {name: bus_shelter, shape: shelter, x_m: 21, y_m: -7.4, yaw_deg: 180, size_m: [4.5, 1.6, 2.6]}
  - {name: bollard, x_m: 29.5, y_m: -5.8, size_m: [0.2, 0.2, 0.9], repeat: {count: 6, offset_m: [1.2, 0]}}
  - {name: bollard_far, x_m: 42.5, y_m: -5.8, size_m: [0.2, 0.2, 0.9], repeat: {count: 5, offset_m: [0, -1.4]}}
  - {name: sign_bus, shape: sign, x_m: 16, y_m: -6.2, yaw_deg: 90, size_m: [0.05, 0.6, 2.9]}
  - {name: sign_corner, shape: sign, x_m: 44, y_m: 6.3, size_m: [0.05, 0.8, 3.2]}
  - {name: traffic_pole, x_m: 31, y_m: -6.3, size_m: [0.3, 0.3, 5.5]}
  - {name: traffic_pole_far, x_m: 44.5, y_m: 6.8, size_m: [0.3, 0.3, 5.5]}
  - {name: tree_n, shape: tree, x_m: 6, y_m: 6.8, size_m: [3, 3, 6.5], repeat: {count: 3, offset_m: [8, 0]}}
  - {name: tree_e, shape: tree, x_m: 41, y_m: -16, size_m: [3.5, 3.5, 7], repeat: {count: 3, offset_m: [0, -8]}}
