#!/usr/bin/env bash
# Installs carry into a temporary prefix, then builds examples/embed (core alone) and
# examples/custom_law (core and video) out of tree with find_package(carry) and runs them.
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
# The core component asks for no OpenCV: its configuration finds none and the program links none.
if grep -qi opencv "$work/embed/CMakeCache.txt"; then
  echo "embed (COMPONENTS core) configured OpenCV:"; grep -i opencv "$work/embed/CMakeCache.txt" | head; exit 1
fi
if ldd "$work/embed/embed" | grep -qiE 'opencv|cairo'; then
  echo "embed (carry::core) links OpenCV or cairo:"; ldd "$work/embed/embed" | grep -iE 'opencv|cairo'; exit 1
fi
echo "embed: $(ldd "$work/embed/embed" | wc -l) shared libraries, none of OpenCV or cairo"
# The embedding example checks its own result (exit 0 when the team reaches v_des).
"$work/embed/embed"
"$work/embed/embed" "$src/assets/scenarios/paper_n3.yaml"
# The user's law runs from a scenario file and moves the team; with the video component it draws an MP4.
"$work/custom_law/custom_law" "$src/examples/custom_law/leaky_pi.yaml" "$work/out" "$work/out/leaky.mp4" > "$work/summary.json"
grep -q '"controller": "leaky_pi"' "$work/summary.json"
speed=$(sed -n 's/.*"final_speed": \([0-9.e+-]*\).*/\1/p' "$work/summary.json")
echo "leaky_pi: final speed $speed m/s"
awk -v s="$speed" 'BEGIN { exit !(s > 0.09 && s < 0.11) }'
frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=codec_name,nb_read_frames -of csv=p=0 "$work/out/leaky.mp4")
echo "leaky.mp4: $frames"
case "$frames" in h264,[1-9]*) ;; *) echo "leaky.mp4 is not an H.264 video with frames"; exit 1 ;; esac
# An unknown component is refused by name.
mkdir -p "$work/bad"
printf 'cmake_minimum_required(VERSION 3.20)\nproject(bad LANGUAGES CXX)\nfind_package(carry REQUIRED COMPONENTS core gui)\n' > "$work/bad/CMakeLists.txt"
if cmake -S "$work/bad" -B "$work/bad/build" -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/bad.log" 2>&1; then
  echo "find_package(carry COMPONENTS gui) was accepted"; exit 1
fi
grep -q "carry has no component 'gui'" "$work/bad.log" || { cat "$work/bad.log"; exit 1; }
# The Python package, installed beside them, imports from the prefix with Debian's python3
# and finds the installed drawing module for a video.
if [ -d "$build/python/carry" ]; then
  site=$(find "$work/prefix" -path '*/dist-packages/carry/__init__.py' | head -1)
  [ -n "$site" ] || { echo "cmake --install put no carry package under $work/prefix"; exit 1; }
  (cd "$work" && PYTHONPATH=$(dirname "$(dirname "$site")") /usr/bin/python3 - "$src" <<'PY'
import sys, carry
assert "/prefix/" in carry.__file__, carry.__file__  # the installed package, not the build tree
sc = carry.load(sys.argv[1] + "/assets/scenarios/paper_n3.yaml", set={"simulation.duration": 10})
res = carry.run(sc, out="py_out", video="py_out/n3.mp4", size="640x360")
assert res.video_frames == 30 and res.summary["completed"], res
print(f"python: carry {carry.__version__} from {carry.__file__}: {res.video_frames} frames")
PY
  )
fi
