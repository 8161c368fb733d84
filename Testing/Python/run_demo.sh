#!/bin/sh
# pvbatch.Demo: the main job under xvfb-run, then a check of its files.
# Usage: run_demo.sh XVFB_RUN PVBATCH PVPYTHON DEMO_PY CASE_CSV OUT CHECK_PY
# On a loaded machine the run has lost its Xvfb display now and then ("bad X server connection"
# at its first render, after ccx); it is then made once more, on a fresh display.
xvfb="$1" pvbatch="$2" pvpython="$3" demo="$4" case="$5" out="$6" check="$7"
tries=0
until rm -rf "$out" && "$xvfb" -a -n $(($$ % 500 + 100)) -s '-screen 0 1280x1024x24' \
    "$pvbatch" "$demo" --case "$case" --out "$out"; do
  tries=$((tries + 1))
  if [ "$tries" -ge 2 ]; then
    exit 1
  fi
  echo "run_demo.sh: the demo run failed; once more on a fresh display"
done
exec "$pvpython" "$check" "$out"
