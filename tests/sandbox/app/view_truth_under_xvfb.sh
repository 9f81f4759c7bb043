#!/usr/bin/env bash
# carry view tells the truth (issue 15), under Xvfb with real X input (xdotool):
#  - opened and saved untouched, paper_n6 and fig9 run exactly as their files do;
#  - at 60 simulated seconds the HUD's speed error is carry run's;
#  - a slider dragged with the mouse shows in the HUD in the frame it came in (or the next);
#  - --set controller.k=1000 diverges in the window and says so;
#  - a recording of 10 simulated seconds at speed 10 lasts 1 s (30 frames, +-1);
#  - r after the end of a run starts it again, running;
#  - a value typed with e (v_des=0.123) is the run's and the saved file's.
#   view_truth_under_xvfb.sh CARRY_EXE SOURCE_DIR
set -euo pipefail
carry=$1
src=$2
source "$(dirname "$0")/xvfb_session.sh"

# Starts carry view in the background with the given arguments; waits for its window.
open_view() {
  "$carry" view "$@" >"$work/view.log" 2>&1 &
  view_pid=$!
  timeout 20 xdotool search --sync --name '^carry view$' >/dev/null || fail "no window appeared"
  sleep 1
}
# Sends keys to the window (focused by a click on the status line, nothing there to edit).
keys() { xdotool key "$@"; }
quit_view() {
  xdotool key q
  for _ in $(seq 100); do kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$view_pid" 2>/dev/null && fail "carry view did not quit"
  wait "$view_pid" || fail "carry view exited with an error: $(tail -3 "$work/view.log")"
  view_pid=""
}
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

# At 60 simulated seconds the HUD's speed error (the text drawn, as --report-state logs
# it) is carry run's, within 0.1 % of v_des.
open_view "$src/assets/scenarios/paper_n6.yaml" --speed 50 --pause-at 60 --report-state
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

# A slider dragged: a click on the v_des slider's groove, right of its knob, pages it up.
# The HUD shows the new value in the frame the change came in, or the next.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --report-state
controls=$(xdotool search --name '^carry view - controls$' | head -1)
eval "$(xdotool getwindowgeometry --shell "$controls")"  # X, Y, WIDTH, HEIGHT
# The window says which sliders it made, in order, and how many lines the values panel above
# them has (12 + 18 px per line, video/window.cpp).
wait_log '^controls: '
controls_line=$(grep -m1 '^controls: ' "$work/view.log")
rows=$(printf '%s' "$controls_line" | sed -n 's/^controls: \([0-9]*\) sliders.*/\1/p')
lines=$(printf '%s' "$controls_line" | sed -n 's/.*, \([0-9]*\) text lines$/\1/p')
index=$(printf '%s' "$controls_line" | sed -n 's/.*(\(.*\)).*/\1/p' | tr ' ' '\n' | grep -n -x 'v_des' | cut -d: -f1)
[ -n "$rows" ] && [ -n "$lines" ] && [ -n "$index" ] || fail "no v_des slider reported: $controls_line"
panel=$((12 + 18 * lines))
row_h=$(( (HEIGHT - panel) / rows ))
xdotool mousemove $((X + WIDTH - 8)) $((Y + panel + (index - 1) * row_h + row_h / 2)) click 1
sleep 0.5
quit_view
change=$(grep -m1 'status: v_des = .* (slider)' "$work/view.log") || fail "the slider click changed nothing: $(grep status "$work/view.log")"
changed_at=$(printf '%s' "$change" | sed -n 's/^frame \([0-9]*\) .*/\1/p')
value=$(printf '%s' "$change" | sed -n 's/.*v_des = \([0-9.e-]*\) (slider).*/\1/p')
awk -v v="$value" 'BEGIN { exit !(v > 0.1005) }' || fail "the slider did not move v_des up: $change"
shown_at=$(awk -v v="$value" '/ HUD: speed / { s = $0; sub(/.*\(v_des /, "", s); sub(/\).*/, "", s);
  d = s - v; if (d < 0) d = -d; if (d < 6e-4) { print $2; exit } }' "$work/view.log")
[ -n "$shown_at" ] || fail "the HUD never showed v_des $value: $(grep ' HUD: speed' "$work/view.log" | tail -2)"
[ $((shown_at - changed_at)) -le 1 ] && [ "$shown_at" -ge "$changed_at" ] ||
  fail "the slider's v_des $value came in frame $changed_at, the HUD showed it in frame $shown_at"

# k = 1000: the window diverges and says so, as carry run does.
open_view "$src/assets/scenarios/paper_n6.yaml" --set controller.k=1000 --speed 20 --report-state
wait_log 'status: diverged at t = '
quit_view
grep -q 'status: diverged at t = ' "$work/view.log" || fail "k = 1000 did not say diverged: $(grep '^t = ' "$work/view.log")"
"$carry" run "$src/assets/scenarios/paper_n6.yaml" --out "$work/k1000" --set controller.k=1000 >/dev/null 2>&1 || true
grep -q '"diverged": true' "$work/k1000/summary.json" || fail "carry run did not diverge with k = 1000"

# An exact value typed with e: the run and the saved file have it, to the digit.
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --save "$work/typed.yaml" --report-state
keys e
# One key at a time, each once the window reports the text so far: typed 30 ms apart, the
# OpenCV highgui window lost one of these 11 keys under load (a CI run, 2026-12-16), so keys
# are never left pending two at a time (issue 29's GLFW window queues them).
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
open_view "$src/assets/scenarios/paper_n6.yaml" --paused --speed 10 --pause-at 10 --record "$work/rec" --report-state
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
open_view "$src/assets/scenarios/paper_n6.yaml" --set simulation.duration=20 --speed 10 --report-state
wait_log 'status: run ended at t = '
keys r
wait_log 'status: reset'  # logged in the frame that reset and stepped on
quit_view
state=$(grep '^t = ' "$work/view.log")
t=$(printf '%s' "$state" | sed -n 's/^t = \([0-9.e-]*\) s.*/\1/p')
awk -v t="$t" 'BEGIN { exit !(t > 0 && t < 20) }' || fail "r after the end did not run again: $state"

echo "PASS: untouched saves run as their files, the HUD at 60 s is carry run's, a slider change shows in the HUD in frame $shown_at (came in $changed_at), k = 1000 diverges and says so, a 10 s recording at x10 has $frames frames, r after the end runs"
