#!/usr/bin/env bash
# Marginal cost of a real 120k-point frame with tracks, both views, PNG + MP4 at 1280x720:
# `mot3d render` over the 22 real udacity frames against the same render of its first 2
# frames, (wall, CPU) difference / 20, median of REPEATS. "before" is the translucent ego
# roof (ego.opacity 0.85, the former look), "after" today's default; same binary, same run.
#   bench/render_speed.sh [BUILD_DIR] [REPEATS]
set -euo pipefail
build=${1:-build}
repeats=${2:-5}
here=$(cd "$(dirname "$0")/.." && pwd)
clouds=$here/../shared/data/lidar_pcd/udacity_data_1
[ -d "$clouds" ] || { echo "render_speed: $clouds not found (../shared/data)"; exit 1; }
mot3d=$(cd "$build" && pwd)/mot3d
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$mot3d" run --points "$clouds" --output "$work/run" --no-render --quiet
printf 'ego:\n  opacity: 0.85\n' > "$work/before.yaml"
printf 'ego:\n  opacity: 1.0\n' > "$work/after.yaml"

# wall and user+sys seconds of one render of frames FIRST:LAST
timed() {
  /usr/bin/time -f "%e %U %S" -o "$work/t" "$mot3d" render --points "$clouds" --tracks "$work/run/states" \
    --poses "$work/run/poses" --style "$work/$1.yaml" --frames "$2" --output "$work/out" --video "$work/out.mp4" --quiet
  awk '{printf "%s %.3f\n", $1, $2 + $3}' "$work/t"
}
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

printf '| style | marginal wall ms/frame | marginal CPU ms/frame |\n|---|---|---|\n'
for s in before after; do
  : > "$work/wall"; : > "$work/cpu"
  for _ in $(seq "$repeats"); do
    read -r w22 c22 < <(timed "$s" 0:21)
    read -r w2 c2 < <(timed "$s" 0:1)
    awk -v a="$w22" -v b="$w2" 'BEGIN {print (a - b) * 1000 / 20}' >> "$work/wall"
    awk -v a="$c22" -v b="$c2" 'BEGIN {print (a - b) * 1000 / 20}' >> "$work/cpu"
  done
  printf '| %s | %.1f | %.1f |\n' "$s" "$(median < "$work/wall")" "$(median < "$work/cpu")"
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
