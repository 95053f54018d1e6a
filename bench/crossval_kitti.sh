#!/usr/bin/env bash
# The KITTI train split's cross-validation table of bench/RESULTS.md: `mot3d crossval` over the
# presets, AB3DMOT's output and every candidate of bench/CANDIDATES.md measured with it, all
# paired against the default `kitti`, at the seven class x IoU cells.
# Usage: bench/crossval_kitti.sh [BUILD_DIR] [REPORT.json]   (env: MOT3D_SHARED=../shared, JOBS=2)
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
case $build in /*) bin="$build/mot3d" ;; *) bin="$root/$build/mot3d" ;; esac
shared=${MOT3D_SHARED:-$root/../shared}
report=${2:-}
[ -x "$bin" ] || { echo "crossval_kitti: $bin not found (build the mot3d target)" >&2; exit 1; }
[ -d "$shared/data/kitti/detection" ] || { echo "skipped: no KITTI data under $shared"; exit 0; }
before='preset:seed;output.image_box=detection'  # `kitti` before it took the detection's box and the CV filter
k=preset:kitti
args=(
  --candidate kitti=$k
  --candidate "kitti_before=$before"
  --candidate seed=preset:seed
  --candidate ground=preset:ground
  --candidate "ab3dmot=@$shared/reference/kitti_train/tracks/ab3dmot"
  --candidate "before+box_detection=$before;output.box=detection"
  --candidate "before+cv=$before;classes.Car.motion=seed_cv;classes.Cyclist.motion=seed_cv"
  --candidate "before+score_mean=$before;output.score=mean_detection"
  --candidate "before+score_product=$before;output.score=product"
  --candidate "box_filter=$k;output.box=filter"
  --candidate "box_blend=$k;output.box=blend"
  --candidate "hungarian=$k;solver=hungarian"
  --candidate "score_product=$k;output.score=product"
  --candidate "ped_score_product=$k;classes.Pedestrian.score=product"
  --candidate "ped_score_mean=$k;classes.Pedestrian.score=mean_detection"
  --candidate "ped_score_confidence=$k;classes.Pedestrian.score=confidence"
  --candidate "ped_birth_0.5=$k;classes.Pedestrian.birth_confidence_factor=0.5"
  --candidate "ped_birth_1=$k;classes.Pedestrian.birth_confidence_factor=1"
  --candidate "ped_beta_4=$k;classes.Pedestrian.beta=4"
  --candidate "ped_beta_7=$k;classes.Pedestrian.beta=7"
  --candidate "ped_termination_0.4=$k;classes.Pedestrian.termination_constant=0.4"
  --candidate "ped_termination_0.8=$k;classes.Pedestrian.termination_constant=0.8"
  --candidate "beta_4=$k;classes.all.beta=4"
  --candidate "size_window_mean=$k;classes.all.size_update=window_mean"
  --candidate "coasting=$k;output.only_associated=false"
  --candidate "newborn=$k;output.skip_newborn=false"
  --candidate "ped_giou_0.25=$k;classes.Pedestrian.position_affinity=giou;classes.Pedestrian.position_giou_scale=0.25"
  --candidate "ped_giou_0.5=$k;classes.Pedestrian.position_affinity=giou;classes.Pedestrian.position_giou_scale=0.5"
  --candidate "ped_giou_weight=$k;classes.Pedestrian.giou_weight=0.25"
  --candidate "car_r_half=$k;classes.Car.step.measurement=[0.04450186,0.04706002,0.01632735,0.50267848]"
  --candidate "car_r_double=$k;classes.Car.step.measurement=[0.17800744,0.1882401,0.06530938,2.01071392]"
)
"$bin" crossval --data "$shared/data/kitti" "${args[@]}" --jobs "${JOBS:-2}" ${report:+--output "$report"}
