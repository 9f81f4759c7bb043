# Sourced by the Xvfb tests: a work folder, a private X server, and cleanup of both
# (and of a carry view in $view_pid) on exit. Defines fail().
#
# The server picks its own free display (-displayfd) and writes the number only once it
# listens. Picking a number here and probing it is racy: two tests beside each other
# under ctest -j2 could choose the same number, the second Xvfb exits with "Server is
# already active", the second test's probe succeeds on the first test's server, and
# when the first test ends and stops its server the second fails with "Can't open
# display" (issue 22; reproduced by starting two servers on one number). -noreset keeps
# the server from resetting whenever its last client disconnects.
work=$(mktemp -d)
cleanup() {
  [ -n "${view_pid:-}" ] && kill "$view_pid" 2>/dev/null || true
  [ -n "${xvfb_pid:-}" ] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; [ -f "$work/view.log" ] && tail -5 "$work/view.log"; exit 1; }
# Waits until carry view's --report-state log ($work/view.log) has a line matching the
# pattern: a state, not a fixed time (a loaded machine draws fewer frames a second). The
# line is written after the frame that shows the state went to the window.
wait_log() {
  for _ in $(seq 600); do grep -q -- "$1" "$work/view.log" && return 0; sleep 0.1; done
  fail "waited 60 s for '$1': $(tail -3 "$work/view.log")"
}

Xvfb -displayfd 3 -screen 0 1700x1000x24 -nolisten tcp -noreset 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do grep -q '^[0-9][0-9]*$' "$work/display" 2>/dev/null && break; sleep 0.1; done
grep -q '^[0-9][0-9]*$' "$work/display" || fail "Xvfb did not start: $(tail -2 "$work/xvfb.log")"
export DISPLAY=":$(cat "$work/display")"
xdotool getmouselocation >/dev/null 2>&1 || fail "Xvfb on $DISPLAY does not answer: $(tail -2 "$work/xvfb.log")"
