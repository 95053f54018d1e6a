#!/usr/bin/env bash
# Position error of a detector against the ground truth, per class: what a filter's measurement
# noise R would be if it were the detector's.
#
# Usage: bench/detection_noise.sh [DATA]   (default: ../shared/data/kitti)
#   DATA in the KITTI layout: label_02/SSSS.txt and detection/<name>_<Class>/SSSS.txt.
#   Env: MAX_M=1.0 (a detection counts if its centre is within MAX_M metres of a ground-truth box
#        of its class in the bird's-eye view; the nearest one is its match)
#
# Prints per class and camera axis (x lateral, z depth, y height, metres) the number of matched
# detections, the mean error (bias) and its standard deviation. Errors beyond MAX_M (misplaced
# or false detections) are not noise a filter can model and are left out.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
data=${1:-$root/../shared/data/kitti}
max_m=${MAX_M:-1.0}
[ -d "$data/label_02" ] && [ -d "$data/detection" ] || { echo "skipped: no label_02/ and detection/ under $data"; exit 0; }
echo "Detections within $max_m m of a ground-truth box of their class, $data"
echo
echo "| class | matched | x bias | x sd | z bias | z sd | y bias | y sd |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for cls in Car Pedestrian Cyclist; do
  dir=$(find "$data/detection" -maxdepth 1 -type d -name "*_$cls" | head -n 1)
  [ -n "$dir" ] || continue
  for det in "$dir"/[0-9][0-9][0-9][0-9].txt; do
    gt="$data/label_02/$(basename "$det")"
    [ -f "$gt" ] || continue
    # Ground truth: frame type x y z (label_02 fields 1, 3, 14-16); detections: frame x y z
    # (fields 1, 11-13, comma-separated). One output line per matched detection: dx dz dy.
    awk -v cls="$cls" -v max_m="$max_m" '
      FNR == NR { if ($3 == cls) { n[$1]++; gx[$1, n[$1]] = $14; gy[$1, n[$1]] = $15; gz[$1, n[$1]] = $16 }; next }
      { split($0, f, ","); fr = f[1]; best = -1
        for (i = 1; i <= n[fr]; ++i) {
          d = (f[11] - gx[fr, i]) ^ 2 + (f[13] - gz[fr, i]) ^ 2
          if (best < 0 || d < best) { best = d; bi = i }
        }
        if (best >= 0 && best <= max_m * max_m)
          print f[11] - gx[fr, bi], f[13] - gz[fr, bi], f[12] - gy[fr, bi] }' "$gt" "$det"
  done | awk -v cls="$cls" '
    { for (a = 1; a <= 3; ++a) { s[a] += $a; q[a] += $a * $a }; ++m }
    END { if (m == 0) exit
      printf "| %s | %d", cls, m
      for (a = 1; a <= 3; ++a) { mu = s[a] / m; v = q[a] / m - mu * mu; printf " | %+.3f | %.3f", mu, sqrt(v > 0 ? v : 0) }
      printf " |\n" }'
done
