# Point-cloud preset, the default of `mot3d run`: the ground preset with every class reporting
# detection score x tracklet confidence (the point-cloud detector's score grades one frame; the
# confidence adds how long the tracklet has held), and the Pedestrian/Cyclist class handover
# (a person-sized detection near a confirmed tracklet of the other class takes its class).
# Same as --preset lidar.
preset: lidar
solver: greedy
termination: seed
history_length: 32
max_dt: 10
predict_dt: 0                     # s; 0: one frame period (1 / --frame-rate)
class_handover_m: 1               # m; 0: off
report_prediction: true
output:
  skip_newborn: true
  only_associated: true
  only_high: false
  image_box: detection
  box: filter                     # 3D box written: filter | detection (the associated detection's)
ablation:
  reidentification: true
  local_stage: true
  force_cv: false
  size_affinity: true
classes:
  Car:
    motion: ctrv
    size_form: product
    size_update: window_mean
    tracklet_affinity: filter
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 15
    confidence_window: 10
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: product
    process: {accel: 6, yaw_accel: 1.5, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.10000000000000001, sensor_frame_position: 4}
    measurement: {xy: 0.5, z: 0.5, yaw: 1}
    initial: {speed: 10, yaw_rate: 1, vertical: 1}
    step:
      seconds: 0.10000000000000001
      initial: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
      initial_rate: 10
      process: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_rate: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_speed: 0.20000000000000001
      measurement: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
  Pedestrian:
    motion: cv
    size_form: product
    size_update: window_mean
    tracklet_affinity: filter
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 15
    confidence_window: 0
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: product
    process: {accel: 2, yaw_accel: 3, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.29999999999999999, sensor_frame_position: 2}
    measurement: {xy: 0.40000000000000002, z: 0.20000000000000001, yaw: 1.5}
    initial: {speed: 2, yaw_rate: 1, vertical: 0.5}
    step:
      seconds: 0.10000000000000001
      initial: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
      initial_rate: 10
      process: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_rate: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_speed: 0.20000000000000001
      measurement: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
  Cyclist:
    motion: cv
    size_form: product
    size_update: window_mean
    tracklet_affinity: filter
    beta: 5.3499999999999996
    tau_c: 0.45000000000000001
    gate_log_affinity: -6.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 15
    confidence_window: 0
    termination_constant: 0.59999999999999998
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: product
    process: {accel: 2, yaw_accel: 1.5, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.10000000000000001, sensor_frame_position: 3}
    measurement: {xy: 0.5, z: 0.5, yaw: 1}
    initial: {speed: 5, yaw_rate: 1, vertical: 1}
    step:
      seconds: 0.10000000000000001
      initial: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
      initial_rate: 10
      process: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_rate: [0.10000000000000001, 0.10000000000000001, 0.01, 0.10000000000000001]
      process_speed: 0.20000000000000001
      measurement: [0.10000000000000001, 0.10000000000000001, 0.10000000000000001, 1]
