#!/usr/bin/env bash
# End-to-end test of `carry view` under Xvfb with real X input (xdotool):
# pause, single step, add an obstacle by a click, drag an obstacle, toggle the
# repulsive term, save, quit. Screenshots (ImageMagick's import) show the new
# obstacle where it was clicked; the saved course holds it at the clicked world
# position, computed here from the camera given on the command line.
#   view_under_xvfb.sh CARRY_EXE SOURCE_DIR
set -euo pipefail
carry=$1
src=$2
source "$(dirname "$0")/xvfb_session.sh"

# Camera: world (10, 0) at the centre of the 819 x 720 world view, 40 px per metre,
# so pixel (x, y) is world (10 + (x - 409.5) / 40, -(y - 360) / 40).
"$carry" view "$src/assets/courses/fig9.yaml" --center 10,0 --scale 40 --save "$work/saved.yaml" \
  --record "$work/rec" --report-state >"$work/view.log" 2>&1 &
view_pid=$!
win=$(timeout 20 xdotool search --sync --name '^carry view$' | head -1) || fail "no window appeared"
sleep 1.5
geometry=$(xdotool getwindowgeometry "$win")
ox=$(printf '%s' "$geometry" | sed -n 's/.*Position: \([0-9]*\),\([0-9]*\).*/\1/p')
oy=$(printf '%s' "$geometry" | sed -n 's/.*Position: \([0-9]*\),\([0-9]*\).*/\2/p')
pixel() { convert "$1" -format "%[pixel:p{$(($2 + ox)),$(($3 + oy))}]" info:; }
shot() { import -window root "$work/$1.png"; }
hud() { convert "$work/$1.png" -crop "200x24+$((ox + 8))+$((oy + 8))" "$work/$1_hud.png"; }

# Pause: the clock stands still.
xdotool mousemove $((ox + 600)) $((oy + 650))
xdotool key space
wait_log 'status: paused'
sleep 0.2; shot paused1; sleep 0.7; shot paused2
hud paused1; hud paused2
[ "$(compare -metric AE "$work/paused1_hud.png" "$work/paused2_hud.png" null: 2>&1 || true)" = "0" ] || fail "time moved while paused"
# Single step: it moves by one step.
xdotool key period
wait_log 'status: stepped 0.1 s'
sleep 0.2; shot stepped; hud stepped
[ "$(compare -metric AE "$work/paused2_hud.png" "$work/stepped_hud.png" null: 2>&1 || true)" != "0" ] || fail "a single step changed nothing"

# Add an obstacle by a click on empty floor at pixel (300, 560): world (7.2625, -5.0).
[ "$(pixel "$work/stepped.png" 300 560)" != "srgb(120,120,120)" ] || fail "the floor there is not empty"
xdotool mousemove $((ox + 300)) $((oy + 560)) click 1
wait_log 'status: added a circle'
sleep 0.2; shot added
[ "$(pixel "$work/added.png" 300 560)" = "srgb(120,120,120)" ] || fail "no obstacle drawn where clicked: $(pixel "$work/added.png" 300 560)"

# Drag fig9's circle at (10, -1) (pixel 410, 400) down by 80 px: to (10, -3).
xdotool mousemove $((ox + 410)) $((oy + 400)) mousedown 1
for dy in 10 20 30 40 50 60 70 80; do xdotool mousemove $((ox + 410)) $((oy + 400 + dy)); sleep 0.05; done
xdotool mouseup 1
wait_log 'status: obstacle moved'
sleep 0.2; shot dragged
[ "$(pixel "$work/dragged.png" 410 480)" = "srgb(120,120,120)" ] || fail "the dragged obstacle is not at its new place"
[ "$(pixel "$work/dragged.png" 410 400)" != "srgb(120,120,120)" ] || fail "the dragged obstacle is still at its old place"

# Repulsive term off, save, quit.
xdotool key a
sleep 0.3
xdotool key s
for _ in $(seq 50); do [ -s "$work/saved.yaml" ] && break; sleep 0.1; done
[ -s "$work/saved.yaml" ] || fail "nothing saved"
xdotool key q
for _ in $(seq 50); do kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$view_pid" 2>/dev/null; then fail "carry view did not quit"; fi
wait "$view_pid" || fail "carry view exited with $?"
view_pid=""

# The saved file: a course carry accepts, with the new circle at the clicked spot
# and the dragged one moved, and the repulsive term off.
"$carry" validate "$work/saved.yaml" >/dev/null || fail "carry does not accept the saved course"
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= t) }'; }
found_new=0 found_moved=0
while IFS= read -r line; do
  x=$(printf '%s' "$line" | sed -n 's/.*center: \[\([-0-9.e]*\), \([-0-9.e]*\)\].*/\1/p')
  y=$(printf '%s' "$line" | sed -n 's/.*center: \[\([-0-9.e]*\), \([-0-9.e]*\)\].*/\2/p')
  [ -n "$x" ] || continue
  if near "$x" 7.2625 0.05 && near "$y" -5.0 0.05; then found_new=1; fi
  if near "$x" 10.0 0.05 && near "$y" -3.0 0.05; then found_moved=1; fi
done < <(grep -E 'type: circle' "$work/saved.yaml")
[ $found_new = 1 ] || fail "the saved course lacks the obstacle at (7.26, -5.0): $(grep circle "$work/saved.yaml")"
[ $found_moved = 1 ] || fail "the saved course lacks the dragged obstacle at (10, -3)"
grep -A1 '^avoidance:' "$work/saved.yaml" | grep -q 'enabled: false' || fail "the repulsive term was not switched off"
# No slider was touched: the file's gains come back as they were (fig9: k 0.2,
# Gamma 0.6, v_des 0.1, gain 1.0, influence 1.5), not the sliders' rounded positions.
for kv in "k: 0.2" "v_des: 0.1" "gain: 1" "influence: 1.5"; do
  grep -Eq "(^| |\{)$kv(,|\}|$)" "$work/saved.yaml" || fail "the window changed a value nobody touched: expected '$kv' in $(grep -E 'k:|v_des|gain|influence' "$work/saved.yaml")"
done
grep -Eq "gamma: \[0.6, 0.6, 0.6, 0.6\]|gamma: 0.6" "$work/saved.yaml" || fail "Gamma changed: $(grep gamma "$work/saved.yaml")"
echo "PASS: pause, step, click-add, drag, toggle, save and quit all checked; untouched values kept"
