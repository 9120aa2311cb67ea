#!/usr/bin/env bash
# A single-node Slurm cluster on loopback, for the farm test (docs/farm.md):
#   slurm_cluster.sh start DIR   munged, slurmctld and slurmd, every file under DIR, on
#                                free ports; waits (at most 30 s) for the node to be idle
#   slurm_cluster.sh stop DIR    ends the three daemons started in DIR
# DIR/slurm.conf is the configuration: export SLURM_CONF=DIR/slurm.conf for sbatch, squeue.
# Facts it relies on (Slurm 22.05, munge 0.5.15, no systemd): munged runs as root with its
# own key and socket, the socket's folder world-executable; Slurm finds the socket through
# AuthInfo=socket=PATH; NodeName=localhost works with `slurmd -N localhost`; proctrack/linuxproc
# and task/none need no cgroups; without slurmdbd there is no sacct, so jobs' ends go to
# jobcomp/filetxt.
set -euo pipefail
cmd=${1:?usage: slurm_cluster.sh start|stop DIR}
dir=${2:?usage: slurm_cluster.sh start|stop DIR}

# A TCP port nothing listens on (random, so parallel runs do not collide).
free_port() {
  local p hex
  for _ in $(seq 1 100); do
    p=$(( 20000 + RANDOM % 40000 ))
    hex=$(printf ':%04X ' "$p")
    if ! grep -qi "$hex" /proc/net/tcp /proc/net/tcp6 2>/dev/null; then
      echo "$p"
      return
    fi
  done
  echo "slurm_cluster: no free port found" >&2
  return 1
}

stop_pidfile() {
  local f=$1 pid
  [ -f "$f" ] || return 0
  pid=$(cat "$f" 2>/dev/null || true)
  [ -n "$pid" ] || return 0
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 1 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null || true
}

case "$cmd" in
start)
  mkdir -p "$dir"/munge "$dir"/state "$dir"/spool "$dir"/log
  dir=$(cd "$dir" && pwd)
  chmod 755 "$dir" "$dir/munge"
  mungekey -c -k "$dir/munge/munge.key"
  munged --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed"
  ctld_port=$(free_port)
  slurmd_port=$(free_port)
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
  cat > "$dir/slurm.conf" <<CONF
ClusterName=ctltest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -c -i
  slurmd -N localhost
  for _ in $(seq 1 300); do
    state=$(sinfo -h -N -o '%T' 2>/dev/null | head -1 || true)
    if [ "$state" = idle ]; then exit 0; fi
    sleep 0.1
  done
  echo "slurm_cluster: the node is not idle after 30 s (state '${state:-}'); logs in $dir/log" >&2
  exit 1
  ;;
stop)
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munge/munged.pid"
  ;;
*)
  echo "usage: slurm_cluster.sh start|stop DIR" >&2
  exit 2
  ;;
esac
