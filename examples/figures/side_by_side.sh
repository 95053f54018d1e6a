#!/usr/bin/env bash
# Makes the data of side_by_side.yaml (the simulated crosswalk, tracked with the `ground`
# and the `seed` presets) and builds the figure: output/figures/side_by_side.{pdf,png}.
#   examples/figures/side_by_side.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
mot3d=$(cd "${1:-$root/build}" && pwd)/mot3d
out=$root/output/figures/crosswalk
d=$out/data
"$mot3d" simulate --scenario "$root/examples/scenarios/crosswalk.yaml" --output "$d" --quiet
for preset in ground seed; do
  "$mot3d" track --detections "$d/detection" --calib "$d/calib" --poses "$d/poses" --preset "$preset" \
    --output "$out/$preset-results" --export-states "$out/$preset" --quiet
done
"$mot3d" figure "$root/examples/figures/side_by_side.yaml" --output "$root/output/figures/side_by_side"
