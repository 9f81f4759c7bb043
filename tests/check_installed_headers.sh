#!/usr/bin/env bash
# The installed package's headers are carry's public API: none names a Box2D, OpenCV or
# JSON type or includes their headers (or yaml-cpp's, OMPL's, cairo's), and the
# umbrella headers compile from the installed tree with Eigen alone.
#   check_installed_headers.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
inc="$work/prefix/include"
count=$(find "$inc" -name '*.h' | wc -l)
[ "$count" -gt 20 ] || { echo "only $count headers installed"; exit 1; }
# Code, not comments: strip // comments, then look for the types and the includes.
bad=0
while IFS= read -r h; do
  if sed 's|//.*||' "$h" | grep -nE '\bb2[A-Z][A-Za-z]*|\bcv::|nlohmann|\bJson\b|YAML::|ompl::|cairo_|#include <(box2d|opencv2|nlohmann|yaml-cpp|ompl|cairo)' > "$work/hits"; then
    echo "${h#$inc/}:"; sed 's/^/  /' "$work/hits"; bad=1
  fi
done < <(find "$inc" -name '*.h' | sort)
[ $bad -eq 0 ] || { echo "installed headers with private types (above)"; exit 1; }
printf '#include <carry/carry.h>\n#include <carry/video.h>\nint main() { carry::sandbox::Scenario s; carry::sandbox::Simulation sim(s); sim.step(); return sim.state().time > 0 ? 0 : 1; }\n' > "$work/use.cpp"
g++ -std=c++17 -fsyntax-only -I"$inc" -I"$inc/carry" -I/usr/include/eigen3 "$work/use.cpp"
echo "$count installed headers: no Box2D, OpenCV or JSON type; <carry/carry.h> and <carry/video.h> compile with Eigen alone"
