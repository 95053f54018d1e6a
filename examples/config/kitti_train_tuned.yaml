# The KITTI preset with the two changes that measured best for Car on the KITTI *train*
# split (README, Measured numbers): constant velocity instead of CTRV (without ego poses
# tracking runs in the moving camera frame, where objects do not move along their
# heading), and a lower termination constant that keeps young tracklets alive.
# Tuned on train only; the val split is not used for tuning.
preset: kitti
classes:
  Car:
    motion: cv
    termination_constant: 0.45
