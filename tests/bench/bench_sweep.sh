#!/usr/bin/env bash
# Benchmark: a sweep of 200 runs of paper_n6 (300 s each) with -j1 and -j2. Reports the
# speed-up and the per-run overhead beyond the simulation itself (the sweep's wall time
# against the sum of the runs' own wall_seconds, with -j1).
#   tests/bench/bench_sweep.sh [build/carry] [runs]
set -euo pipefail
carry=${1:-build/carry} runs=${2:-200}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/bench.yaml" << EOF2
base: $src/assets/scenarios/paper_n6.yaml
seeds: $runs
EOF2
t0=$(date +%s.%N); "$carry" sweep "$work/bench.yaml" --out "$work/j1" -j 1 2> /dev/null; t1=$(date +%s.%N)
"$carry" sweep "$work/bench.yaml" --out "$work/j2" -j 2 2> /dev/null; t2=$(date +%s.%N)
/usr/bin/python3 - "$work" "$t0" "$t1" "$t2" "$runs" << 'PY'
import json, pathlib, sys
work, t0, t1, t2, runs = pathlib.Path(sys.argv[1]), *map(float, sys.argv[2:5]), int(sys.argv[5])
sims = sum(json.loads((d / "summary.json").read_text())["wall_seconds"] for d in (work / "j1" / "runs").iterdir())
j1, j2 = t1 - t0, t2 - t1
print(f"{runs} runs of paper_n6: -j1 {j1:.1f} s, -j2 {j2:.1f} s, ratio {j2 / j1:.3f} (target <= 0.55); "
      f"simulations {sims:.1f} s, overhead per run {100 * (j1 - sims) / sims:.1f} % (target < 5 %)")
PY
