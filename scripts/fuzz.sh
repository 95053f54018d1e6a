#!/usr/bin/env bash
# Builds the libFuzzer targets (clang-14, -DMOT3D_FUZZ=ON, ASan+UBSan) and runs each for
# a given time on a copy of its seed corpus under tests/fuzz/corpus/<target>/, then prints
# executions and findings per target. Crash inputs land in $out/<target>/crash-*.
# Usage: scripts/fuzz.sh [seconds per target, default 60] [target ...]
# Env: FUZZ_NO_BUILD=1 (run what is built), FUZZ_OUT (findings, default build-fuzz/findings),
#      FUZZ_TMP (inputs written as files, default /dev/shm), FUZZ_MAX_LEN (bytes, default 65536;
#      smaller inputs run faster, every seed corpus file is under 16384)
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-60}"
shift || true
build=build-fuzz
out="${FUZZ_OUT:-$build/findings}"
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for d in tests/fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi
if [[ -z "${FUZZ_NO_BUILD:-}" ]]; then  # FUZZ_NO_BUILD=1: run what is already built
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOT3D_FUZZ=ON \
    -DMOT3D_BUILD_TESTS=OFF -DMOT3D_BUILD_BENCH=OFF > "$build.cmake.log"
  cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]/#/fuzz_}"
fi
bin="$PWD/$build/tests/fuzz"
printf '%-16s %12s %10s %8s\n' target executions exec/s findings
for t in "${targets[@]}"; do
  mkdir -p "$out/$t/corpus"
  cp -n tests/fuzz/corpus/"$t"/* "$out/$t/corpus/" 2>/dev/null || true
  log="$out/$t/fuzz.log"
  # -rss_limit_mb / -malloc_limit_mb: an allocation sized by the input is a finding too.
  (cd "$out/$t" && TMPDIR="${FUZZ_TMP:-/dev/shm}" "$bin/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
     -malloc_limit_mb=1024 -max_len="${FUZZ_MAX_LEN:-65536}" -print_final_stats=1 corpus > fuzz.log 2>&1) || true
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  findings=$(find "$out/$t" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  printf '%-16s %12s %10s %8s\n' "$t" "${execs:-0}" "${rate:-0}" "$findings"
done
