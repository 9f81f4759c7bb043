#!/usr/bin/env bash
# A guard on the simulation's cost that does not depend on the machine's noise: the
# instructions per physics step of three fixed runs, counted by callgrind (valgrind;
# install.sh installs it), against budgets written here. Each run is counted at two
# durations and the difference divided by the steps between them, so that start-up
# (loading, planning, writing the summary) cancels out. Says which grew; exit 1 if any
# is over its budget.
#   tests/bench/instructions.sh [build/carry]
# The budgets are the counts at 284faac on an "AMD EPYC" (2026-12-23) plus 5 %: counts are
# exact from run to run, but glibc picks its string and maths routines by CPU, so another
# machine may count a few per cent apart. When a change makes a run dearer or cheaper on
# purpose, rerun and move its budget in the same commit (docs/performance.md).
set -euo pipefail
carry=${1:-build/carry}
src=$(cd "$(dirname "$0")/../.." && pwd)
command -v valgrind > /dev/null || { echo "instructions.sh: needs valgrind (./install.sh installs it)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name | scenario | overrides | short and long duration [s] | budget [instructions per step]; dt 2 ms
runs=(
  "paper_n6|assets/scenarios/paper_n6.yaml||2|6|18430"
  "paper_n6, 100 robots|assets/scenarios/paper_n6.yaml|robots={count: 100, placement: even, radius: 0.02}|1|3|252770"
  "clutter course (sparse, realistic sensor, compass gap law)|assets/courses/clutter.yaml|simulation.seed=9|2|6|48010"
)

instructions() {  # total Ir of one `carry run` under callgrind
  local scenario=$1 set=$2 duration=$3 out=$work/cg.$RANDOM
  local args=(run "$src/$scenario" --set "simulation.duration=$duration" --set simulation.dt=0.002 --out "$work/run" --force)
  [ -n "$set" ] && args+=(--set "$set")
  valgrind --tool=callgrind --callgrind-out-file="$out" "$carry" "${args[@]}" > /dev/null 2> "$work/vg.log" ||
    { cat "$work/vg.log" >&2; exit 1; }
  sed -n 's/^summary: //p' "$out"
}

printf '%-58s %14s %10s  %s\n' "run" "instr./step" "budget" ""
status=0
for r in "${runs[@]}"; do
  IFS='|' read -r name scenario set short long budget <<< "$r"
  a=$(instructions "$scenario" "$set" "$short")
  b=$(instructions "$scenario" "$set" "$long")
  per_step=$(awk -v a="$a" -v b="$b" -v s="$short" -v l="$long" -v dt=0.002 'BEGIN { printf "%.0f", (b - a) / ((l - s) / dt) }')
  verdict="ok"
  if [ "$per_step" -gt "$budget" ]; then
    verdict=$(awk -v p="$per_step" -v b="$budget" 'BEGIN { printf "GREW: %.1f %% over its budget", 100 * (p / b - 1) }')
    status=1
  fi
  printf '%-58s %14s %10s  %s\n' "$name" "$per_step" "$budget" "$verdict"
done
exit $status
