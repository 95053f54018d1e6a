#!/usr/bin/env bash
# `mot3d run` reads each cloud once and none of its own outputs: traced with strace on a
# simulated drive (25 frames, rendered). The only allowed read under OUT is libavformat's
# faststart pass over the MP4 it is writing.
set -euo pipefail
# LeakSanitizer cannot run under ptrace: in a sanitized build the traced run checks no leaks.
mot3d=$1
command -v strace > /dev/null || { echo "strace is not installed (scripts/install-deps.sh installs it)"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$mot3d" simulate --scenario "$(dirname "$0")/../../examples/scenarios/street_drive.yaml" --output "$dir/sim" --quiet
mkdir -p "$dir/clouds"
for f in $(ls "$dir/sim/velodyne/0000" | head -25); do cp "$dir/sim/velodyne/0000/$f" "$dir/clouds/"; done
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -qq -e trace=openat -o "$dir/trace" "$mot3d" run --points "$dir/clouds" --calib "$dir/sim/calib" --output "$dir/out" --quiet
opened=$(grep -o "\"$dir/clouds/[0-9]*\.bin\"" "$dir/trace" | sort | uniq -c)
n=$(echo "$opened" | wc -l)
twice=$(echo "$opened" | awk '$1 > 1' | wc -l)
own=$(grep "\"$dir/out/" "$dir/trace" | grep -v -e O_WRONLY -e O_RDWR -e O_DIRECTORY -e '\.mp4\.tmp\.' || true)
echo "clouds opened: $n of 25, opened more than once: $twice"
[ "$n" -eq 25 ] || { echo "FAIL: expected 25 clouds opened"; exit 1; }
[ "$twice" -eq 0 ] || { echo "FAIL: clouds read more than once:"; echo "$opened" | awk '$1 > 1'; exit 1; }
[ -z "$own" ] || { echo "FAIL: run read its own outputs:"; echo "$own"; exit 1; }
echo "no read of its own outputs"
