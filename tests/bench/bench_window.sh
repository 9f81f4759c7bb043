#!/usr/bin/env bash
# Frames per second of carry view (1280 x 720 scene and its panel column) under Xvfb's
# software OpenGL (Mesa llvmpipe), 10 simulated seconds per second: paper_n6, the dense
# course (25 obstacles, six 72-ray rings) and paper_n6 with 100 obstacles, sensing and the
# repulsive term. Each three times for 6 s; the median and the range. A benchmark, not a test.
#   tests/bench/bench_window.sh CARRY_EXE [runs]
set -euo pipefail
carry=$1
runs=${2:-3}
src=$(cd "$(dirname "$0")/../.." && pwd)
# One X server for every run (xvfb-run -a each time may pick the display of the server the
# last one is still shutting down); it writes its display number once it listens.
tmp=$(mktemp -d)
Xvfb -displayfd 3 -screen 0 1700x1000x24 -nolisten tcp -noreset 3>"$tmp/display" >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 100); do grep -q '^[0-9]' "$tmp/display" 2>/dev/null && break; sleep 0.1; done
export DISPLAY=":$(cat "$tmp/display")"
measure() {
  local name=$1; shift
  local fps=()
  for _ in $(seq "$runs"); do
    "$carry" view "$@" --quit-after 6 --report-fps >"$tmp/log" 2>&1 || { echo "carry view failed: $(cat "$tmp/log")" >&2; exit 1; }
    fps+=("$(sed -n 's/.*: \([0-9.]*\) frames per second/\1/p' "$tmp/log")")
  done
  printf '%s\n' "${fps[@]}" | sort -g | awk -v name="$name" '{ v[NR] = $1 } END {
    printf "%-58s median %5.1f fps (%.1f to %.1f over %d runs)\n", name, v[int((NR + 1) / 2)], v[1], v[NR], NR }'
}
measure "paper_n6" "$src/assets/scenarios/paper_n6.yaml"
measure "dense course (25 obstacles, 6 x 72 rays)" "$src/assets/courses/dense.yaml"
measure "paper_n6, 100 obstacles, 24 rays, repulsive term" "$src/assets/scenarios/paper_n6.yaml" \
  --set 'course={generators: [{type: clutter, count: 100, region: {min: [3.0, -10.0], max: [40.0, 20.0]}}]}' \
  --set 'avoidance={enabled: true, firas: {gain: 1.0, influence: 1.0}}' \
  --set 'sensing={rays: 24, range: 2.0, occlusion: false}'
