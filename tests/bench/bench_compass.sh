#!/usr/bin/env bash
# Benchmark: issue 26's compass benchmark end to end (tests/bench/avoidance_compass_ideal.yaml:
# 4 points x 100 seeds, 400 s each, on every core). Prints the wall time, the results.csv's
# SHA-256 (two builds that agree on it gave the same results, run for run) and the successes
# per point. About 6 minutes on 2 cores; fewer seeds per point for a quick look.
#   tests/bench/bench_compass.sh [build/carry] [seeds per point (100)]
set -euo pipefail
carry=${1:-build/carry} seeds=${2:-100}
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|^base: .*|base: $src/assets/courses/clutter.yaml|" -e "s|count: 100}|count: $seeds}|" \
  "$src/tests/bench/avoidance_compass_ideal.yaml" > "$work/compass.yaml"
t0=$(date +%s.%N); "$carry" sweep "$work/compass.yaml" --out "$work/out" > /dev/null 2>&1; t1=$(date +%s.%N)
/usr/bin/python3 - "$work/out/results.csv" "$t0" "$t1" "$(nproc)" << 'PY'
import csv, hashlib, pathlib, sys
path, t0, t1, cores = pathlib.Path(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
rows = list(csv.DictReader(path.open()))
print(f"{len(rows)} runs in {t1 - t0:.1f} s wall on {cores} cores; results.csv sha256 "
      f"{hashlib.sha256(path.read_bytes()).hexdigest()[:16]}")
points = {}
for r in rows:
    key = (r["course.generators.0.count"], r["sensing.rays"], r["sensing.range"])
    points.setdefault(key, []).append(r["success"] == "true")
for (count, rays, reach), ok in sorted(points.items(), key=lambda kv: (int(kv[0][0]), int(kv[0][1]))):
    print(f"  {count:>2} obstacles, {rays:>3} rays over {float(reach):g} m: {sum(ok):>3} of {len(ok)} succeed")
PY
