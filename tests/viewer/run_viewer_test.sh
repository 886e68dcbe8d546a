#!/usr/bin/env bash
# The ctest test labelled `viewer`: a short default run (t_end a multiple of the snapshot interval),
# then tests/viewer/paraview_reads_snapshots.py under pvpython on a private Xvfb display.
# Usage: run_viewer_test.sh KEEL_BINARY WORK_DIR. pvpython or Xvfb missing is a failure: the test
# set-up (scripts/install_deps.sh) installs them.
set -euo pipefail
keel="$1"
work="$2"
for tool in pvpython Xvfb; do
  if ! command -v "$tool" >/dev/null; then
    echo "viewer test: $tool not found (Debian packages paraview, python3-paraview, xvfb: scripts/install_deps.sh)" >&2
    exit 1
  fi
done
rm -rf "$work"
mkdir -p "$work"
"$keel" run --out "$work/out" --set case.t_end=0.02 --threads 1 --no-progress >"$work/keel.log"

# a server of its own (xvfb-run -a races other servers for a display): Xvfb picks a free display
# and writes its number once it accepts clients
Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  [ -s "$work/display" ] && break
  sleep 0.1
done
display=$(tr -d '[:space:]' <"$work/display")
# Debian's ParaView 5.11 now and then fails to open the X display that xdpyinfo opens every time
# ("bad X server connection", SIGABRT; about 1 run in 3 on a loaded 2-core machine): that start-up
# failure alone is retried, up to three times; any other failure fails the test.
for attempt in 1 2 3; do
  status=0
  DISPLAY=":$display" pvpython "$(dirname "$0")/paraview_reads_snapshots.py" "$work/out" "$work/particles.png" \
    >"$work/pvpython.log" 2>&1 || status=$?
  cat "$work/pvpython.log"
  if [ "$status" -eq 0 ] || ! grep -q "bad X server connection" "$work/pvpython.log"; then exit "$status"; fi
  echo "viewer test: pvpython could not open the display (attempt $attempt), retrying" >&2
done
exit "$status"
