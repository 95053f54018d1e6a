#!/usr/bin/env bash
# examples/slurm/ on a real one-node Slurm (scripts/slurm-local.sh), on four simulated
# sequences: the track+evaluate array (3 tasks) merges into the tracks and eval.json of one
# run, byte for byte; in the render array one task is killed (kill -9 of its process), Slurm
# reports it FAILED (sacct, or scontrol on a cluster without accounting) and the merge job
# never starts; the task resubmitted alone
# (sbatch --array=K) completes, and the merge after it gives one run's frames and videos. A
# merge job with a part missing fails with the merge's message and writes nothing.
# Skips (77) when Slurm is not installed. Usage: examples_test.sh MOT3D SOURCE_DIR
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
# shellcheck source=tests/slurm/slurm_lib.sh
source "$src/tests/slurm/slurm_lib.sh"
start_slurm
cd "$work"
make_dataset ds

# One machine, one process each: the references.
"$bin" track --detections ds/detection --calib ds/calib --poses ds/poses --category all --output one/tracks --quiet > /dev/null
"$bin" eval --gt ds/label_02 --results one/tracks --category all --json one/eval.json --no-per-sequence > /dev/null
"$bin" track --detections ds/detection --calib ds/calib --poses ds/poses --output states --export-states states/states \
  --quiet > /dev/null
"$bin" render --points ds/velodyne --tracks states/states --calib ds/calib --poses ds/poses --sequences all \
  --output one/render --video one/render/video.mp4 --size 160x90 --quiet

# Track and evaluate: 3 tasks, merged and evaluated by the dependent job.
DATA=$work/ds OUT=$work/te PARTS=3 MOT3D=$bin bash "$src/examples/slurm/track_eval_dataset.sh" > te.log
read -r array merge < <(job_ids te.log)
[ -n "${merge:-}" ] || { cat te.log; fail "track_eval_dataset.sh printed no job IDs"; }
wait_jobs "$array" "$merge"
for k in 0 1 2; do [ "$(job_state "${array}_$k")" = COMPLETED ] || fail "track task $k: $(job_state "${array}_$k")"; done
[ "$(job_state "$merge")" = COMPLETED ] || { cat slurm-*merge-"$merge".out; fail "track merge job: $(job_state "$merge")"; }
diff -r one/tracks te/tracks > /dev/null || fail "merged tracks differ from one run's"
cmp one/eval.json te/eval.json || fail "eval.json of the merged tracks differs from one run's"
echo "track+eval array: 3 tasks merged and evaluated, tracks and eval.json equal to one run's"

# Render, with task 1 hanging until it is killed.
cat > hang-mot3d << WRAP
#!/usr/bin/env bash
if [ "\$SLURM_ARRAY_TASK_ID" = 1 ] && [ -e $work/hang ]; then echo \$\$ > $work/hung.pid; exec sleep 300; fi
exec "$bin" "\$@"
WRAP
chmod +x hang-mot3d
touch hang
export DATA=$work/ds TRACKS=$work/states/states OUT=$work/r PARTS=3 RENDER_ARGS="--size 160x90"
MOT3D=$work/hang-mot3d bash "$src/examples/slurm/render_dataset.sh" > r.log
read -r array merge < <(job_ids r.log)
[ -n "${merge:-}" ] || { cat r.log; fail "render_dataset.sh printed no job IDs"; }
for _ in $(seq 300); do [ -s hung.pid ] && break; sleep 0.2; done
[ -s hung.pid ] || fail "render task 1 never started"
kill -9 "$(cat hung.pid)"
wait_jobs "$array"
[ "$(job_state "${array}_1")" = FAILED ] || fail "the killed task is reported $(job_state "${array}_1") by $state_source, not FAILED"
[ "$(job_state "${array}_0")" = COMPLETED ] && [ "$(job_state "${array}_2")" = COMPLETED ] || fail "render tasks 0, 2 did not complete"
[ "$(job_state "$merge")" = PENDING ] && [ "$(job_reason "$merge")" = DependencyNeverSatisfied ] ||
  fail "merge job after a failed task: $(job_state "$merge") $(job_reason "$merge")"
[ ! -e r/render ] || fail "something merged although a task failed"
echo "render array: killed task 1 reported FAILED ($state_source); the merge job waits (DependencyNeverSatisfied)"
scancel "$merge"
rm hang
# The failed task alone, then the merge after it.
again=$(MOT3D=$bin sbatch --parsable --array=1 "$src/examples/slurm/render_dataset.sh")
merge2=$(MOT3D=$bin sbatch --parsable --dependency="afterok:$again" --wrap "bash $src/examples/slurm/render_dataset.sh merge")
wait_jobs "$again" "$merge2"
[ "$(job_state "${again}_1")" = COMPLETED ] || fail "resubmitted task 1: $(job_state "${again}_1")"
[ "$(job_state "$merge2")" = COMPLETED ] || { cat "slurm-$merge2.out"; fail "render merge job: $(job_state "$merge2")"; }
diff -r one/render r/render > /dev/null || fail "merged render differs from one run's"
[ -f r/render/video-0003.mp4 ] || fail "no video-0003.mp4 merged"
echo "render array: task 1 resubmitted alone, merged frames and videos equal to one run's"

# A merge job with a part missing fails, and writes nothing.
rm -rf r/parts/2
bad=$(MOT3D=$bin OUT=$work/r2 sbatch --parsable --wrap "$bin merge --output $work/r2/render $work/r/parts/0 $work/r/parts/1")
wait_jobs "$bad"
[ "$(job_state "$bad")" = FAILED ] || fail "merge with a part missing: $(job_state "$bad")"
grep -qF "1 of 3 parts missing (shard 2 of 3)" "slurm-$bad.out" || { cat "slurm-$bad.out"; fail "no missing-part message"; }
[ ! -e r2/render ] || fail "a refused merge wrote r2/render"
echo "merge job with part 2 of 3 missing: FAILED, 'parts missing' reported, nothing written"
