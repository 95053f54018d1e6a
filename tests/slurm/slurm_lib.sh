# Sourced by the Slurm tests: a one-node cluster (scripts/slurm-local.sh) in a temporary folder,
# stopped on exit, and helpers to wait for jobs and read their states. Exit status 77 (ctest's
# SKIP_RETURN_CODE) when Slurm is not installed or cannot start here.
# Needs: $src (the repository), $bin (mot3d).
work=$(mktemp -d)
cleanup() {
  bash "$src/scripts/slurm-local.sh" stop "$work/slurm" > /dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
start_slurm() {
  local rc=0
  bash "$src/scripts/slurm-local.sh" start "$work/slurm" > "$work/slurm-start.log" 2>&1 || rc=$?
  if [ "$rc" -eq 2 ]; then
    echo "SKIP: no Slurm on this machine: $(tail -1 "$work/slurm-start.log") (scripts/install-deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
  [ "$rc" -eq 0 ] || { cat "$work/slurm-start.log"; fail "scripts/slurm-local.sh start failed"; }
  export SLURM_CONF=$work/slurm/slurm.conf
  if grep -q '^AccountingStorageType=accounting_storage/slurmdbd' "$SLURM_CONF"; then state_source=sacct; fi
}
# Until none of the jobs is pending or running (at most 240 s).
wait_jobs() {
  local ids
  ids=$(IFS=,; echo "$*")
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$ids" -o %i 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  squeue
  fail "jobs $ids did not finish in 240 s"
}
# JobState of a job or an array task (JOB_TASK): from sacct when the cluster has accounting
# (slurmdbd; the record may reach it a moment after the job ended), else from the controller.
state_source=scontrol
job_state() {
  local s
  if [ "$state_source" = sacct ]; then
    for _ in $(seq 50); do
      s=$(sacct -n -P -X -j "$1" --format=State 2> /dev/null | head -1 | awk '{print $1}')
      case $s in PENDING | RUNNING | "") sleep 0.2 ;; *) break ;; esac
    done
    echo "$s"
  else
    scontrol show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -1
  fi
}
job_reason() { scontrol show job "$1" | sed -n 's/.* Reason=\([A-Za-z_]*\).*/\1/p' | head -1; }
# The job IDs from an example's "... array job A (N tasks), merge job M -> ..." line.
job_ids() { sed -nE 's/.*array job ([0-9]+) .*merge job ([0-9]+).*/\1 \2/p' "$1"; }
# The simulated dataset: four sequences of 5 frames with clouds.
four_scenes=crosswalk,intersection,occlusion,street_drive  # the scenes these checks were written for
make_dataset() { bash "$src/bench/sim_dataset.sh" -b "$(dirname "$bin")" -s "$four_scenes" -n 1 -c -t 0.5 "$1" > /dev/null; }
