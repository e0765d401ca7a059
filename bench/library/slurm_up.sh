#!/usr/bin/env bash
# bench/library/slurm_up.sh: brings up a one-node Slurm cluster on this machine (root; Debian 12's
# slurm-wlm 22.05 and munge), for bench/library/slurm_test.sh. Idempotent: a running cluster is
# left as it is. Not for production: one node, no accounting, no cgroups, state under
# /var/spool/slurm-dancecut.
#   bench/library/slurm_up.sh          install (apt), configure, start munged, slurmctld, slurmd
#   bench/library/slurm_up.sh --down   stop the three daemons
set -euo pipefail
export LC_ALL=C
if [[ $(id -u) -ne 0 ]]; then
  echo "slurm_up.sh: run as root (it installs packages and starts daemons)" >&2
  exit 2
fi
if [[ "${1:-}" == "--down" ]]; then
  pkill -x slurmd || true
  pkill -x slurmctld || true
  pkill -x munged || true
  echo "slurm_up.sh: stopped"
  exit 0
fi

need=()
for p in slurmctld slurmd slurm-client munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [[ ${#need[@]} -gt 0 ]]; then
  echo "slurm_up.sh: installing ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" > /dev/null
fi

host=$(hostname -s)
cpus=$(nproc)
# Memory Slurm may hand out: what the machine has, less 1 GiB for everything else.
mem_mb=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) - 1024 ))
spool=/var/spool/slurm-dancecut
mkdir -p "$spool/ctld" "$spool/d" /var/log/slurm /run/munge /etc/munge
chown munge:munge /run/munge /etc/munge 2>/dev/null || true

# munge: one key for the one node.
if [[ ! -s /etc/munge/munge.key ]]; then
  dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key status=none
  chown munge:munge /etc/munge/munge.key
  chmod 400 /etc/munge/munge.key
fi
if ! pgrep -x munged > /dev/null; then
  # --force: the socket folder may be left over from an earlier boot of this machine.
  su -s /bin/sh munge -c "/usr/sbin/munged --force" || /usr/sbin/munged --force
fi

conf=/etc/slurm/slurm.conf
mkdir -p /etc/slurm
cat > "$conf.new" <<EOF
# Written by dancecut's bench/library/slurm_up.sh: a one-node cluster for the index test.
ClusterName=dancecut
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$spool/ctld
SlurmdSpoolDir=$spool/d
SlurmctldPidFile=/run/slurmctld.pid
SlurmdPidFile=/run/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
mv "$conf.new" "$conf"

pgrep -x slurmctld > /dev/null || /usr/sbin/slurmctld
pgrep -x slurmd > /dev/null || /usr/sbin/slurmd

# Wait for the node to take jobs (at most 30 s).
for _ in $(seq 1 30); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  case "$state" in
    idle* | mix* | alloc*) echo "slurm_up.sh: node $host $state ($cpus CPUs, $mem_mb MB)"; exit 0 ;;
    down* | drain*) scontrol update nodename="$host" state=resume 2>/dev/null || true ;;
  esac
  sleep 1
done
echo "slurm_up.sh: the node did not come up; see /var/log/slurm/slurmctld.log and slurmd.log" >&2
sinfo >&2 || true
exit 1
