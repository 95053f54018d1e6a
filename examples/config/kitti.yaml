# Default preset for KITTI-style sequences without ego poses: the seed paper's own code's rules
# (seed.yaml) with the changes that won the leave-one-sequence-out cross-validation
# (bench/RESULTS.md): the detector's own 2D boxes, the associated detection's 3D box, and the
# seed's constant-velocity filter for Car and Cyclist. Same as --preset kitti.
preset: kitti
solver: greedy
termination: seed
history_length: 32
max_dt: 10
predict_dt: 0                     # s; 0: one frame period (1 / --frame-rate)
report_prediction: true
output:
  skip_newborn: true
  only_associated: true
  only_high: false
  image_box: detection
  box: detection                  # 3D box written: filter | detection (the associated detection's)
ablation:
  reidentification: true
  local_stage: true
  force_cv: false
  size_affinity: true
classes:
  Car:
    motion: seed_cv
    size_form: sum
    size_update: recursive
    tracklet_affinity: mean_velocity
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 0
    size_window: 15
    confidence_window: 0
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 600
    score: detection
    process: {accel: 2, yaw_accel: 1, vertical_accel: 0.5, position: 0.050000000000000003, yaw: 0.050000000000000003, sensor_frame_position: 0}
    measurement: {xy: 0.29999999999999999, z: 0.29999999999999999, yaw: 0.29999999999999999}
    initial: {speed: 10, yaw_rate: 1, vertical: 1}
    step:
      seconds: 0.10000000000000001
      initial: [0.089003719999999995, 0.094120049999999997, 0.03265469, 1.0053569600000001]
      initial_rate: 10
      process: [0.15891852300000001, 0.124935318, 0.0053557316499999999, 0.092280079099999995]
      process_rate: [0.15891852300000001, 0.124935318, 0.0053557316499999999, 0.092280079099999995]
      process_speed: 0.31783704600000001
      measurement: [0.089003719999999995, 0.094120049999999997, 0.03265469, 1.0053569600000001]
  Pedestrian:
    motion: seed_cv
    size_form: sum
    size_update: recursive
    tracklet_affinity: mean_velocity
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 0
    size_window: 15
    confidence_window: 0
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 600
    score: detection
    process: {accel: 2, yaw_accel: 1, vertical_accel: 0.5, position: 0.050000000000000003, yaw: 0.050000000000000003, sensor_frame_position: 0}
    measurement: {xy: 0.29999999999999999, z: 0.29999999999999999, yaw: 0.29999999999999999}
    initial: {speed: 10, yaw_rate: 1, vertical: 1}
    step:
      seconds: 0.10000000000000001
      initial: [0.038552749999999997, 0.037711099999999997, 0.02482115, 2.0751833]
      initial_rate: 10
      process: [0.033481456600000001, 0.024735492099999999, 0.0059459252900000001, 0.42496253499999997]
      process_rate: [0.033481456600000001, 0.024735492099999999, 0.0059459252900000001, 0.42496253499999997]
      process_speed: 0.066962913200000002
      measurement: [0.038552749999999997, 0.037711099999999997, 0.02482115, 2.0751833]
  Cyclist:
    motion: seed_cv
    size_form: sum
    size_update: recursive
    tracklet_affinity: mean_velocity
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 0
    size_window: 15
    confidence_window: 0
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 600
    score: detection
    process: {accel: 2, yaw_accel: 1, vertical_accel: 0.5, position: 0.050000000000000003, yaw: 0.050000000000000003, sensor_frame_position: 0}
    measurement: {xy: 0.29999999999999999, z: 0.29999999999999999, yaw: 0.29999999999999999}
    initial: {speed: 10, yaw_rate: 1, vertical: 1}
    step:
      seconds: 0.10000000000000001
      initial: [0.053909819999999997, 0.050394309999999998, 0.018630440000000002, 1.29464435]
      initial_rate: 10
      process: [0.019888134700000001, 0.0136552276, 0.0051017574200000002, 0.133430252]
      process_rate: [0.019888134700000001, 0.0136552276, 0.0051017574200000002, 0.133430252]
      process_speed: 0.039776269400000001
      measurement: [0.053909819999999997, 0.050394309999999998, 0.018630440000000002, 1.29464435]
