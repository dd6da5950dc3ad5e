#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for the slurm executor's tests:
#   scripts/slurm-local.sh start   writes the configuration, starts munged,
#                                  slurmctld and slurmd, waits for the node
#   scripts/slurm-local.sh stop    stops the daemons this script started
#   scripts/slurm-local.sh status  exits 0 when the node takes jobs
# Needs root (slurmd runs jobs as their users) and Debian's slurm-wlm and
# munge (scripts/install-deps.sh installs them). The daemons log to
# /tmp/wecopt-slurm/*.log; `start` prints the tail of a log that failed.
set -euo pipefail

state=/tmp/wecopt-slurm
conf=/etc/slurm/slurm.conf
node=$(hostname -s)

fail() {
  echo "slurm-local: $*" >&2
  exit 1
}

node_ready() {
  # "idle", "mixed" or "allocated" take jobs; "down", "drained" do not.
  sinfo -h -n "$node" -o %T 2>/dev/null | grep -Eq '^(idle|mixed|allocated|completing)'
}

write_config() {
  # Never replaces a real cluster's configuration.
  if [ -s "$conf" ] && ! grep -q "Written by wecopt's scripts/slurm-local.sh" "$conf"; then
    fail "$conf exists and was not written by this script: point wecopt at that cluster instead (docs/cluster.md)"
  fi
  mkdir -p /etc/slurm "$state/spool/ctld" "$state/spool/d"
  local cpus memory
  cpus=$(nproc)
  # A small RealMemory the node surely has, so slurmd never drains it for
  # reporting less memory than configured.
  memory=$(($(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) / 2))
  cat >"$conf" <<EOF
# Written by wecopt's scripts/slurm-local.sh: one node, no accounting daemon.
ClusterName=wecopt-ci
SlurmctldHost=$node
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$state/spool/ctld
SlurmdSpoolDir=$state/spool/d
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
# Containers have neither cgroup control nor CPU binding to spare.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
# No slurmdbd: sacct has nothing to read. wecopt follows jobs with squeue
# and reads each job's exit status from its case folder (docs/cluster.md).
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$state/jobcomp.log
ReturnToService=2
# Finished jobs stay visible to squeue for 10 minutes.
MinJobAge=600
KillWait=10
SlurmdTimeout=60
InactiveLimit=0
MpiDefault=none
NodeName=$node CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then return; fi
  mkdir -p /etc/munge /var/lib/munge /var/log/munge /run/munge
  if [ ! -s /etc/munge/munge.key ]; then
    if command -v mungekey >/dev/null; then mungekey --create --keyfile=/etc/munge/munge.key
    else dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none; fi
  fi
  chown -R munge:munge /etc/munge /var/lib/munge /var/log/munge /run/munge 2>/dev/null || true
  chmod 0400 /etc/munge/munge.key
  chmod 0700 /etc/munge
  chmod 0755 /run/munge
  if id munge >/dev/null 2>&1; then
    su -s /bin/sh munge -c "munged" || munged --force
  else
    munged --force
  fi
  for _ in $(seq 50); do
    munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && return
    sleep 0.1
  done
  fail "munged did not start (see /var/log/munge/munged.log)"
}

start() {
  if node_ready; then
    echo "slurm-local: node $node already takes jobs"
    return
  fi
  [ "$(id -u)" -eq 0 ] || fail "needs root to start slurmd (running as $(id -un))"
  for b in munged slurmctld slurmd sinfo sbatch; do
    command -v "$b" >/dev/null || fail "$b is missing: install slurm-wlm and munge (scripts/install-deps.sh)"
  done
  write_config
  start_munge
  pgrep -x slurmctld >/dev/null || slurmctld || fail "slurmctld did not start: $(tail -5 "$state/slurmctld.log" 2>/dev/null)"
  pgrep -x slurmd >/dev/null || slurmd || fail "slurmd did not start: $(tail -5 "$state/slurmd.log" 2>/dev/null)"
  for _ in $(seq 100); do
    if node_ready; then
      echo "slurm-local: node $node takes jobs ($(nproc) CPUs)"
      return
    fi
    # A node a previous run left down comes back on request.
    scontrol update NodeName="$node" State=RESUME >/dev/null 2>&1 || true
    sleep 0.2
  done
  fail "node $node did not become idle: $(sinfo -h -N -o '%N %T %E' 2>&1 | head -3);" \
    "slurmctld: $(tail -3 "$state/slurmctld.log" 2>/dev/null); slurmd: $(tail -3 "$state/slurmd.log" 2>/dev/null)"
}

stop_pidfile() {
  local f=$1
  [ -s "$f" ] || return 0
  local pid
  pid=$(cat "$f")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
}

stop() {
  stop_pidfile "$state/slurmd.pid"
  stop_pidfile "$state/slurmctld.pid"
  echo "slurm-local: stopped slurmd and slurmctld (munged keeps running)"
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) node_ready ;;
  *) fail "usage: $0 start|stop|status" ;;
esac
