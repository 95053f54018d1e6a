#!/usr/bin/env bash
# Start-up cost of the CLI: median wall time of `mot3d track --help` (the executable alone,
# no VTK/PCL/OSMesa) against `mot3d render --help` (which loads the visual plugin), N runs
# each, interleaved so that machine noise hits both alike. Usage: bench/cli_startup.sh [BUILD] [N]
set -euo pipefail
build=${1:-build}
n=${2:-31}
bin="$build/mot3d"
[ -x "$bin" ] || { echo "cli_startup: $bin not found (build first)" >&2; exit 1; }
run_ms() {  # wall milliseconds of one run of "$@"
  local t0 t1
  t0=$(date +%s%N); "$@" > /dev/null; t1=$(date +%s%N)
  echo $(( (t1 - t0) / 1000 ))
}
a=(); b=()
for _ in $(seq "$n"); do
  a+=("$(run_ms "$bin" track --help)")
  b+=("$(run_ms "$bin" render --help)")
done
median() { printf '%s\n' "$@" | sort -n | awk '{v[NR]=$1} END {printf "%.1f", v[int((NR+1)/2)]/1000}'; }
libs_exe=$(ldd "$bin" | wc -l)
libs_plugin=$(ldd "$build/libmot3d_visual.so" 2>/dev/null | wc -l || echo 0)
echo "| command | median wall (ms), $n runs | shared libraries loaded |"
echo "|---|---:|---:|"
echo "| \`mot3d track --help\` | $(median "${a[@]}") | $libs_exe |"
echo "| \`mot3d render --help\` (loads libmot3d_visual.so) | $(median "${b[@]}") | $((libs_exe + libs_plugin)) (at most) |"
