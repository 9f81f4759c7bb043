# Sourced after xvfb_session.sh by the scripts that drive carry view: open it, find its
# ImGui widgets by the on-screen rectangles --report-state prints ("widget NAME X Y W H",
# window pixels), and click, drag or type there with real X input (xdotool).
#   open_view ARGS...        starts carry view --report-state ARGS in the background
#   widget_center NAME       "X Y" in screen pixels of the widget's centre (waits for it)
#   click_widget NAME        a left click on it
#   type_into NAME TEXT      ctrl+click it (a number box turns into a text box), type TEXT, Enter
#   toggle PANEL INSIDE      a click on the panel's header; waits until its widget INSIDE is drawn or hidden
#   shot_widget NAME FILE    a screenshot of the widget's rectangle
#   same_pixels A B          true when two images have the same pixels
#   quit_view                q, and waits for a clean exit

open_view() {
  : >"$work/view.log"
  "$carry" view --report-state "$@" >"$work/view.log" 2>&1 &
  view_pid=$!
  win=$(timeout 20 xdotool search --sync --name '^carry view$' | head -1) || fail "no window appeared: $(tail -3 "$work/view.log")"
  eval "$(xdotool getwindowgeometry --shell "$win")"  # X, Y: the window's origin on the screen
  ox=$X oy=$Y
  wait_log '^widget run.play '
}

# The widget's last reported place, once the log has not moved it for 0.3 s (a panel that
# opens above it, or the column scrolling, moves it a frame or two later).
widget_center() {
  wait_log "^widget $1 [0-9]"
  local last="" now
  for _ in $(seq 50); do
    now=$(grep "^widget $1 " "$work/view.log" | tail -1)
    [ "$now" = "$last" ] && break
    last=$now
    sleep 0.3
  done
  case $now in *hidden) fail "widget $1 is not drawn (scrolled away or its panel closed)" ;; esac
  printf '%s\n' "$now" | awk -v ox="$ox" -v oy="$oy" '{ printf "%d %d\n", ox + $3 + $5 / 2, oy + $4 + $6 / 2 }'
}

shot_widget() {
  widget_center "$1" >/dev/null  # waits until it is drawn and steady
  local x y w h
  read -r x y w h < <(grep "^widget $1 " "$work/view.log" | tail -1 | awk '{ print $3, $4, $5, $6 }')
  import -window root -crop "${w}x${h}+$((ox + x))+$((oy + y))" +repage "$2"
}

same_pixels() { [ "$(compare -metric AE "$1" "$2" null: 2>&1)" = "0" ]; }

click_widget() {
  local xy
  xy=$(widget_center "$1")
  # shellcheck disable=SC2086
  xdotool mousemove $xy
  sleep 0.15  # ImGui sees the hover in one frame and the press in a later one
  xdotool click 1
  sleep 0.15
}

type_into() {
  local xy
  xy=$(widget_center "$1")
  # shellcheck disable=SC2086
  xdotool mousemove $xy
  sleep 0.15
  # Ctrl+click, not a double click: ImGui 1.86 sees the button once a frame, so two clicks
  # within one frame of a loaded machine are one, and the box never turns into a text box.
  xdotool keydown ctrl; sleep 0.1; xdotool click 1; sleep 0.1; xdotool keyup ctrl
  sleep 0.3
  xdotool key ctrl+a
  xdotool type --delay 60 "$2"
  xdotool key Return
  sleep 0.3
}

# Waits for a new line about INSIDE in the log: a state, not a time.
toggle() {
  local before
  before=$(grep -c "^widget $2 " "$work/view.log" || true)
  click_widget "panel.$1"
  for _ in $(seq 100); do [ "$(grep -c "^widget $2 " "$work/view.log" || true)" -gt "$before" ] && return 0; sleep 0.05; done
  fail "the $1 panel did not open or close"
}

quit_view() {
  xdotool mousemove "$ox" "$oy"  # off the panels: q goes to the scene, not a text box
  xdotool key q
  for _ in $(seq 100); do kill -0 "$view_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$view_pid" 2>/dev/null && fail "carry view did not quit"
  wait "$view_pid" || fail "carry view exited with an error: $(tail -3 "$work/view.log")"
  view_pid=""
}
