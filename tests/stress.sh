#!/usr/bin/env bash
# Hunts flaky tests: runs the whole suite N times with ctest -j2, so that the
# integration tests (Xvfb windows, Chromium, Slurm, the full disk) run beside the
# rest of the suite and beside each other as in CI, and counts the failures per test.
#   tests/stress.sh N [BUILD_DIR]      (BUILD_DIR defaults to build/)
# Logs of the runs that failed are kept in BUILD_DIR/stress/. Exits 1 if any run failed.
set -uo pipefail
n=${1:-}
build=${2:-$(dirname "$0")/../build}
if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: tests/stress.sh N [BUILD_DIR]  (N runs of the whole suite with ctest -j2)" >&2
  exit 2
fi
[ -f "$build/CTestTestfile.cmake" ] || { echo "stress.sh: $build has no tests (run ./install.sh first)" >&2; exit 2; }
logs="$build/stress"
rm -rf "$logs"
mkdir -p "$logs"
tests=$(ctest --test-dir "$build" -N | sed -n 's/^Total Tests: //p')
integration=$(ctest --test-dir "$build" -N -L integration | sed -n 's/^Total Tests: //p')
echo "stress: $n runs of the whole suite ($tests tests, $integration of them integration) with ctest -j2"
declare -A failures=()
failed_runs=0
start=$(date +%s)
for i in $(seq "$n"); do
  t0=$(date +%s)
  log="$logs/run_$i.log"
  ctest --test-dir "$build" -j2 --output-on-failure > "$log" 2>&1
  # The summary lists each failed test as "	NNN - name (Failed|Timeout|...)".
  mapfile -t failed < <(sed -n '/^The following tests FAILED:/,$p' "$log" | sed -n 's/^[[:space:]]*[0-9]* - \(.*\) ([A-Za-z ]*)$/\1/p')
  ran=$(sed -n 's/.*tests passed, [0-9]* tests failed out of \([0-9]*\)$/\1/p' "$log")
  if [ -z "$ran" ]; then failed=("ctest itself: no summary line (see $log)"); fi
  for f in "${failed[@]}"; do failures["$f"]=$(( ${failures["$f"]:-0} + 1 )); done
  if [ ${#failed[@]} -gt 0 ]; then
    failed_runs=$((failed_runs + 1))
    echo "run $i/$n: ${ran:-?} tests, ${#failed[@]} failed in $(( $(date +%s) - t0 )) s: ${failed[*]} (log: $log)"
  else
    echo "run $i/$n: $ran tests, 0 failed in $(( $(date +%s) - t0 )) s"
    rm -f "$log"
  fi
done
echo "stress: $n runs in $(( $(date +%s) - start )) s, $failed_runs with a failure"
for f in "${!failures[@]}"; do echo "  failed ${failures[$f]} of $n: $f"; done
[ "$failed_runs" -eq 0 ]
