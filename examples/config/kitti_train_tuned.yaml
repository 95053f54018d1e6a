# The ground preset with the one change that measured best for Car MOTA on the KITTI
# *train* split (README, Measured numbers): a lower termination constant keeps young
# tracklets alive (MOTA 80.0 vs 79.2, sAMOTA unchanged, 5 more ID switches).
# Tuned on train only; the val split is not used for tuning.
preset: ground
classes:
  Car:
    termination_constant: 0.45
