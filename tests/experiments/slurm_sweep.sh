#!/usr/bin/env bash
# A real single-node Slurm on localhost: munged, slurmctld and slurmd started here
# from a slurm.conf in a temporary folder, and stopped at the end. carry emits the
# sbatch array script of a small sweep in two tasks; Slurm runs them; carry merges
# the shards; results.csv must equal that of a local run. Then, on a longer sweep:
# one task cancelled halfway (scancel) and the script resubmitted; one task whose
# worker is killed with SIGKILL, its missing runs listed, and that task rerun alone;
# each time the merged tables equal the local run's byte for byte.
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
KillWait=5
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
wait_job() {
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 0.25
  done
  echo "job $1 did not finish"; squeue; exit 1
}
job=$(sbatch --parsable "$work/cluster/sweep.sbatch")
echo "submitted job $job"
wait_job "$job"
cat "$work/cluster/slurm/"task_*.txt
"$carry" sweep --aggregate "$work/cluster"
"$carry" sweep "$sweep" --out "$work/local" -j 2
cmp "$work/cluster/results.csv" "$work/local/results.csv"
cmp "$work/cluster/aggregate.csv" "$work/local/aggregate.csv"
echo "the Slurm array's results equal the local run's"

# The longer sweep, locally for reference.
long="$src/tests/data/sweeps/slurm_long.yaml"
"$carry" sweep "$long" --out "$work/long_local" -j 2 2> /dev/null

# The parent carry of array task 1 (the shard's oldest process; its workers are forks).
task1_parent() {
  local p=""
  for _ in $(seq 400); do
    p=$(pgrep -o -f -- "--out $1 -j 1 --shard 1/2" || true)
    [ -n "$p" ] && { echo "$p"; return 0; }
    sleep 0.05
  done
  echo "array task 1 never started" >&2; exit 1
}
wait_file() { for _ in $(seq 1200); do [ -e "$1" ] && return 0; sleep 0.05; done; echo "no $1" >&2; exit 1; }

# 1. Task 1 cancelled once its first run is complete. Stopped first (SIGSTOP), it starts
#    no more runs before the cancel lands, however fast the machine; scancel continues it
#    and sends SIGTERM, which it takes as an interrupt.
c="$work/cancelled"
"$carry" sweep "$long" --out "$c" --emit-slurm --tasks 2 2> /dev/null
job=$(sbatch --parsable "$c/sweep.sbatch")
parent=$(task1_parent "$c")
wait_file "$c/runs/00000/summary.json"
kill -STOP "$parent"
scancel "${job}_1"
wait_job "$job"
"$carry" sweep --aggregate "$c" 2> "$work/agg1.txt"
cat "$work/agg1.txt"
grep -q "runs missing ($c/missing.csv)" "$work/agg1.txt" || { echo "the cancelled task left no runs missing"; exit 1; }
if cmp -s "$c/results.csv" "$work/long_local/results.csv"; then echo "cancelled, yet complete"; exit 1; fi
# Resubmitted as it is: task 2 finds its runs complete, task 1 does the rest.
job=$(sbatch --parsable "$c/sweep.sbatch")
wait_job "$job"
"$carry" sweep --aggregate "$c"
[ ! -e "$c/missing.csv" ] || { echo "runs still missing after the resubmission"; cat "$c/missing.csv"; exit 1; }
cmp "$c/results.csv" "$work/long_local/results.csv"
cmp "$c/aggregate.csv" "$work/long_local/aggregate.csv"
echo "cancelled and resubmitted: the results equal the local run's"

# 2. A worker of task 1 killed with SIGKILL mid-run: the task fails, the tables say which
#    run is missing, and task 1 rerun alone fills it.
k="$work/killed"
"$carry" sweep "$long" --out "$k" --emit-slurm --tasks 2 2> /dev/null
job=$(sbatch --parsable "$k/sweep.sbatch")
parent=$(task1_parent "$k")
wait_file "$k/runs/00000/summary.json"
# The worker is taken only while it is mid-run: stopped (not a zombie that the stopped parent
# has not reaped yet, which a kill would not touch), its run (task 1's first even id without
# a summary: shard 1 of 2 holds the even ids, one at a time) begun but not written.
mid_run() {
  local state id
  for _ in $(seq 50); do  # SIGSTOP lands when the worker is next scheduled
    state=$(awk '{ print $3 }' "/proc/$1/stat" 2>/dev/null || echo gone)
    case $state in T | Z | gone) break ;; esac
    sleep 0.01
  done
  [ "$state" = T ] || return 1
  for id in $(seq 0 2 22); do
    id=$(printf '%05d' "$id")
    [ -e "$k/runs/$id/summary.json" ] && continue
    [ -e "$k/runs/$id/manifest.json" ]
    return
  done
  return 1
}
victim=""
for _ in $(seq 400); do
  kill -STOP "$parent"
  victim=$(pgrep -P "$parent" || true)
  if [ -n "$victim" ]; then
    kill -STOP "$victim" 2>/dev/null || true
    mid_run "$victim" && break
    kill -CONT "$victim" 2>/dev/null || true
    victim=""
  fi
  kill -CONT "$parent"; sleep 0.02
done
[ -n "$victim" ] || { echo "never found a worker of task 1 mid-run"; exit 1; }
kill -KILL "$victim"
kill -CONT "$parent"
wait_job "$job"
"$carry" sweep --aggregate "$k" 2> "$work/agg2.txt"
cat "$work/agg2.txt"
grep -q "of 24 runs missing" "$work/agg2.txt" || { echo "no missing run reported"; exit 1; }
grep -q ",unfinished," "$k/missing.csv" || { echo "missing.csv does not name the killed run"; cat "$k/missing.csv"; exit 1; }
grep -q ", 1 failed" "$k/slurm/task_1.txt" || { echo "task 1 did not report the failed run"; cat "$k/slurm/task_1.txt"; exit 1; }
job=$(sbatch --parsable --array=1 "$k/sweep.sbatch")
wait_job "$job"
grep -q "shard 1/2 has 12: 1 ran" "$k/slurm/task_1.txt" || { echo "the rerun did more or less than the missing run"; cat "$k/slurm/task_1.txt"; exit 1; }
"$carry" sweep --aggregate "$k"
[ ! -e "$k/missing.csv" ] || { echo "runs still missing after the rerun"; exit 1; }
cmp "$k/results.csv" "$work/long_local/results.csv"
cmp "$k/aggregate.csv" "$work/long_local/aggregate.csv"
echo "a killed worker's run listed as missing and filled by rerunning its task: the results equal the local run's"
