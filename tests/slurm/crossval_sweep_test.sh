#!/usr/bin/env bash
# examples/slurm/crossval_sweep.sh on a real one-node Slurm (scripts/slurm-local.sh): a sweep
# of two candidates over four simulated sequences in 3 array tasks, merged by the dependent
# job, gives the report of one `mot3d crossval` run, byte for byte. Skips (77) when
# `mot3d crossval` is not in this build or Slurm is not installed.
# Usage: crossval_sweep_test.sh MOT3D SOURCE_DIR
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
if ! "$bin" --help | grep -qE '^ +crossval +'; then
  echo "SKIP: this mot3d has no crossval command, which examples/slurm/crossval_sweep.sh runs"
  exit 77
fi
# shellcheck source=tests/slurm/slurm_lib.sh
source "$src/tests/slurm/slurm_lib.sh"
start_slurm
cd "$work"
make_dataset ds
args="--candidate seed=preset:seed --candidate kitti=preset:kitti --cells Car@0.25,Pedestrian@0.25 --resamples 200"
# shellcheck disable=SC2086
"$bin" crossval --data ds $args --output one.json --quiet > /dev/null
DATA=$work/ds OUT=$work/cv PARTS=3 CROSSVAL_ARGS=$args MOT3D=$bin bash "$src/examples/slurm/crossval_sweep.sh" > cv.log
read -r array merge < <(job_ids cv.log)
[ -n "${merge:-}" ] || { cat cv.log; fail "crossval_sweep.sh printed no job IDs"; }
wait_jobs "$array" "$merge"
for k in 0 1 2; do [ "$(job_state "${array}_$k")" = COMPLETED ] || fail "crossval task $k: $(job_state "${array}_$k")"; done
[ "$(job_state "$merge")" = COMPLETED ] || { cat slurm-*merge-"$merge".out; fail "crossval merge job: $(job_state "$merge")"; }
cmp one.json cv/crossval.json || fail "the merged crossval report differs from one run's"
echo "crossval sweep: 3 array tasks merged by the dependent job into one run's report"
