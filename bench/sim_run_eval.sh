#!/usr/bin/env bash
# `mot3d run` from the raw clouds on every simulator scene, scored by `mot3d eval`: tracking
# sAMOTA per class within a region (the measure of docs/detect.md's goal) and unfiltered.
#
# Usage: bench/sim_run_eval.sh [SCENARIO.yaml ...]   (default: examples/scenarios/*.yaml)
#   Needs python3 (reads `mot3d eval --json`).
#   Env: MOT3D=build/mot3d   FRAMES=80 (frames 0..FRAMES-1 of each scene, the scene's own seed)
#        MAX_RANGE_M=40  MAX_OCCLUSION=1  MAX_BEARING_DEG=45 (the region: `mot3d eval --max-range
#        --max-occlusion --max-bearing`; 45: the simulator's camera, whose 90 degree view is the
#        only one labelled, while `mot3d run` tracks all around; 0: no bearing limit)
#        IOU=0.25  RUN_ARGS="" (extra `mot3d run` arguments, e.g. "--config FILE")
#        DRIFT=0 (1: the reference's re-averaged track scores, which drift and can drop a track
#        below its own threshold, docs/eval.md; the counted cars of a scene here are one to a
#        few tracks, so that drift alone halves sAMOTA on some: crowded crossing 0.975 -> 0.500)
#
# Prints a markdown table: per scene and class, sAMOTA in the region / unfiltered; "–" where
# the region holds no counted object of the class (then its false positives in brackets); and
# the odometry's largest position error against the simulator's poses (metres, in the first
# pose's frame). The last row is the mean over the scenes where the class is counted. Each scene is simulated into
# a temporary folder (about 125 MB for 80 frames), run, scored and removed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
mot3d=${MOT3D:-$root/build/mot3d}
frames=${FRAMES:-80}
range=${MAX_RANGE_M:-40}
occ=${MAX_OCCLUSION:-1}
bearing=${MAX_BEARING_DEG:-45}
iou=${IOU:-0.25}
drift=${DRIFT:-0}
[ -x "$mot3d" ] || { echo "sim_run_eval.sh: $mot3d not built (cmake --build build --target mot3d)" >&2; exit 1; }
if [ $# -eq 0 ]; then set -- "$root"/examples/scenarios/*.yaml; fi
for s in "$@"; do [ -f "$s" ] || { echo "sim_run_eval.sh: $s: no such scenario" >&2; exit 1; }; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Prints "class sAMOTA FP" per class from `mot3d eval --json`, sAMOTA "-" when the class has
# no counted ground truth (then sAMOTA is undefined).
score() {
  local avg=(--no-drift)
  [ "$drift" = 1 ] && avg=()
  "$mot3d" eval --gt "$tmp/sim/label_02" --results "$tmp/run/tracks" --category all --iou "$iou" \
    --quiet --json "$tmp/eval.json" "${avg[@]}" "$@"
  python3 -c '
import json, sys
for c in json.load(open(sys.argv[1]))["classes"]:
    counted = c["details"]["GT_counted"] > 0
    print(c["class"].capitalize(), "%.3f" % c["sAMOTA"] if counted else "-", c["FP"])' "$tmp/eval.json"
}

echo "\`mot3d run\` on the simulator scenes, frames 0-$((frames - 1)), IoU $iou: sAMOTA within ${range} m, occlusion <= $occ and ${bearing} degrees of the camera's axis (0: any) / unfiltered; track scores $([ "$drift" = 1 ] && echo "re-averaged as the reference (drift)" || echo "averaged once (--no-drift)")"
echo
echo "| scene | Car | Pedestrian | Cyclist | odometry, largest error (m) |"
echo "|---|---|---|---|---|"
declare -A sum count
for scenario in "$@"; do
  name=$(basename "$scenario" .yaml)
  rm -rf "$tmp/sim" "$tmp/run"
  "$mot3d" simulate --scenario "$scenario" --output "$tmp/sim" --quiet
  # Keep the first FRAMES frames: clouds and labels alike.
  find "$tmp/sim/velodyne/0000" -name '*.bin' | while read -r f; do
    n=$(basename "$f" .bin); [ $((10#$n)) -lt "$frames" ] || rm -f "$f"
  done
  awk -v n="$frames" '$1 < n' "$tmp/sim/label_02/0000.txt" >"$tmp/labels" && mv "$tmp/labels" "$tmp/sim/label_02/0000.txt"
  # shellcheck disable=SC2086
  "$mot3d" run --points "$tmp/sim/velodyne/0000" --calib "$tmp/sim/calib" --output "$tmp/run" --no-render --quiet ${RUN_ARGS:-}
  region=(--max-range "$range" --max-occlusion "$occ")
  [ "$bearing" = 0 ] || region+=(--max-bearing "$bearing")
  near=$(score "${region[@]}")
  all=$(score)
  row="| $name |"
  for cls in Car Pedestrian Cyclist; do
    read -r _ n fp < <(grep "^$cls " <<<"$near")
    read -r _ a _ < <(grep "^$cls " <<<"$all")
    if [ "$n" = "-" ]; then cell="– ($fp FP)"; else
      cell="$n"; sum[$cls]=$(awk -v s="${sum[$cls]:-0}" -v v="$n" 'BEGIN { print s + v }'); count[$cls]=$((${count[$cls]:-0} + 1)); fi
    [ "$a" = "-" ] && a="–"
    row="$row $cell / $a |"
  done
  odo=$(python3 -c '
import math, sys
def load(f): return [tuple(map(float, l.split()[2:6])) for l in open(f) if not l.startswith("#")]
run, sim = load(sys.argv[1]), load(sys.argv[2])
o = sim[0]; c, s = math.cos(-o[3]), math.sin(-o[3])
def rel(p): return (c * (p[0] - o[0]) - s * (p[1] - o[1]), s * (p[0] - o[0]) + c * (p[1] - o[1]))
print("%.3f" % max(math.hypot(r[0] - t[0], r[1] - t[1]) for r, t in zip(run, map(rel, sim))))' "$tmp/run/poses/0000.txt" "$tmp/sim/poses/0000.txt")
  echo "$row $odo |"
done
row="| **mean (region)** |"
for cls in Car Pedestrian Cyclist; do
  row="$row $(awk -v s="${sum[$cls]:-0}" -v c="${count[$cls]:-0}" 'BEGIN { if (c) printf "**%.3f** (%d scenes)", s / c, c; else print "–" }') |"
done
echo "$row |"
