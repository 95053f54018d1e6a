#!/usr/bin/env bash
# Render every sequence of a KITTI-layout dataset as a Slurm job array (docs/cluster.md).
# Task K of the array renders part K of N of the sequence list (`mot3d render --shard K/N`)
# into OUT/parts/K; a merge job that waits for the whole array (afterok) puts the parts
# together into OUT/render, the files one `mot3d render --sequences` run writes.
#
#   DATA=dataset TRACKS=tracks/states OUT=out examples/slurm/render_dataset.sh   # submits both jobs
#   sbatch --array=K examples/slurm/render_dataset.sh                    # redo task K alone
#   sbatch --dependency=afterok:JOB --wrap 'examples/slurm/render_dataset.sh merge'
#
# Env: DATA (velodyne/SSSS/, calib/, optional poses/), TRACKS (state exports or KITTI results),
# OUT, PARTS (N, default 4: the size of --array below), SEQUENCES (default all),
# RENDER_ARGS (more `mot3d render` options, e.g. "--size 1920x1080"), MOT3D (the binary).
#SBATCH --job-name=mot3d-render
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
: "${DATA:?set DATA to the dataset folder}" "${TRACKS:?set TRACKS to the tracks folder}" "${OUT:?set OUT}"
PARTS=${PARTS:-4}
MOT3D=${MOT3D:-mot3d}
part=$OUT/parts/${SLURM_ARRAY_TASK_ID:-}

task() {
  local poses=()
  [ -d "$DATA/poses" ] && poses=(--poses "$DATA/poses")
  # shellcheck disable=SC2086  # RENDER_ARGS is a list of options
  "$MOT3D" render --points "$DATA/velodyne" --tracks "$TRACKS" --calib "$DATA/calib" "${poses[@]}" \
    --sequences "${SEQUENCES:-all}" --shard "$SLURM_ARRAY_TASK_ID/$PARTS" --output "$part" --video "$part/video.mp4" \
    --quiet ${RENDER_ARGS:-}
}

merge() { "$MOT3D" merge --output "$OUT/render" "$OUT"/parts/*; }

if [ "${1:-}" = merge ]; then merge; exit; fi
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then task; exit; fi
# Run by hand: submit the array, then the merge after every task succeeded.
self=$(realpath "$0")
array=$(sbatch --parsable --array="0-$((PARTS - 1))" "$self")
merge_job=$(sbatch --parsable --job-name=mot3d-render-merge --dependency="afterok:$array" --output="slurm-%x-%j.out" \
  --wrap "$(printf '%q ' "$self" merge)")
echo "render_dataset: array job $array ($PARTS tasks), merge job $merge_job -> $OUT/render"
