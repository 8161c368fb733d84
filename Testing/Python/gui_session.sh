#!/bin/sh
# Runs inside xvfb-run: starts the ParaView GUI with a start-up script, waits until the script
# reports success through its marker file, grabs the whole screen (the real GUI, Pipeline
# Browser included) and closes ParaView.
# Usage: gui_session.sh PARAVIEW SCRIPT MARKER SCREENSHOT [TIMEOUT_S]
# The screen is grabbed with ImageMagick's import, $MITRALKIT_IMPORT if set.
paraview="$1"; script="$2"; marker="$3"; shot="$4"; limit="${5:-90}"
grab="${MITRALKIT_IMPORT:-import}"
rm -f "$marker" "$shot"
"$paraview" --dr -geometry 1600x1000+0+0 --script="$script" > "$marker.log" 2>&1 &
pid=$!
waited=0
while [ ! -f "$marker" ] && kill -0 "$pid" 2>/dev/null && [ "$waited" -lt "$limit" ]; do
  sleep 1; waited=$((waited + 1))
done
status=1
if [ -f "$marker" ]; then
  sleep 3 # let the window finish painting
  "$grab" -window root "$shot" && status=0
fi
[ "$status" -eq 0 ] || cat "$marker.log"
kill "$pid" 2>/dev/null; sleep 1; kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
exit "$status"
