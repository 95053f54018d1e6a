# The ego waits at a crosswalk while a crowd crosses in both directions: 20 pedestrians,
# some stopping on the way, close to each other (data association under crowding),
# two cyclists and a parked van-sized car that hides part of the crowd.
name: crosswalk
description: ego waits at a crosswalk; 20 pedestrians and 2 cyclists cross in both directions
duration_s: 8
frame_rate_hz: 10
seed: 11

detector:
  false_positive_range_m: [5, 40]
  Car: {detection_probability_max: 0.95, points_half: 15, min_points: 5, false_positives_per_frame: 0.2}
  Pedestrian: {detection_probability_max: 0.9, points_half: 8, min_points: 4,
        position_sigma_m: 0.05, position_sigma_per_m: 0.003, size_sigma_rel: 0.06,
        yaw_sigma_deg: 10, yaw_sigma_deg_per_m: 0.2, flip_probability: 0.1,
        false_positives_per_frame: 0.3, false_positive_score: [0.05, 0.4]}
  Cyclist: {detection_probability_max: 0.9, points_half: 10, min_points: 4,
        yaw_sigma_deg: 5, flip_probability: 0.05, false_positives_per_frame: 0.05}

ego:
  start: {x_m: 0, y_m: 0, yaw_deg: 0}

actors:
  # Crossing to the left (+y): a row of 6 (1.2 m, 0.4 s apart) and a row of 5.
  - {name: ped_left_a, type: Pedestrian, start: {x_m: 9, y_m: -9, yaw_deg: 90}, speed_mps: 1.3,
     repeat: {count: 6, offset_m: [0.0, -1.2], delay_s: 0.4}}
  - {name: ped_left_b, type: Pedestrian, start: {x_m: 10.2, y_m: -8, yaw_deg: 88}, speed_mps: 1.1,
     repeat: {count: 5, offset_m: [0.0, -1.5], delay_s: 0.6}}
  # Crossing to the right (-y).
  - {name: ped_right_a, type: Pedestrian, start: {x_m: 11.4, y_m: 9, yaw_deg: -90}, speed_mps: 1.4,
     repeat: {count: 5, offset_m: [0.0, 1.3], delay_s: 0.3}}
  # Two who stop in the middle for 2 s, then go on.
  - {name: ped_stop, type: Pedestrian, start: {x_m: 12.4, y_m: 7, yaw_deg: -92}, speed_mps: 1.2,
     segments: [{duration_s: 4}, {duration_s: 2, speed_mps: 0}, {duration_s: 4, speed_mps: 1.2}],
     repeat: {count: 2, offset_m: [0.8, 0.5]}}
  # Two walking along the far sidewalk, away from the ego.
  - {name: ped_sidewalk, type: Pedestrian, start: {x_m: 15, y_m: 7.5, yaw_deg: 0}, speed_mps: 1.3}
  - {name: ped_sidewalk_far, type: Pedestrian, start: {x_m: 20, y_m: -7.5, yaw_deg: 180}, speed_mps: 1.0}
  # Cyclists crossing on the far side of the crosswalk.
  - {name: cyclist_left, type: Cyclist, start: {x_m: 14, y_m: -14, yaw_deg: 90}, speed_mps: 4}
  - {name: cyclist_right, type: Cyclist, start: {x_m: 15.2, y_m: 16, yaw_deg: -90}, speed_mps: 3.5}
  # A large parked car on the right kerb hides pedestrians behind it.
  - {name: parked_car, type: Car, size_m: [5.0, 2.0, 1.9], start: {x_m: 6, y_m: -5, yaw_deg: 0}}
  # Traffic on the road beyond the crosswalk.
  - {name: car_far, type: Car, start: {x_m: 60, y_m: 1.75, yaw_deg: 180}, speed_mps: 0,
     segments: [{duration_s: 3}, {duration_s: 5, speed_mps: 0, accel_mps2: 1.5}]}

static:
  - {name: building_right, x_m: 20, y_m: -18, size_m: [30, 12, 10]}
  - {name: building_left, x_m: 20, y_m: 18, size_m: [30, 12, 10]}
  - {name: signal_pole, x_m: 8, y_m: 6.5, size_m: [0.3, 0.3, 4]}
