#!/usr/bin/env bash
# A cross-validation sweep of tracker configurations as a Slurm job array (docs/cluster.md).
# Task K runs part K of N of the (candidate x sequence) items (`mot3d crossval --shard K/N`)
# into OUT/parts/K; the merge job, after the whole array (afterok), combines the parts into
# OUT/crossval.json, the report one `mot3d crossval` run writes.
#
#   DATA=dataset OUT=out CROSSVAL_ARGS="--grid classes.all.beta=2,4,8" \
#     examples/slurm/crossval_sweep.sh                              # submits both jobs
#   sbatch --array=K examples/slurm/crossval_sweep.sh               # redo task K alone
#   sbatch --dependency=afterok:JOB --wrap 'examples/slurm/crossval_sweep.sh merge'
#
# Env: DATA (KITTI layout: label_02/, detection/, optional calib/ and poses/), OUT, PARTS (N,
# default 4: the size of --array below), CROSSVAL_ARGS (the candidates and other
# `mot3d crossval` options, the same for every task), MOT3D (the binary).
#SBATCH --job-name=mot3d-crossval
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${DATA:?set DATA to the dataset folder}" "${OUT:?set OUT}" "${CROSSVAL_ARGS:?set CROSSVAL_ARGS (candidates)}"
PARTS=${PARTS:-4}
MOT3D=${MOT3D:-mot3d}

task() {
  # shellcheck disable=SC2086  # CROSSVAL_ARGS is a list of options
  "$MOT3D" crossval --data "$DATA" $CROSSVAL_ARGS --jobs 1 --quiet \
    --shard "$SLURM_ARRAY_TASK_ID/$PARTS" --output "$OUT/parts/$SLURM_ARRAY_TASK_ID"
}

merge() { "$MOT3D" crossval --merge "$OUT"/parts/* --output "$OUT/crossval.json"; }

if [ "${1:-}" = merge ]; then merge; exit; fi
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then task; exit; fi
# Run by hand: submit the array, then the merge after every task succeeded.
self=$(realpath "$0")
array=$(sbatch --parsable --array="0-$((PARTS - 1))" "$self")
merge_job=$(sbatch --parsable --job-name=mot3d-crossval-merge --dependency="afterok:$array" --output="slurm-%x-%j.out" \
  --wrap "$(printf '%q ' "$self" merge)")
echo "crossval_sweep: array job $array ($PARTS tasks), merge job $merge_job -> $OUT/crossval.json"
