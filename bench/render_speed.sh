#!/usr/bin/env bash
# Marginal cost of a real 120k-point frame with tracks, both views, PNG + MP4 at 1280x720:
# `mot3d render` over the 22 real udacity frames against the same render of its first 2
# frames, (wall, CPU) difference / 20, median of REPEATS; the variants take turns within
# each repeat, so that a change in the machine's load falls on all of them alike.
#   bench/render_speed.sh [BUILD_DIR] [REPEATS] [BASELINE_BUILD_DIR]
# Rows: BUILD_DIR with the translucent ego roof (ego.opacity 0.85, the former look),
# BASELINE_BUILD_DIR (another build of mot3d, e.g. an earlier commit) if given, and
# BUILD_DIR with its default style.
set -euo pipefail
build=${1:-build}
repeats=${2:-5}
baseline=${3:-}
here=$(cd "$(dirname "$0")/.." && pwd)
clouds=$here/../shared/data/lidar_pcd/udacity_data_1
[ -d "$clouds" ] || { echo "render_speed: $clouds not found (../shared/data)"; exit 1; }
mot3d=$(cd "$build" && pwd)/mot3d
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$mot3d" run --points "$clouds" --output "$work/run" --no-render --quiet
printf 'ego:\n  opacity: 0.85\n' > "$work/translucent.yaml"
printf 'ego:\n  opacity: 1.0\n' > "$work/default.yaml"

labels=("translucent ego roof, this build" "default style, this build")
bins=("$mot3d" "$mot3d")
styles=(translucent default)
if [ -n "$baseline" ]; then
  labels=("${labels[0]}" "default style, baseline build" "${labels[1]}")
  bins=("$mot3d" "$(cd "$baseline" && pwd)/mot3d" "$mot3d")
  styles=(translucent default default)
fi

# wall and user+sys seconds of one render of frames FIRST:LAST
timed() {
  /usr/bin/time -f "%e %U %S" -o "$work/t" "$1" render --points "$clouds" --tracks "$work/run/states" \
    --poses "$work/run/poses" --style "$work/$2.yaml" --frames "$3" --output "$work/out" --video "$work/out.mp4" --quiet
  awk '{printf "%s %.3f\n", $1, $2 + $3}' "$work/t"
}
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

for _ in $(seq "$repeats"); do
  for k in "${!bins[@]}"; do
    read -r w22 c22 < <(timed "${bins[$k]}" "${styles[$k]}" 0:21)
    read -r w2 c2 < <(timed "${bins[$k]}" "${styles[$k]}" 0:1)
    awk -v a="$w22" -v b="$w2" 'BEGIN {print (a - b) * 1000 / 20}' >> "$work/wall$k"
    awk -v a="$c22" -v b="$c2" 'BEGIN {print (a - b) * 1000 / 20}' >> "$work/cpu$k"
  done
done
printf '| variant | marginal wall ms/frame | marginal CPU ms/frame |\n|---|---|---|\n'
for k in "${!bins[@]}"; do
  printf '| %s | %.1f | %.1f |\n' "${labels[$k]}" "$(median < "$work/wall$k")" "$(median < "$work/cpu$k")"
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
