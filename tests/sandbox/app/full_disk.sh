#!/bin/bash
# Failed writes on a real full disk: a small tmpfs mounted here (needs root). Every
# output that cannot be written whole is named with its reason, the exit status is 1,
# the telemetry keeps whole rows only, and no temporary file is left behind.
# usage: full_disk.sh CARRY SOURCE_DIR
set -u
carry=$1; src=$2
if [ "$(id -u)" != 0 ]; then echo "SKIP: mounting a tmpfs needs root"; exit 0; fi
mnt=$(mktemp -d)
if ! mount -t tmpfs -o size=300k tmpfs "$mnt" 2>/dev/null; then echo "SKIP: cannot mount a tmpfs"; rmdir "$mnt"; exit 0; fi
trap 'umount "$mnt"; rmdir "$mnt"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. Telemetry, video and summary on a disk that fills during the run.
"$carry" run "$src/assets/scenarios/paper_n3.yaml" --out "$mnt/a" --video "$mnt/a/v.mp4" --speed 50 \
  >"$mnt/../full_disk_out.$$" 2>"$mnt/../full_disk_err.$$"
rc=$?; err=$(cat "$mnt/../full_disk_err.$$"); rm -f "$mnt/../full_disk_out.$$" "$mnt/../full_disk_err.$$"
[ $rc = 1 ] || fail "exit $rc on a full disk, expected 1"
for f in telemetry.csv v.mp4 summary.json; do
  grep -q "$mnt/a/$f" <<<"$err" || fail "the error does not name $f: $err"
done
grep -q "No space left on device" <<<"$err" || fail "no reason given: $err"
header=$(head -1 "$mnt/a/telemetry.csv" | awk -F, '{print NF}')
awk -F, -v n="$header" 'NF != n { bad = 1 } END { exit bad }' "$mnt/a/telemetry.csv" || fail "a half row in telemetry.csv"
[ "$(tail -c1 "$mnt/a/telemetry.csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "telemetry.csv does not end with a whole row"
ls -a "$mnt/a" | grep -q tmp && fail "a temporary file was left: $(ls -a "$mnt/a")"
rm -rf "$mnt/a"

# 2. Only the summary fails: the disk is nearly full before the run, telemetry is off.
head -c 295k /dev/zero > "$mnt/filler" 2>/dev/null
"$carry" run "$src/assets/scenarios/paper_n3.yaml" --out "$mnt/b" --set outputs.telemetry= \
  --set simulation.duration=5 >/dev/null 2>"$mnt/../full_disk_err.$$"
rc=$?; err=$(cat "$mnt/../full_disk_err.$$"); rm -f "$mnt/../full_disk_err.$$"
[ $rc = 1 ] || fail "exit $rc when the summary cannot be written, expected 1"
grep -q "$mnt/b/summary.json: cannot write" <<<"$err" || fail "the error does not name summary.json: $err"
ls -a "$mnt/b" | grep -q tmp && fail "a temporary file was left: $(ls -a "$mnt/b")"
echo "ok: full-disk failures named, exit 1, whole rows, no temporary files"
