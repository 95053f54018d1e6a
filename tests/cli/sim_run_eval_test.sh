#!/usr/bin/env bash
# bench/sim_run_eval.sh on a few frames of one scene: a table row per scene with a cell per
# class, the region's and the unfiltered sAMOTA, and the odometry's largest error; a missing
# scenario is refused.
# Usage: sim_run_eval_test.sh MOT3D_BINARY SOURCE_DIR
set -euo pipefail
mot3d=$1 src=$2
command -v python3 >/dev/null || { echo "skipped: no python3"; exit 77; }
out=$(MOT3D="$mot3d" FRAMES=6 bash "$src/bench/sim_run_eval.sh" "$src/examples/scenarios/occlusion.yaml")
echo "$out"
# The standing ego sees the parked and passing cars from frame 0: a number in both halves;
# then the odometry's largest error, which for a standing ego is under a decimetre.
grep -qE '^\| occlusion \| [0-9.]+ / [0-9.]+ \| – \(0 FP\) / – \| – \(0 FP\) / – \| 0\.0[0-9]+ \|$' <<<"$out" \
  || { echo "FAIL: no occlusion row with a Car score and the odometry's error"; exit 1; }
grep -q '^| \*\*mean (region)\*\* | \*\*' <<<"$out" || { echo "FAIL: no mean row"; exit 1; }
err=$(mktemp)
trap 'rm -f "$err"' EXIT
if MOT3D="$mot3d" bash "$src/bench/sim_run_eval.sh" /nonexistent.yaml 2>"$err"; then
  echo "FAIL: a missing scenario was accepted"; exit 1
fi
grep -q 'nonexistent.yaml: no such scenario' "$err" || { echo "FAIL: no clear error"; cat "$err"; exit 1; }
echo PASS
