#!/usr/bin/env bash
# Track every sequence of a KITTI-layout dataset as a Slurm job array and evaluate the result
# (docs/cluster.md). Task K tracks part K of N of the sequences (`mot3d track --shard K/N`)
# into OUT/parts/K; the merge job, after the whole array (afterok), puts the parts together
# into OUT/tracks (the files one `mot3d track` run writes) and evaluates them into
# OUT/eval.json. The evaluation is not split: its pooled metrics choose score thresholds from
# every sequence at once, and it takes seconds.
#
#   DATA=dataset OUT=out examples/slurm/track_eval_dataset.sh       # submits both jobs
#   sbatch --array=K examples/slurm/track_eval_dataset.sh           # redo task K alone
#   sbatch --dependency=afterok:JOB --wrap 'examples/slurm/track_eval_dataset.sh merge'
#
# Env: DATA (detection/, label_02/, optional calib/ and poses/), OUT, PARTS (N, default 4: the
# size of --array below), TRACK_ARGS (more `mot3d track` options, e.g. "--preset seed"),
# CATEGORY (eval classes, default all), MOT3D (the binary).
#SBATCH --job-name=mot3d-track
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${DATA:?set DATA to the dataset folder}" "${OUT:?set OUT}"
PARTS=${PARTS:-4}
MOT3D=${MOT3D:-mot3d}

task() {
  local part=$OUT/parts/$SLURM_ARRAY_TASK_ID inputs=()
  [ -d "$DATA/calib" ] && inputs+=(--calib "$DATA/calib")
  [ -d "$DATA/poses" ] && inputs+=(--poses "$DATA/poses")
  # shellcheck disable=SC2086  # TRACK_ARGS is a list of options
  "$MOT3D" track --detections "$DATA/detection" "${inputs[@]}" --category all --jobs 1 \
    --shard "$SLURM_ARRAY_TASK_ID/$PARTS" --output "$part" --quiet ${TRACK_ARGS:-}
}

merge() {
  "$MOT3D" merge --output "$OUT/tracks" "$OUT"/parts/*
  "$MOT3D" eval --gt "$DATA/label_02" --results "$OUT/tracks" --category "${CATEGORY:-all}" --json "$OUT/eval.json" \
    --no-per-sequence
}

if [ "${1:-}" = merge ]; then merge; exit; fi
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then task; exit; fi
# Run by hand: submit the array, then the merge after every task succeeded.
self=$(realpath "$0")
array=$(sbatch --parsable --array="0-$((PARTS - 1))" "$self")
merge_job=$(sbatch --parsable --job-name=mot3d-track-merge --dependency="afterok:$array" --output="slurm-%x-%j.out" \
  --wrap "$(printf '%q ' "$self" merge)")
echo "track_eval_dataset: array job $array ($PARTS tasks), merge job $merge_job -> $OUT/tracks, $OUT/eval.json"
