# Sourced by the Xvfb tests: a work folder, a private X server on a free display, and
# cleanup of both (and of a carry view in $view_pid) on exit. Defines fail().
work=$(mktemp -d)
display=":$((90 + RANDOM % 400))"
cleanup() {
  [ -n "${view_pid:-}" ] && kill "$view_pid" 2>/dev/null || true
  [ -n "${xvfb_pid:-}" ] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; [ -f "$work/view.log" ] && tail -5 "$work/view.log"; exit 1; }

# A free display: try a few numbers, in case one is taken.
for attempt in 1 2 3 4 5; do
  Xvfb "$display" -screen 0 1700x1000x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  export DISPLAY=$display
  for _ in $(seq 50); do xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done
  xdotool getmouselocation >/dev/null 2>&1 && break
  kill "$xvfb_pid" 2>/dev/null || true
  display=":$((90 + RANDOM % 400))"
done
xdotool getmouselocation >/dev/null 2>&1 || fail "Xvfb did not start: $(tail -2 "$work/xvfb.log")"
