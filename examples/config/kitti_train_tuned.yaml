# The KITTI preset with the one change that measured best on the KITTI *train* split
# (README, Tuning): a lower termination constant keeps young Car tracklets alive.
# Tuned on train only; the val split is not used for tuning.
preset: kitti
classes:
  Car:
    termination_constant: 0.45
