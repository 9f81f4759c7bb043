#!/usr/bin/env bash
# A real single-node Slurm on localhost: munged, slurmctld and slurmd started here
# from a slurm.conf in a temporary folder, and stopped at the end. carry emits the
# sbatch array script of a small sweep in two tasks; Slurm runs them; carry merges
# the shards; results.csv must equal that of a local run.
#   slurm_sweep.sh CARRY SOURCE_DIR
set -euo pipefail
carry=$1 src=$2
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" > /dev/null; then
    echo "SKIP: $tool is not installed (install.sh installs slurm-wlm and munge)"
    exit 0
  fi
done
work=$(mktemp -d /tmp/carry_slurm.XXXXXX)
chmod 755 "$work"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: key, socket and logs in the work folder.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/socket" --pid-file="$work/munge/pid" \
  --log-file="$work/munge/log" --seed-file="$work/munge/seed" --force
for _ in $(seq 50); do [ -f "$work/munge/pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/munge/pid")")
munge -n -S "$work/munge/socket" | unmunge -S "$work/munge/socket" > /dev/null

host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
port=$(( 20000 + RANDOM % 20000 ))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" << CONF
ClusterName=carrytest
SlurmctldHost=$host
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/socket
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=carry Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && break
  sleep 0.2
done
if ! sinfo -h -o %t | grep -q idle; then
  echo "the node did not come up:"; sinfo || true; tail -20 "$work/slurmctld.log" "$work/slurmd.log" || true
  exit 1
fi

sweep="$src/tests/data/sweeps/small.yaml"
"$carry" sweep "$sweep" --out "$work/cluster" --emit-slurm --tasks 2
grep -q -- "--array=1-2" "$work/cluster/sweep.sbatch"
mkdir -p "$work/cluster/slurm"
job=$(sbatch --parsable "$work/cluster/sweep.sbatch")
echo "submitted job $job"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2> /dev/null)" ] && break
  sleep 0.5
done
if [ -n "$(squeue -h -j "$job")" ]; then echo "job $job did not finish"; squeue; exit 1; fi
cat "$work/cluster/slurm/"task_*.txt
"$carry" sweep --aggregate "$work/cluster"
"$carry" sweep "$sweep" --out "$work/local" -j 2
cmp "$work/cluster/results.csv" "$work/local/results.csv"
cmp "$work/cluster/aggregate.csv" "$work/local/aggregate.csv"
echo "the Slurm array's results equal the local run's"
