#!/usr/bin/env bash
# carry view tells the truth (issue 15), under Xvfb with real X input (xdotool):
#  - opened and saved untouched, paper_n6 and fig9 run exactly as their files do;
#  - at 60 simulated seconds the HUD's speed error is carry run's;
#  - a value dragged with the mouse in the Scenario panel shows in the HUD in the frame it came in (or the next);
#  - --set controller.k=1000 diverges in the window and says so;
#  - a recording of 10 simulated seconds at speed 10 lasts 1 s (30 frames, +-1);
#  - r after the end of a run starts it again, running;
#  - a value typed with e (v_des=0.123) is the run's and the saved file's.
#   view_truth_under_xvfb.sh CARRY_EXE SOURCE_DIR
set -euo pipefail
carry=$1
src=$2
source "$(dirname "$0")/xvfb_session.sh"

source "$(dirname "$0")/view_widgets.sh"  # open_view (with --report-state), quit_view
keys() { xdotool key "$@"; }
summary_numbers() {  # the run's outcome, without what names the file or times the machine
  grep -vE '"(scenario|wall_seconds|realtime_factor|version)"' "$1/summary.json"
}

# Untouched and saved: the saved file runs exactly as the original.
for file in scenarios/paper_n6 courses/fig9; do
  name=$(basename "$file")
  open_view "$src/assets/$file.yaml" --paused --save "$work/$name.yaml"
  keys s
  for _ in $(seq 50); do [ -s "$work/$name.yaml" ] && break; sleep 0.1; done
  quit_view
  [ -s "$work/$name.yaml" ] || fail "$name: nothing saved"
  "$carry" run "$src/assets/$file.yaml" --out "$work/a_$name" --set simulation.duration=30 >/dev/null
  "$carry" run "$work/$name.yaml" --out "$work/b_$name" --set simulation.duration=30 >/dev/null
  diff <(summary_numbers "$work/a_$name") <(summary_numbers "$work/b_$name") >/dev/null ||
    fail "$name: the saved file runs differently: $(diff <(summary_numbers "$work/a_$name") <(summary_numbers "$work/b_$name") | head -6)"
  grep -q '^description:' "$work/$name.yaml" || fail "$name: description dropped"
done

# At 60 simulated seconds the HUD's speed error (the text drawn, as logs
# it) is carry run's, within 0.1 % of v_des.
open_view "$src/assets/scenarios/paper_n6.yaml" --speed 50 --pause-at 60
wait_log 'status: paused at t = 60 s'
quit_view
state=$(grep '^t = ' "$work/view.log") || fail "no state reported: $(tail -2 "$work/view.log")"
printf '%s' "$state" | grep -q '^t = 60 s' || fail "not paused at 60 s: $state"
hud=$(grep ' HUD: speed ' "$work/view.log" | tail -1)
window_error=$(printf '%s' "$hud" | sed -n 's/.*error \([-+0-9.]*\) %.*/\1/p')
[ -n "$window_error" ] || fail "no speed error in the HUD: $hud"
"$carry" run "$src/assets/scenarios/paper_n6.yaml" --out "$work/run60" --set simulation.duration=60 >/dev/null
run_error=$(sed -n 's/.*"final_speed_error_fraction": \([-0-9.e]*\).*/\1/p' "$work/run60/summary.json")
awk -v w="$window_error" -v r="$run_error" 'BEGIN { d = w - 100 * r; if (d < 0) d = -d; exit !(d < 0.1) }' ||
  fail "HUD speed error $window_error % against carry run's $(awk -v r="$run_error" 'BEGIN{print 100*r}') % ($hud)"

# A value dragged: the v_des box of the Scenario panel, found where the window says it drew
# it, dragged 40 px to the right with the button held. The HUD shows the new value in the
# frame the change came in, or the next.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused
read -r vx vy <<<"$(widget_center task.v_des)"
xdotool mousemove "$vx" "$vy"; sleep 0.2; xdotool mousedown 1; sleep 0.2
for dx in 5 10 15 20 25 30 35 40; do xdotool mousemove $((vx + dx)) "$vy"; sleep 0.05; done
xdotool mouseup 1
sleep 0.5
quit_view
change=$(grep -m1 'status: v_des = ' "$work/view.log") || fail "the drag changed nothing: $(grep status "$work/view.log")"
changed_at=$(printf '%s' "$change" | sed -n 's/^frame \([0-9]*\) .*/\1/p')
value=$(printf '%s' "$change" | sed -n 's/.*v_des = \([0-9.e-]*\)$/\1/p')
awk -v v="$value" 'BEGIN { exit !(v > 0.1) }' || fail "the drag did not move v_des up: $change"
shown_at=$(awk -v v="$value" '/ HUD: speed / { s = $0; sub(/.*\(v_des /, "", s); sub(/\).*/, "", s);
  d = s - v; if (d < 0) d = -d; if (d < 6e-4) { print $2; exit } }' "$work/view.log")
[ -n "$shown_at" ] || fail "the HUD never showed v_des $value: $(grep ' HUD: speed' "$work/view.log" | tail -2)"
[ $((shown_at - changed_at)) -le 1 ] && [ "$shown_at" -ge "$changed_at" ] ||
  fail "the dragged v_des $value came in frame $changed_at, the HUD showed it in frame $shown_at"
last=$(grep 'status: v_des = ' "$work/view.log" | tail -1 | sed -n 's/.*v_des = \([0-9.e-]*\)$/\1/p')
awk -v v="$last" 'BEGIN { exit !(v > 0.105 && v < 0.14) }' || fail "a 40 px drag took v_des to $last, not 0.1 + 40 x 0.0005"

# k = 1000: the window diverges and says so, as carry run does.
open_view "$src/assets/scenarios/paper_n6.yaml" --set controller.k=1000 --speed 20
wait_log 'status: diverged at t = '
quit_view
grep -q 'status: diverged at t = ' "$work/view.log" || fail "k = 1000 did not say diverged: $(grep '^t = ' "$work/view.log")"
"$carry" run "$src/assets/scenarios/paper_n6.yaml" --out "$work/k1000" --set controller.k=1000 >/dev/null 2>&1 || true
grep -q '"diverged": true' "$work/k1000/summary.json" || fail "carry run did not diverge with k = 1000"

# An exact value typed with e: the run and the saved file have it, to the digit.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --save "$work/typed.yaml"
keys e
# One key at a time, each once the window reports the text so far (the OpenCV window this one
# replaced lost keys typed 30 ms apart under load; GLFW queues them, and the test still waits).
typed=""
for ch in v _ d e s = 0 . 1 2 3; do
  case $ch in _) key=underscore ;; =) key=equal ;; .) key=period ;; *) key=$ch ;; esac
  keys "$key"
  typed="$typed$ch"
  wait_log "entry: $(printf '%s' "$typed" | sed 's/[.]/\\./g')\$"
done
keys Return
wait_log 'status: v_des=0\.123 (typed)'
keys s
for _ in $(seq 50); do [ -s "$work/typed.yaml" ] && break; sleep 0.1; done
quit_view
grep -qE 'v_des: 0\.123( |$)' "$work/typed.yaml" || fail "the typed v_des is not in the saved file: $(grep v_des "$work/typed.yaml")"
grep -q 'v_des 0.123 m/s' "$work/view.log" || fail "the run does not have the typed v_des: $(grep '^t = ' "$work/view.log")"

# A recording of 10 simulated seconds at speed 10: 1 s of video at 30 fps.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --speed 10 --pause-at 10 --record "$work/rec"
keys m
wait_log 'status: recording'
keys space
wait_log 'status: paused at t = 10 s'
keys m
sleep 0.5
quit_view
[ -s "$work/rec_1.mp4" ] || fail "no recording"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/rec_1.mp4")
[ "$frames" -ge 29 ] && [ "$frames" -le 31 ] || fail "10 simulated seconds at speed 10 gave $frames frames, not 30 +- 1"

# r after the end runs again.
open_view "$src/assets/scenarios/paper_n6.yaml" --set simulation.duration=20 --speed 10
wait_log 'status: run ended at t = '
keys r
wait_log 'status: reset'  # logged in the frame that reset and stepped on
quit_view
state=$(grep '^t = ' "$work/view.log")
t=$(printf '%s' "$state" | sed -n 's/^t = \([0-9.e-]*\) s.*/\1/p')
awk -v t="$t" 'BEGIN { exit !(t > 0 && t < 20) }' || fail "r after the end did not run again: $state"

echo "PASS: untouched saves run as their files, the HUD at 60 s is carry run's, a dragged v_des shows in the HUD in frame $shown_at (came in $changed_at), k = 1000 diverges and says so, a 10 s recording at x10 has $frames frames, r after the end runs"
