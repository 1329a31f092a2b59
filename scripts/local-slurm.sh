#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for `hsvsim sweep --launcher slurm` and its
# test (docs/exploration.md). The machine has no systemd, so this script starts munged,
# slurmctld and slurmd itself, with a key, a slurm.conf (this node's CPUs and memory, no
# accounting) and every socket, log and state file inside STATE_DIR; the daemons listen on
# localhost only. `stop` ends them by the process ids `start` recorded.
#
#   scripts/local-slurm.sh start STATE_DIR   # prints the SLURM_CONF to export
#   scripts/local-slurm.sh stop STATE_DIR
#
# The ports are HSVSIM_SLURM_PORT (slurmctld, default 26817) and the next one (slurmd).
set -euo pipefail

usage() {
  echo "usage: $0 start|stop STATE_DIR" >&2
  exit 2
}

[ "$#" -eq 2 ] || usage
action=$1
state=$2

die() {
  echo "local-slurm: $*" >&2
  exit 1
}

# Waits up to 20 s for a condition; a daemon that died meanwhile ends the wait at once.
wait_for() {
  local what=$1 pid=$2
  shift 2
  for _ in $(seq 1 100); do
    if "$@" >/dev/null 2>&1; then return 0; fi
    kill -0 "$pid" 2>/dev/null || die "$what exited; see $state/log"
    sleep 0.2
  done
  die "$what did not come up in 20 s; see $state/log"
}

stop_daemons() {
  # Reverse order of start: slurmd, slurmctld, munged.
  for name in slurmd slurmctld munged; do
    local file="$state/$name.pid"
    [ -f "$file" ] || continue
    local pid
    pid=$(cat "$file")
    if kill -0 "$pid" 2>/dev/null; then
      kill "$pid"
      for _ in $(seq 1 50); do
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
      done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
    fi
    rm -f "$file"
  done
}

write_conf() {
  local node cpus memory_mb port user
  node=$(hostname -s)
  cpus=$(nproc)
  # Leave a quarter of the memory to the machine.
  memory_mb=$(awk '/MemTotal/ { printf "%d", $2 / 1024 * 3 / 4 }' /proc/meminfo)
  port=${HSVSIM_SLURM_PORT:-26817}
  for p in "$port" $((port + 1)); do
    if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      die "port $p is in use; choose others with HSVSIM_SLURM_PORT"
    fi
  done
  user=$(id -un)
  cat >"$state/slurm.conf" <<EOF
ClusterName=hsvsim-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$state/munge/munge.socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/slurmd
SlurmctldPidFile=$state/slurmctld.daemon.pid
SlurmdPidFile=$state/slurmd.daemon.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
MaxArraySize=100001
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory_mb State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_daemons() {
  for tool in munged mungekey slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || die "$tool not found (scripts/install-deps.sh installs it)"
  done
  mkdir -p "$state"
  state=$(cd "$state" && pwd)
  [ -f "$state/slurmctld.pid" ] && die "$state already holds a running cluster; stop it first"
  rm -rf "$state/munge" "$state/ctld" "$state/slurmd" "$state/log"
  mkdir -p "$state/munge" "$state/ctld" "$state/slurmd" "$state/log"
  chmod 0700 "$state/munge"
  trap 'stop_daemons' ERR

  mungekey --create --keyfile="$state/munge/munge.key" --force
  munged --foreground --force --socket="$state/munge/munge.socket" \
    --key-file="$state/munge/munge.key" --pid-file="$state/munge/munged.pid" \
    --seed-file="$state/munge/munged.seed" --log-file="$state/log/munged.log" \
    >>"$state/log/munged.log" 2>&1 &
  echo $! >"$state/munged.pid"
  wait_for munged "$!" test -S "$state/munge/munge.socket"

  write_conf
  export SLURM_CONF=$state/slurm.conf
  slurmctld -D -i >>"$state/log/slurmctld.log" 2>&1 &
  echo $! >"$state/slurmctld.pid"
  wait_for slurmctld "$!" scontrol ping
  slurmd -D >>"$state/log/slurmd.log" 2>&1 &
  echo $! >"$state/slurmd.pid"
  wait_for slurmd "$!" bash -c "sinfo -h -N -o %t | grep -Eq '^(idle|mix|alloc)'"
  trap - ERR
  echo "SLURM_CONF=$state/slurm.conf"
}

case "$action" in
  start) start_daemons ;;
  stop)
    [ -d "$state" ] || exit 0
    stop_daemons
    ;;
  *) usage ;;
esac
