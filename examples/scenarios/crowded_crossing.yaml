# A crowded crossing: the ego waits at a red light while crowds cross and wait at both
# kerbs, close to poles, signs and bollards; cyclists cross among them, cars pass on the
# road beyond, a bus shelter and shop fronts line the sidewalks.
name: crowded_crossing
description: ego waits at a crossing; crowds at the kerbs and crossing, poles, signs, bollards, a shelter
duration_s: 8
frame_rate_hz: 10
seed: 29

ego:
  start: {x_m: 0, y_m: -1.75, yaw_deg: 0}

actors:
  - {name: cross_left, type: Pedestrian, start: {x_m: 9, y_m: -8, yaw_deg: 90}, speed_mps: 1.3, spawn_s: 1,
     repeat: {count: 5, offset_m: [0.9, -0.6], delay_s: 0.3}}
  - {name: cross_right, type: Pedestrian, start: {x_m: 10.5, y_m: 8, yaw_deg: -90}, speed_mps: 1.2, spawn_s: 1.5,
     repeat: {count: 4, offset_m: [0.8, 0.7], delay_s: 0.5}}
  - {name: wait_kerb_r, type: Pedestrian, start: {x_m: 8, y_m: -6.4, yaw_deg: 90}, despawn_s: 1,
     repeat: {count: 5, offset_m: [0.9, 0.0]}}
  - {name: wait_kerb_l, type: Pedestrian, start: {x_m: 6.5, y_m: 6.4, yaw_deg: -90},  # beside the crossing group's path
     repeat: {count: 4, offset_m: [0.9, 0.2]}}
  - {name: ped_by_pole, type: Pedestrian, start: {x_m: 7.0, y_m: -5.3, yaw_deg: 0}}
  - {name: ped_by_sign, type: Pedestrian, start: {x_m: 15.5, y_m: 6.5, yaw_deg: 180}}
  - {name: ped_sidewalk, type: Pedestrian, start: {x_m: 25, y_m: -7.3, yaw_deg: 180}, speed_mps: 1.4,
     repeat: {count: 3, offset_m: [6, 0.3], delay_s: 0}}
  - {name: cyclist_cross, type: Cyclist, start: {x_m: 13.95, y_m: -12, yaw_deg: 90}, speed_mps: 3.5, spawn_s: 1}  # between two bollards
  - {name: cyclist_along, type: Cyclist, start: {x_m: 4, y_m: -3.4, yaw_deg: 0}, speed_mps: 4}  # 0.4 m from the parked cars
  - {name: car_waiting, type: Car, size_m: [4.4, 1.8, 1.5], start: {x_m: -6, y_m: -1.75, yaw_deg: 0}}
  - {name: car_opposite, type: Car, size_m: [4.5, 1.8, 1.5], start: {x_m: 20, y_m: 1.75, yaw_deg: 180}}
  - {name: car_far_cross, type: Car, size_m: [4.6, 1.85, 1.5], start: {x_m: 41, y_m: -40, yaw_deg: 90}, speed_mps: 10}
  - {name: bus, type: Truck, size_m: [12, 2.55, 3.2], start: {x_m: 38, y_m: 45, yaw_deg: -90}, speed_mps: 9}
  - {name: parked, type: Car, size_m: [4.2, 1.8, 1.5], start: {x_m: 24, y_m: -5.0, yaw_deg: 0},
     repeat: {count: 2, offset_m: [6, 0]}}

static:
  - {name: pole_light, x_m: 7, y_m: -6.0, size_m: [0.3, 0.3, 4.5]}
  - {name: pole_light_far, x_m: 14, y_m: 6.0, size_m: [0.3, 0.3, 4.5]}
  - {name: sign_crossing, shape: sign, x_m: 15, y_m: 6.0, yaw_deg: 90, size_m: [0.05, 0.7, 2.8]}
  - {name: bollard_r, x_m: 12, y_m: -5.8, size_m: [0.2, 0.2, 0.9], repeat: {count: 5, offset_m: [1.3, 0]}}
  - {name: bollard_l, x_m: 2, y_m: 5.8, size_m: [0.2, 0.2, 0.9], repeat: {count: 4, offset_m: [1.3, 0]}}
  - {name: shelter, shape: shelter, x_m: 30, y_m: 7.6, size_m: [4.5, 1.6, 2.6]}
  - {name: bin, x_m: 19, y_m: -6.3, size_m: [0.6, 0.6, 1.0]}
  - {name: shops_r, x_m: 20, y_m: -14, size_m: [40, 10, 12]}
  - {name: shops_l, x_m: 20, y_m: 14, size_m: [40, 10, 15]}
  - {name: far_block, x_m: 62, y_m: -25, size_m: [30, 30, 20]}
