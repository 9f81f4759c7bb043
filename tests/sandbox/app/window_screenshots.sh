#!/usr/bin/env bash
# The screenshots of docs/window.md: carry view on the dense course (25 obstacles, the
# realistic 72-ray ring) under Xvfb, paused at t = 60 s, each panel opened in turn by a real
# click on its header, a robot picked and another hovered.
#   window_screenshots.sh CARRY_EXE SOURCE_DIR OUT_DIR
set -euo pipefail
carry=$1
src=$2
out=$3
mkdir -p "$out"
source "$(dirname "$0")/xvfb_session.sh"
source "$(dirname "$0")/view_widgets.sh"

shot() {  # the window only
  import -window root -crop "${WIDTH}x${HEIGHT}+${ox}+${oy}" +repage "$out/$1.png"
  echo "wrote $out/$1.png"
}

open_view "$src/assets/courses/dense.yaml" --speed 20 --pause-at 60
wait_log 'status: paused at t = 60 s'
sleep 0.5
shot run_scenario

# Robot 1 picked (its rays in full, its readings in the Robot panel), the Scenario panel closed.
toggle scenario controller.k
robot=$(grep ' robots: ' "$work/view.log" | tail -1 | awk '{ print $4 }' | tr ',' ' ')
read -r rx ry <<<"$robot"
xdotool mousemove $((ox + rx)) $((oy + ry)); sleep 0.2; xdotool click 1
wait_log 'status: robot 1 picked'
wait_log '^widget robot.deselect [0-9]'
xdotool mousemove $((ox + 5)) $((oy + 5)); sleep 0.5
shot robot
# Robot 4 under the mouse: its readings as a tooltip.
robot=$(grep ' robots: ' "$work/view.log" | tail -1 | awk '{ print $7 }' | tr ',' ' ')
read -r rx ry <<<"$robot"
xdotool mousemove $((ox + rx)) $((oy + ry)); sleep 0.6
shot hover
toggle robot robot.deselect

for pair in sensors:sensing.rays floor:floor.mu_f obstacles:obstacles.add camera:camera.fit; do
  panel=${pair%%:*} inside=${pair#*:}
  toggle "$panel" "$inside"
  xdotool mousemove $((ox + 5)) $((oy + 5)); sleep 0.3
  shot "$panel"
  toggle "$panel" "$inside"
done
xdotool key h  # the help panel, as the key opens it
sleep 0.5
shot help
quit_view
