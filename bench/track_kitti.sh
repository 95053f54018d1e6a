#!/usr/bin/env bash
# Times `mot3d track` over the 10 KITTI train sequences per class (median of N runs)
# and prints a markdown table. Usage: bench/track_kitti.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}; runs=${2:-5}
root=$(cd "$(dirname "$0")/.." && pwd)
data=${MOT3D_SHARED:-$root/../shared}/data/kitti
[ -d "$data/detection" ] || { echo "skipped: no KITTI data at $data"; exit 0; }
out=$(mktemp -d)
echo "| class | frames | median wall s | frames/s | jobs |"
echo "|---|---:|---:|---:|---:|"
for c in Car Pedestrian Cyclist all; do
  for j in 1; do
    times=()
    for r in $(seq "$runs"); do
      s=$(date +%s.%N)
      "$root/$build/mot3d" track --detections "$data/detection" --calib "$data/calib" --category "$c" \
        --output "$out/$c" --quiet --jobs "$j" > /dev/null
      e=$(date +%s.%N); times+=("$(echo "$e - $s" | bc)")
    done
    med=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
    printf '| %s | 4100 | %.3f | %.0f | %s |\n' "$c" "$med" "$(echo "4100 / $med" | bc -l)" "$j"
  done
done
rm -rf "$out"
