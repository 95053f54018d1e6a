#!/usr/bin/env bash
# A one-node Slurm cluster on this machine (slurmctld + slurmd + munged), configured entirely
# inside one folder, for the tests of examples/slurm/ and for trying them by hand:
#
#   scripts/slurm-local.sh start DIR   # writes DIR/slurm.conf, cgroup.conf, a munge key; starts
#                                      # munged, slurmctld and slurmd; waits until the node is idle
#   export SLURM_CONF=DIR/slurm.conf   # then sbatch, squeue, scontrol ... talk to it
#   scripts/slurm-local.sh stop DIR    # stops the three daemons and removes DIR
#
# Needs Debian's slurm-wlm and munge (scripts/install-deps.sh) and root (the daemons and the
# jobs run as root here). With slurmdbd and mariadb-server installed too, it also starts a
# MariaDB server (DIR/db) and slurmdbd, so that `sacct` reports job states; without them, states
# come from `scontrol show job` (kept an hour, MinJobAge) and the job completion log
# DIR/log/jobcomp.txt. Exit status 2: Slurm is not installed or cannot run on this machine (the
# tests skip then). Ports are picked free, so several clusters can run side by side.
set -euo pipefail
usage() { sed -n '2,16p' "$0" >&2; exit 1; }
[ $# -eq 2 ] || usage
action=$1
dir=$2

stop() {
  # This cluster's jobs first (their steps end with them), then the daemons.
  if [ -f "$dir/slurm.conf" ] && [ -f "$dir/slurmctld.pid" ]; then
    SLURM_CONF=$dir/slurm.conf scancel --quiet --user="$(id -un)" 2> /dev/null || true
    for _ in $(seq 50); do
      [ -z "$(SLURM_CONF=$dir/slurm.conf squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.2
    done
  fi
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/slurmdbd.pid" "$dir/db/mariadbd.pid" \
                 "$dir/munge/munged.pid"; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  rm -rf "$dir"
}

unavailable() { echo "slurm-local: $*" >&2; exit 2; }

start() {
  for c in slurmctld slurmd munged sbatch scontrol sinfo; do
    command -v "$c" > /dev/null || unavailable "$c not found (install slurm-wlm and munge: scripts/install-deps.sh)"
  done
  [ "$(id -u)" -eq 0 ] || unavailable "the one-node cluster runs its daemons as root; run as root"
  [ ! -e "$dir" ] || { echo "slurm-local: $dir exists" >&2; exit 1; }
  mkdir -p "$dir"/{state,spool,log,munge}
  dir=$(cd "$dir" && pwd)
  chmod 700 "$dir/munge"
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chmod 400 "$dir/munge/munge.key"
  munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" --pid-file="$dir/munge/munged.pid" \
         --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --force 2> "$dir/log/munged.err" ||
    { cat "$dir/log/munged.err" >&2; unavailable "munged did not start"; }
  read -r ctl_port node_port dbd_port db_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(4)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
  export SLURM_CONF=$dir/slurm.conf
  accounting="AccountingStorageType=accounting_storage/none"
  if command -v slurmdbd > /dev/null && command -v mariadbd > /dev/null && command -v mariadb-install-db > /dev/null; then
    start_accounting
    accounting="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$dbd_port
AccountingStoragePass=$dir/munge/munge.socket"
  fi
  cpus=$(nproc)
  memory_mb=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
  cat > "$dir/slurm.conf" << CONF
ClusterName=mot3d-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
# No cgroups: processes are tracked by their parent IDs, tasks are not pinned.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
$accounting
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MinJobAge=3600
KillWait=5
SlurmdTimeout=60
InactiveLimit=0
NodeName=mot3d-node NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=local Nodes=mot3d-node Default=YES MaxTime=INFINITE State=UP
CONF
  cat > "$dir/cgroup.conf" << CONF
# Read by slurmd when a cgroup plugin is in use; this cluster uses none (slurm.conf).
CgroupPlugin=autodetect
ConstrainCores=no
ConstrainRAMSpace=no
CONF
  slurmctld -f "$SLURM_CONF" -i 2> "$dir/log/slurmctld.err" ||
    { cat "$dir/log/slurmctld.err" >&2; stop; unavailable "slurmctld did not start"; }
  slurmd -f "$SLURM_CONF" -N mot3d-node 2> "$dir/log/slurmd.err" ||
    { cat "$dir/log/slurmd.err" >&2; stop; unavailable "slurmd did not start"; }
  for _ in $(seq 150); do
    state=$(sinfo -h -N -n mot3d-node -o %t 2> /dev/null || true)
    if [ "$state" = idle ]; then
      echo "slurm-local: one-node cluster up (SLURM_CONF=$SLURM_CONF, $cpus CPUs)"
      return 0
    fi
    sleep 0.2
  done
  tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
  stop
  unavailable "the node did not become idle within 30 s (state '${state:-none}')"
}

# MariaDB in DIR/db (TCP on 127.0.0.1 only) and slurmdbd on it: job accounting for sacct.
start_accounting() {
  mariadb-install-db --no-defaults --datadir="$dir/db" --auth-root-authentication-method=socket --skip-test-db \
    --user=root > "$dir/log/mariadb-install.log" 2>&1 || { stop; unavailable "mariadb-install-db failed"; }
  mariadbd --no-defaults --datadir="$dir/db" --socket="$dir/db/mariadb.sock" --bind-address=127.0.0.1 --port="$db_port" \
    --user=root --pid-file="$dir/db/mariadbd.pid" --log-error="$dir/log/mariadbd.log" --skip-log-bin \
    --innodb-buffer-pool-size=16M > /dev/null 2>&1 &
  for _ in $(seq 150); do [ -S "$dir/db/mariadb.sock" ] && [ -s "$dir/db/mariadbd.pid" ] && break; sleep 0.2; done
  [ -S "$dir/db/mariadb.sock" ] || { stop; unavailable "mariadbd did not start ($dir/log/mariadbd.log)"; }
  mariadb --no-defaults --socket="$dir/db/mariadb.sock" -u root -e "CREATE USER 'slurm'@'127.0.0.1' IDENTIFIED BY 'mot3d-local';
    GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';" || { stop; unavailable "cannot create the accounting user"; }
  cat > "$dir/slurmdbd.conf" << CONF
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
DbdHost=localhost
DbdAddr=127.0.0.1
DbdPort=$dbd_port
SlurmUser=root
PidFile=$dir/slurmdbd.pid
LogFile=$dir/log/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=$db_port
StorageUser=slurm
StoragePass=mot3d-local
StorageLoc=slurm_acct_db
CONF
  chmod 600 "$dir/slurmdbd.conf"
  # slurmdbd reads slurmdbd.conf beside SLURM_CONF; sacctmgr needs where slurmdbd listens.
  cat > "$dir/slurm.conf" << CONF
ClusterName=mot3d-local
SlurmctldHost=localhost(127.0.0.1)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=$dbd_port
AccountingStoragePass=$dir/munge/munge.socket
CONF
  slurmdbd 2> "$dir/log/slurmdbd.err" || { cat "$dir/log/slurmdbd.err" >&2; stop; unavailable "slurmdbd did not start"; }
  for _ in $(seq 150); do
    sacctmgr -i add cluster mot3d-local > /dev/null 2>&1 || true
    sacctmgr -n -P list cluster format=cluster 2> /dev/null | grep -qx mot3d-local && return 0
    sleep 0.2
  done
  stop
  unavailable "slurmdbd does not answer ($dir/log/slurmdbd.log)"
}

case $action in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
