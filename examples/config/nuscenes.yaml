# nuScenes preset (paper / seed-code values: beta 1.35, tau_c 0.45, gate -4.5, size window 5, constant 0.05;
# detection velocities measured with 0.5 m/s per axis; ground's footprint gate, 3 m/s).
preset: nuscenes
solver: greedy
termination: seed
history_length: 32
max_dt: 10
predict_dt: 0                     # s; 0: one frame period (0.5 s on nuScenes keyframes)
report_prediction: true
output:
  skip_newborn: true
  only_associated: true
  only_high: false
ablation:
  reidentification: true
  local_stage: true
  force_cv: false
  size_affinity: true
classes:
  Car:
    motion: ctrv
    beta: 1.3500000000000001
    tau_c: 0.45000000000000001
    gate_log_affinity: -4.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 5
    confidence_window: 0
    termination_constant: 0.050000000000000003
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: detection
    process: {accel: 6, yaw_accel: 1.5, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.10000000000000001, sensor_frame_position: 4}
    measurement: {xy: 0.5, z: 0.5, yaw: 1, velocity: 0.5}
    initial: {speed: 10, yaw_rate: 1, vertical: 1}
  Pedestrian:
    motion: cv
    beta: 1.3500000000000001
    tau_c: 0.45000000000000001
    gate_log_affinity: -4.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 5
    confidence_window: 0
    termination_constant: 0.050000000000000003
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: detection
    process: {accel: 2, yaw_accel: 3, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.29999999999999999, sensor_frame_position: 2}
    measurement: {xy: 0.40000000000000002, z: 0.20000000000000001, yaw: 1.5, velocity: 0.5}
    initial: {speed: 2, yaw_rate: 1, vertical: 0.5}
  Cyclist:
    motion: cv
    beta: 1.3500000000000001
    tau_c: 0.45000000000000001
    gate_log_affinity: -4.5
    giou_weight: 0
    position_affinity: mahalanobis
    position_giou_scale: 1
    position_giou_min: -0.5
    footprint_gate_speed: 3
    size_window: 5
    confidence_window: 0
    termination_constant: 0.050000000000000003
    birth_confidence_factor: 0.90000000000000002
    min_report_confidence: 0
    max_missed_seconds: 5
    score: detection
    process: {accel: 2, yaw_accel: 1.5, vertical_accel: 0.5, position: 0.10000000000000001, yaw: 0.10000000000000001, sensor_frame_position: 3}
    measurement: {xy: 0.5, z: 0.5, yaw: 1, velocity: 0.5}
    initial: {speed: 5, yaw_rate: 1, vertical: 1}
