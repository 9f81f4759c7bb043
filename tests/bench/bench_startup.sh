#!/usr/bin/env bash
# Benchmark: start-up. The median wall time of 15 runs each of `carry --help`, `carry
# validate` and a 1 s `carry run` without video (paper_n6), and, for comparison, of a run
# that loads the drawing module (--figures is the cheapest drawn output: it is left out of
# the target). Target from issue 26: at most 50 ms for each of the first three.
#   tests/bench/bench_startup.sh [build/carry] [runs]
set -euo pipefail
carry=${1:-build/carry} runs=${2:-15}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n6="$src/assets/scenarios/paper_n6.yaml"
median_ms() {  # the command's median wall time over $runs runs [ms]
  for _ in $(seq "$runs"); do
    local t0 t1
    t0=$(date +%s%N); "$@" > /dev/null 2>&1; t1=$(date +%s%N)
    echo $(( (t1 - t0) / 1000 ))
  done | sort -n | awk '{ a[NR] = $1 } END { printf "%.1f", a[int((NR + 1) / 2)] / 1000 }'
}
printf '%-52s %8s ms\n' "carry --help" "$(median_ms "$carry" --help)"
printf '%-52s %8s ms\n' "carry validate paper_n6.yaml" "$(median_ms "$carry" validate "$n6")"
printf '%-52s %8s ms\n' "carry run paper_n6.yaml, 1 s simulated, no video" \
  "$(median_ms "$carry" run "$n6" --set simulation.duration=1 --out "$work/run" --force)"
printf '%-52s %8s ms   (loads the drawing module)\n' "carry figures paper_n6.yaml, 1 s simulated" \
  "$(median_ms "$carry" figures "$n6" --set simulation.duration=1 --out "$work/fig" --force)"
printf 'shared libraries loaded: carry %s; with the drawing module %s\n' "$(ldd "$carry" | wc -l)" \
  "$(ldd "$(dirname "$carry")/carry_drawing.so" 2> /dev/null | wc -l)"
