#!/usr/bin/env bash
# One process against an N-task Slurm job array on this machine, the same run: the table of
# docs/cluster.md (bench/RESULTS.md). A one-node cluster is started for it
# (scripts/slurm-local.sh, needs root, slurm-wlm and munge) and stopped afterwards.
#
# Usage: bench/slurm_array.sh [-b BUILD_DIR] [-p "2 4 8"] [-t SECONDS]
#   render: examples/slurm/render_dataset.sh on the simulator's four scenarios cut to SECONDS
#           (default 3: 30 frames each, 640x360, with videos), against one `mot3d render
#           --sequences all` process;
#   track+eval: examples/slurm/track_eval_dataset.sh on the KITTI train split of ../shared (all
#           classes, evaluated by the merge job), against one `mot3d track --jobs 1` and one
#           `mot3d eval`; left out when ../shared is absent.
#   Each array's time runs from the submission to the end of its merge job; the merged output
#   is checked byte for byte against the single process's.
set -euo pipefail
build=build
sizes="2 4 8"
seconds=3
while getopts "b:p:t:" opt; do case $opt in b) build=$OPTARG ;; p) sizes=$OPTARG ;; t) seconds=$OPTARG ;; *) exit 1 ;; esac; done
root=$(cd "$(dirname "$0")/.." && pwd)
case $build in /*) bin=$build/mot3d ;; *) bin=$root/$build/mot3d ;; esac
[ -x "$bin" ] || { echo "slurm_array: $bin not found (build the mot3d target)" >&2; exit 1; }
kitti=${MOT3D_SHARED:-$root/../shared}/data/kitti
work=$(mktemp -d)
trap 'bash "$root/scripts/slurm-local.sh" stop "$work/slurm" > /dev/null 2>&1 || true; rm -rf "$work"' EXIT
bash "$root/scripts/slurm-local.sh" start "$work/slurm" > /dev/null
export SLURM_CONF=$work/slurm/slurm.conf
cd "$work"
bash "$root/bench/sim_dataset.sh" -b "$(dirname "$bin")" -n 1 -c -t "$seconds" sim > /dev/null
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN {printf "%.1f", b - a}'; }
# Seconds from submitting EXAMPLE (env as given) to the end of its merge job.
array_seconds() {
  local t0 ids merge
  t0=$(now)
  ids=$(bash "$root/examples/slurm/$1" | sed -nE 's/.*array job ([0-9]+) .*merge job ([0-9]+).*/\1 \2/p')
  merge=${ids#* }
  while [ -n "$(squeue -h -j "$merge" -o %i 2> /dev/null)" ]; do sleep 0.05; done
  scontrol show job "$merge" | grep -q "JobState=COMPLETED" || { echo "slurm_array: merge job $merge failed" >&2; exit 1; }
  elapsed "$t0"
}
cores=$(nproc)
frames=$(find sim/velodyne -name '*.bin' | wc -l)
echo "| run | one process (s) | $(for n in $sizes; do printf '%s tasks (s) | ' "$n"; done)"
echo "| --- | ---: | $(for _ in $sizes; do printf -- '---: | '; done)"

"$bin" track --detections sim/detection --calib sim/calib --poses sim/poses --output states --export-states states/s \
  --quiet > /dev/null
t0=$(now)
"$bin" render --points sim/velodyne --tracks states/s --calib sim/calib --poses sim/poses --sequences all \
  --size 640x360 --output one/render --video one/render/video.mp4 --quiet
row="| render, 4 simulated sequences, $frames frames at 640x360 with videos | $(elapsed "$t0") |"
for n in $sizes; do
  t=$(DATA=$work/sim TRACKS=$work/states/s OUT=$work/r$n PARTS=$n RENDER_ARGS="--size 640x360" MOT3D=$bin \
    array_seconds render_dataset.sh)
  diff -r one/render "r$n/render" > /dev/null || { echo "slurm_array: render with $n tasks differs" >&2; exit 1; }
  row+=" $t |"
done
echo "$row"

if [ -d "$kitti/detection" ]; then
  t0=$(now)
  "$bin" track --detections "$kitti/detection" --calib "$kitti/calib" --category all --jobs 1 --output one/tracks \
    --quiet > /dev/null
  "$bin" eval --gt "$kitti/label_02" --results one/tracks --category all --json one/eval.json --no-per-sequence > /dev/null
  row="| track + eval, KITTI train split (10 sequences, all classes) | $(elapsed "$t0") |"
  for n in $sizes; do
    t=$(DATA=$kitti OUT=$work/t$n PARTS=$n MOT3D=$bin array_seconds track_eval_dataset.sh)
    diff -r one/tracks "t$n/tracks" > /dev/null && cmp -s one/eval.json "t$n/eval.json" ||
      { echo "slurm_array: track+eval with $n tasks differs" >&2; exit 1; }
    row+=" $t |"
  done
  echo "$row"
fi
echo
echo "$cores cores, one node; Slurm $(sinfo -V | awk '{print $2}'); each array task gets one core (--cpus-per-task=1)."
