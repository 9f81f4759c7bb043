#!/usr/bin/env bash
# Integration test: an MP4 written by carry plays in a real browser. Headless
# Chromium loads it in an HTML <video> element and reports its duration and
# videoWidth, which must match what was asked for.
#   browser_plays_mp4.sh CARRY_EXE SOURCE_DIR
set -euo pipefail
carry=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 12 simulated seconds at 3 s per video second and 30 fps: 120 frames, 4.0 s.
"$carry" run "$src/assets/scenarios/paper_n6.yaml" --set simulation.duration=12 --out "$work" \
  --video "$work/run.mp4" --fps 30 --speed 3 --size 640x360 >/dev/null 2>&1

cat > "$work/page.html" <<'HTML'
<!doctype html>
<html><body><video id="v" src="run.mp4" muted preload="auto"></video>
<pre id="out">pending</pre>
<script>
const v = document.getElementById('v'), out = document.getElementById('out');
v.addEventListener('loadeddata', () => {
  out.textContent = 'RESULT ' + JSON.stringify({duration: v.duration, videoWidth: v.videoWidth,
                                                videoHeight: v.videoHeight});
});
v.addEventListener('error', () => { out.textContent = 'ERROR ' + (v.error ? v.error.code : '?'); });
</script></body></html>
HTML

browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "FAIL: chromium is not installed (install.sh installs it)"; exit 1; }
dom=$(timeout 60 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$work/profile" --allow-file-access-from-files --autoplay-policy=no-user-gesture-required \
  --virtual-time-budget=20000 --dump-dom "file://$work/page.html" 2>"$work/chromium.log" || true)
line=$(printf '%s' "$dom" | grep -o 'RESULT {[^}]*}' || true)
if [ -z "$line" ]; then
  echo "FAIL: the browser did not load the video:"
  printf '%s\n' "$dom" | grep -o '<pre id="out">[^<]*' || true
  tail -5 "$work/chromium.log"
  exit 1
fi
echo "$line"
duration=$(printf '%s' "$line" | sed -n 's/.*"duration":\([0-9.eE+-]*\).*/\1/p')
width=$(printf '%s' "$line" | sed -n 's/.*"videoWidth":\([0-9]*\).*/\1/p')
height=$(printf '%s' "$line" | sed -n 's/.*"videoHeight":\([0-9]*\).*/\1/p')
if awk -v d="$duration" 'BEGIN { exit !(d >= 3.95 && d <= 4.05) }' && [ "$width" = 640 ] && [ "$height" = 360 ]; then
  echo "PASS: duration $duration s, ${width}x${height}"
else
  echo "FAIL: expected 4.0 s at 640x360, got duration $duration s, ${width}x${height}"
  exit 1
fi
