#!/usr/bin/env bash
# The window's Dear ImGui panels under Xvfb, each widget clicked where the window says it
# drew it (--report-state's "widget NAME X Y W H"), with real X input (xdotool):
#  - Play / Pause and Step buttons; an exact k typed into its box; a refused value says why;
#  - the panel column, kept by the window between the frames it does not change in, still
#    shows the clock moving while running and the step when paused;
#  - the control-law combo switches the law (the HUD names it), the range ring switched on and
#    resized in the Sensors panel; Save writes all of it, and carry accepts the file;
#  - a robot clicked in the scene is picked (the Robot panel shows it), h opens the help;
#  - the window resized (to odd sides): the scene drawn at its new size, the panels at the
#    new edge, a recording begun before at the size it began with, one begun after at the
#    new size made even;
#  - an obstacle deleted from the Obstacles panel's list, one added by its button (refused on
#    the team's start, where a file could not have it); Save to a path typed in the Run panel;
#  - an obstacle dragged onto the team's start is refused and goes back;
#  - without a display, or without an OpenGL context (no driver; OpenGL 2.1), carry view says
#    so and exits 1.
#   view_panels_under_xvfb.sh CARRY_EXE SOURCE_DIR
set -euo pipefail
carry=$1
src=$2
source "$(dirname "$0")/xvfb_session.sh"
source "$(dirname "$0")/view_widgets.sh"


# Run panel and Scenario panel on paper_n6.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --save "$work/panels.yaml"
shot_widget run.clock "$work/clock0.png"
click_widget run.play
wait_log 'status: running'
sleep 0.5; shot_widget run.clock "$work/clock1.png"
sleep 0.5; shot_widget run.clock "$work/clock2.png"
same_pixels "$work/clock1.png" "$work/clock2.png" && fail "the Run panel's clock did not move while running"
click_widget run.play
wait_log 'status: paused$'
sleep 0.3; shot_widget run.clock "$work/clock3.png"
click_widget run.step
wait_log 'status: stepped 0.1 s'
sleep 0.3; shot_widget run.clock "$work/clock4.png"
same_pixels "$work/clock3.png" "$work/clock4.png" && fail "the Run panel's clock does not show the step"
same_pixels "$work/clock0.png" "$work/clock1.png" && fail "the Run panel's clock did not leave t = 0"
type_into controller.k 0.35
wait_log 'status: k = 0.35$'
type_into controller.lambda 0  # lambda > 0: the box takes it, the run refuses it
wait_log 'status: refused: .*lambda'
click_widget controller.law
click_widget controller.law.pi
wait_log 'status: control law pi'
wait_log 'HUD: .*PI'
toggle sensors sensing.rays
click_widget sensing.enabled
wait_log 'status: range ring on'
type_into sensing.rays 36
wait_log 'status: sensing rays = 36$'
click_widget run.save
wait_log "status: saved $work/panels.yaml"
# A robot clicked in the scene: picked, its panel open; h opens the help.
robot=$(grep ' robots: ' "$work/view.log" | tail -1 | awk '{ print $4 }' | tr ',' ' ')
read -r rx ry <<<"$robot"
xdotool mousemove $((ox + rx)) $((oy + ry)); sleep 0.2; xdotool click 1
wait_log 'status: robot 1 picked'
wait_log '^widget robot.deselect [0-9]'
xdotool key h
wait_log '^widget help.keys [0-9]'
quit_view
"$carry" validate "$work/panels.yaml" >/dev/null || fail "carry does not accept the saved file"
grep -Eq 'kind: pi' "$work/panels.yaml" || fail "the law switched in the window is not in the file: $(grep -A2 '^controller' "$work/panels.yaml")"
grep -Eq 'rays: 36' "$work/panels.yaml" || fail "the rays typed in the window are not in the file: $(grep -A3 '^sensing' "$work/panels.yaml")"

# The window resized: the scene is drawn at the size it has room for, the panel column moves
# with the window's edge and takes clicks there.
# A recording begun before keeps its size (1280 x 720), the frames scaled to it; one begun
# after takes the new size, its odd sides made even (H.264 has no odd ones).
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --record "$work/resize"
click_widget run.record
wait_log 'status: recording'
xdotool windowsize "$win" 1301 801
wait_log 'status: view 901 x 801 px'
wait_log '^widget run.play 90[0-9] '
click_widget run.play
wait_log 'status: running'
sleep 1
click_widget run.record
wait_log 'status: saved .*resize_1.mp4'
click_widget run.record
wait_log 'status: recording .*resize_2.mp4'
sleep 1
click_widget run.record
wait_log 'status: saved .*resize_2.mp4'
video_size() { ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$1"; }
[ "$(video_size "$work/resize_1.mp4")" = "1280,720" ] ||
  fail "the recording across the resize is $(video_size "$work/resize_1.mp4"), not 1280,720"
[ "$(video_size "$work/resize_2.mp4")" = "900,800" ] ||
  fail "the recording after the resize is $(video_size "$work/resize_2.mp4"), not 900,800"
import -window root -crop 1301x801+"$ox"+"$oy" +repage "$work/resized.png"
pixel() { convert "$work/resized.png" -crop "1x1+$1+$2" -format '%[fx:int(255*r)],%[fx:int(255*g)],%[fx:int(255*b)]' info:; }
# The status line (24 px, white, a grey rule on top) at the bottom of the 801 px scene.
[ "$(pixel 5 777)" = "200,200,200" ] && [ "$(pixel 5 791)" = "255,255,255" ] ||
  fail "the resized scene's status line is not at its bottom: $(pixel 5 777) at y = 777, $(pixel 5 791) at y = 791"
quit_view

# Obstacles panel on fig9 (three obstacles): delete the first from the list, add one by the button.
open_view "$src/assets/courses/fig9.yaml" --paused --save "$work/obstacles.yaml"
toggle obstacles obstacles.add
click_widget obstacles.delete.1
wait_log 'status: obstacle deleted'
wait_log '^widget obstacles.delete.3 hidden'
click_widget obstacles.add  # the view's centre is the team's start: a file could not have it there
wait_log 'status: refused: .*overlaps the payload'
xdotool mousemove "$ox" "$oy"
for _ in 1 2 3 4; do xdotool key Right; done  # the camera 240 px on, ahead of the team
sleep 0.3
click_widget obstacles.add
wait_log 'status: added a circle at'
added=$(grep 'status: added a circle at' "$work/view.log" | tail -1 | sed -n 's/.*at (\(.*\), \(.*\))$/\1 \2/p')
click_widget run.save
wait_log "status: saved $work/obstacles.yaml"
type_into run.save_path "$work/renamed.yaml"  # Save writes where the Run panel says
click_widget run.save
wait_log "status: saved $work/renamed.yaml"
quit_view
cmp -s "$work/obstacles.yaml" "$work/renamed.yaml" || fail "the file saved under the typed path differs"
grep -q 'center: \[5, 0.9\]' "$work/obstacles.yaml" && fail "the deleted circle at (5, 0.9) is still in the file"
grep -q 'center: \[10, -1\]' "$work/obstacles.yaml" || fail "the second circle is gone: $(grep -A6 '^course' "$work/obstacles.yaml")"
read -r ax ay <<<"$added"
line=$(grep 'radius: 0.25' "$work/obstacles.yaml") || fail "no added circle (radius 0.25) in the file: $(grep -A6 '^course' "$work/obstacles.yaml")"
read -r fx fy <<<"$(printf '%s' "$line" | sed -n 's/.*center: \[\([^,]*\), \([^]]*\)\].*/\1 \2/p')"
awk -v a="$ax" -v b="$ay" -v x="$fx" -v y="$fy" 'BEGIN { d = (a - x) ^ 2 + (b - y) ^ 2; exit !(d < 1e-4) }' ||
  fail "the circle added at ($ax, $ay) is at ($fx, $fy) in the file"

# fig9's circle at (10, -1) dragged onto the team's start (pixel x = 409.5 + 40 (x - 5),
# y = 360 - 40 y): refused, and back where it was.
open_view "$src/assets/courses/fig9.yaml" --paused --center 5,0 --scale 40 --save "$work/dragged.yaml"
xdotool mousemove $((ox + 610)) $((oy + 400)) mousedown 1
for x in 560 510 460 410 360 310 260 210; do xdotool mousemove $((ox + x)) $((oy + 360)); sleep 0.05; done
xdotool mouseup 1
wait_log 'status: refused: .*overlaps the payload'
xdotool key s
wait_log "status: saved $work/dragged.yaml"
quit_view
grep -q 'center: \[10, -1\]' "$work/dragged.yaml" || fail "the refused drop did not put the circle back: $(grep -A4 '^course' "$work/dragged.yaml")"

# No display: a message and exit code 1, never a crash.
set +e
env -u DISPLAY "$carry" view "$src/assets/scenarios/paper_n6.yaml" >"$work/nodisplay.txt" 2>&1
rc_unset=$?
DISPLAY=:9999 "$carry" view "$src/assets/scenarios/paper_n6.yaml" >"$work/baddisplay.txt" 2>&1
rc_bad=$?
# A display but no OpenGL context: Mesa finds no driver, or offers less than the panels' GL 3.
LIBGL_DRIVERS_PATH=/nonexistent "$carry" view "$src/assets/scenarios/paper_n6.yaml" >"$work/nogl.txt" 2>&1
rc_nogl=$?
MESA_GL_VERSION_OVERRIDE=2.1 "$carry" view "$src/assets/scenarios/paper_n6.yaml" >"$work/oldgl.txt" 2>&1
rc_oldgl=$?
set -e
[ $rc_unset = 1 ] && grep -q 'carry view needs a window: no display' "$work/nodisplay.txt" ||
  fail "without DISPLAY: exit $rc_unset, $(cat "$work/nodisplay.txt")"
[ $rc_bad = 1 ] && grep -q "cannot open X display ':9999'" "$work/baddisplay.txt" ||
  fail "with a display that is not there: exit $rc_bad, $(cat "$work/baddisplay.txt")"
[ $rc_nogl = 1 ] && grep -q 'carry view needs a window: cannot make an OpenGL window' "$work/nogl.txt" ||
  fail "without an OpenGL driver: exit $rc_nogl, $(cat "$work/nogl.txt")"
[ $rc_oldgl = 1 ] && grep -q "carry view needs a window: the OpenGL context cannot run Dear ImGui's OpenGL 3 backend" "$work/oldgl.txt" ||
  fail "with OpenGL 2.1: exit $rc_oldgl, $(cat "$work/oldgl.txt")"
echo "PASS: play, pause, step, typed k, refused lambda, law combo, sensors, save, robot pick, help, obstacle list, typed save path, refused drop, resize, no display, no OpenGL context"
