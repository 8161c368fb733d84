#!/usr/bin/env bash
# The main job: install, build, and run the headless demo pipeline on a sample valve.
# Usage: scripts/demo.sh [CASE] [OUTPUT_DIR]   (CASE: normal_valve, dilated_annulus, p2_prolapse)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"
case_name="${1:-p2_prolapse}"
out="${2:-$root/out/$case_name}"
"$root/scripts/setup.sh"
mkdir -p "$out"
# The plugin's folder is named after the ParaView it was built for: lib/paraview-X.Y/plugins.
plugin_dir="$(find "$build/lib" -maxdepth 3 -type d -path '*/paraview-*/plugins/MitralKit' 2>/dev/null | head -n 1 || true)"
if [ -z "$plugin_dir" ]; then
  echo "demo.sh: no MitralKit plugin under $build/lib (build it with scripts/setup.sh)" >&2
  exit 1
fi
export PV_PLUGIN_PATH="$plugin_dir"
xvfb-run -a -n $(($$ % 500 + 100)) -s "-screen 0 1280x1024x24" \
  pvbatch "$root/scripts/demo.py" --case "$root/Data/$case_name.csv" --out "$out"
