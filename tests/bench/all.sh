#!/usr/bin/env bash
# Every benchmark in turn, on a machine doing nothing else, and docs/performance.md's (and
# docs/window.md's) figures regenerated from their output: each block between <!-- bench:NAME --> and
# <!-- /bench:NAME --> is replaced by what NAME printed, with the date, the commit and the
# machine. About 12-16 minutes on 2 cores (12.3 at 8571760 and at 75834b8; the compass benchmark 6 of them).
#   tests/bench/all.sh [build] [names...]      (no names: all of them)
# The outputs are kept in BUILD/bench_outputs/; tests/bench/fill_performance.py puts them
# into the page again without rerunning anything.
set -euo pipefail
build=${1:-build}
shift || true
src=$(cd "$(dirname "$0")/../.." && pwd)
bench=$build/tests/bench carry=$build/carry out=$build/bench_outputs
mkdir -p "$out"
scene() { echo "$src/assets/scenarios/$1"; }
declare -A command=(
  [simulation]="for i in 1 2 3; do $bench/carry_bench_simulation; done"
  [observers]="for i in 1 2 3; do for m in all summary none; do $bench/carry_bench_simulation 1 \$m; done; done"
  [instructions]="$src/tests/bench/instructions.sh $carry"
  [team_size]="$bench/carry_bench_team_size"
  [video]="$bench/carry_bench_video"
  [sensing]="$bench/carry_bench_sensing"
  [planning]="$bench/carry_bench_planning"
  [window]="$src/tests/bench/bench_window.sh $carry"
  [startup]="$src/tests/bench/bench_startup.sh $carry"
  [sweep]="$src/tests/bench/bench_sweep.sh $carry 200"
  [compass]="$src/tests/bench/bench_compass.sh $carry"
  [python]="PYTHONPATH=$build/python:$src/tests/python /usr/bin/python3 $src/tests/bench/bench_python.py $carry"
)
order=(simulation observers instructions team_size sensing video planning window startup sweep compass python)
[ $# -gt 0 ] && order=("$@")
commit=$(git -C "$src" rev-parse --short HEAD)$(git -C "$src" diff --quiet HEAD -- . ':!docs' || echo "+changes")
machine="$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -1), $(nproc) cores"
for name in "${order[@]}"; do
  [ -n "${command[$name]:-}" ] || { echo "all.sh: no benchmark '$name' (${!command[*]})" >&2; exit 2; }
  echo "== $name" >&2
  start=$(date +%s)
  { echo "$(date +%F) at $commit, $machine"; (cd "$src" && eval "${command[$name]}") 2>&1; } > "$out/$name.txt"
  echo "   $(( $(date +%s) - start )) s" >&2
done
for page in performance.md window.md; do /usr/bin/python3 "$src/tests/bench/fill_performance.py" "$out" "$src/docs/$page"; done
