#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (+ float-cast-overflow), in its own build folder. Any sanitizer report fails the test
# that triggered it. Usage: scripts/sanitize.sh [ctest -R pattern] [extra cmake options]
set -euo pipefail
cd "$(dirname "$0")/.."
pattern="${1:-}"
shift || true
build=build-sanitize
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMOT3D_SANITIZE=ON -DMOT3D_BUILD_BENCH=OFF "$@"
cmake --build "$build" -j"${JOBS:-2}"
# Leaks inside the system's GL/VTK/PCL/fontconfig libraries are theirs, not ours.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
# intercept_tls_get_addr=0: GCC 12's LeakSanitizer misreads glibc 2.36's dynamic-TLS vector
# and its tracer dies at exit ("Tracer caught signal 11", "DTLS 8 at 0x1bff-...") when the
# address layout is fixed, as it is for children of a sanitized test; docs/robustness.md.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
if [[ -n "$pattern" ]]; then
  ctest --test-dir "$build" --output-on-failure -R "$pattern"
else
  ctest --test-dir "$build" --output-on-failure
fi
