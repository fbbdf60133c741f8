#!/bin/sh
# A single-node Slurm cluster on localhost for the sweep tests: munged,
# slurmctld and slurmd from Debian's packages (slurmctld, slurmd,
# slurm-client, munge), with their configuration, state and logs in DIR.
#   local_slurm.sh start DIR   prints the SLURM_CONF to export
#   local_slurm.sh stop DIR
set -eu
cmd=$1
dir=$(mkdir -p "$2" && cd "$2" && pwd)
conf="$dir/slurm.conf"

stop() {
  for f in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null || true
  done
  sleep 1
}

if [ "$cmd" = stop ]; then
  stop
  exit 0
fi

# munge: the key the package made, a socket directory it owns.
mkdir -p /run/munge && chown munge:munge /run/munge
[ -f /etc/munge/munge.key ] || mungekey --create
if ! munge -n >/dev/null 2>&1; then
  runuser -u munge -- /usr/sbin/munged
  for i in $(seq 50); do munge -n >/dev/null 2>&1 && break; sleep 0.1; done
fi

stop
rm -rf "$dir/state" "$dir/spool"
mkdir -p "$dir/state" "$dir/spool"
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 / 2)}' /proc/meminfo)
cat > "$conf" <<CONF
ClusterName=rampart
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
NodeName=localhost CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -c
slurmd -c -N localhost
for i in $(seq 100); do
  if sinfo -h -o %t 2>/dev/null | grep -q idle; then
    echo "$conf"
    exit 0
  fi
  sleep 0.2
done
echo "local_slurm.sh: the node did not come up; see $dir/*.log" >&2
exit 1
