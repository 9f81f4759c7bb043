#!/usr/bin/env bash
# Installs carry into a temporary prefix, then builds examples/embed and
# examples/custom_law out of tree with find_package(carry) and runs them.
#   examples_out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for ex in embed custom_law; do
  cmake -S "$src/examples/$ex" -B "$work/$ex" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/$ex.log"
  cmake --build "$work/$ex" -j2 >> "$work/$ex.log" 2>&1 || { cat "$work/$ex.log"; exit 1; }
done
# The embedding example checks its own result (exit 0 when the team reaches v_des).
"$work/embed/embed"
"$work/embed/embed" "$src/assets/scenarios/paper_n3.yaml"
# The user's law runs from a scenario file and moves the team.
"$work/custom_law/custom_law" "$src/examples/custom_law/leaky_pi.yaml" "$work/out" > "$work/summary.json"
grep -q '"controller": "leaky_pi"' "$work/summary.json"
speed=$(sed -n 's/.*"final_speed": \([0-9.e+-]*\).*/\1/p' "$work/summary.json")
echo "leaky_pi: final speed $speed m/s"
awk -v s="$speed" 'BEGIN { exit !(s > 0.09 && s < 0.11) }'
