#!/usr/bin/env bash
# The simulator scenes as one KITTI-layout dataset, so tracker settings can be cross-validated on
# them with `mot3d crossval --data DIR ...` exactly as on the KITTI train split.
#
# Usage: bench/sim_dataset.sh [-b BUILD_DIR] [-n SEEDS] [-c] [-t SECONDS] [-s NAME,NAME...] DIR
#   Every examples/scenarios/*.yaml (or those named by -s, without .yaml) is simulated (no point
#   clouds) with SEEDS seeds (default 5: the scenario's own seed and the next ones), each run one sequence: scene k (sorted by name),
#   seed j -> sequence k*SEEDS + j (four digits). DIR gets label_02/, detection/sim_<Class>/,
#   calib/, poses/ and scenes.txt (sequence, scenario, seed). DIR must not exist.
#   -c also writes the point clouds (velodyne/SSSS/NNNNNN.bin); -t cuts every scenario to its
#   first SECONDS (short datasets for tests).
set -euo pipefail
build=build
seeds=5
clouds=--no-clouds
seconds=
only=
while getopts "b:n:ct:s:" opt; do
  case $opt in b) build=$OPTARG ;; n) seeds=$OPTARG ;; c) clouds= ;; t) seconds=$OPTARG ;; s) only=,$OPTARG, ;; *) exit 1 ;; esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { sed -n '2,13p' "$0" >&2; exit 1; }
root=$(cd "$(dirname "$0")/.." && pwd)
case $build in /*) bin=$build/mot3d ;; *) bin=$root/$build/mot3d ;; esac
out=$1
[ -x "$bin" ] || { echo "sim_dataset: $bin not found (build the mot3d target)" >&2; exit 1; }
[ ! -e "$out" ] || { echo "sim_dataset: $out exists" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/ds"/{label_02,calib,poses,detection/sim_Car,detection/sim_Pedestrian,detection/sim_Cyclist}
k=0
for scene in "$root"/examples/scenarios/*.yaml; do
  case $only in "" | *",$(basename "$scene" .yaml),"*) ;; *) continue ;; esac
  base=$(awk '$1 == "seed:" {print $2; exit}' "$scene")
  if [ -n "$seconds" ]; then
    sed "s/^duration_s:.*/duration_s: $seconds/" "$scene" > "$work/scene.yaml"
    scene_file=$work/scene.yaml
  else
    scene_file=$scene
  fi
  for j in $(seq 0 $((seeds - 1))); do
    seq=$(printf '%04d' $((k * seeds + j)))
    seed=$((base + j))
    "$bin" simulate --scenario "$scene_file" --seed "$seed" --sequence "$seq" $clouds --quiet --output "$work/$seq"
    for d in label_02 calib poses detection/sim_Car detection/sim_Pedestrian detection/sim_Cyclist; do
      cp "$work/$seq/$d/$seq.txt" "$work/ds/$d/"
    done
    if [ -z "$clouds" ]; then mkdir -p "$work/ds/velodyne" && mv "$work/$seq/velodyne/$seq" "$work/ds/velodyne/"; fi
    printf '%s %s %s\n' "$seq" "$(basename "$scene" .yaml)" "$seed" >> "$work/ds/scenes.txt"
  done
  k=$((k + 1))
done
mv "$work/ds" "$out"
