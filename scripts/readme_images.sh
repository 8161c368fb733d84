#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ that README.md shows: the ParaView GUI with the
# MitralKit pipeline (a real screenshot under Xvfb) and the demo's renderings (the demo runs
# ccx, about a minute).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"
images="$root/docs/images"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$images"
# The plugin's folder is named after the ParaView it was built for: lib/paraview-X.Y/plugins.
plugin_dir="$(find "$build/lib" -maxdepth 3 -type d -path '*/paraview-*/plugins/MitralKit' 2>/dev/null | head -n 1 || true)"
if [ -z "$plugin_dir" ]; then
  echo "readme_images.sh: no MitralKit plugin under $build/lib (build it with scripts/setup.sh)" >&2
  exit 1
fi
export PV_PLUGIN_PATH="$plugin_dir"
export MITRALKIT_TESTS="$root/Testing/Python" MITRALKIT_DATA="$root/Data"
export MITRALKIT_GUI_MARKER="$work/gui.ok"
xvfb-run -a -s "-screen 0 1600x1000x24" sh "$root/Testing/Python/gui_session.sh" \
  paraview "$root/Testing/Python/TestGuiSmoke.py" "$work/gui.ok" "$images/gui_pipeline.png"
xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch "$root/scripts/demo.py" \
  --case "$root/Data/p2_prolapse.csv" --out "$work/demo" > /dev/null
cp "$work/demo/valve_segments.png" "$work/demo/repaired_valve.png" "$work/demo/von_mises.png" "$images/"
# The repairs' pictures, each drawn by its own script.
plugin="$plugin_dir/MitralKit.so"
xvfb-run -a -s "-screen 0 1600x800x24" pvbatch "$root/scripts/closure_image.py" \
  --plugin "$plugin" --out "$images/closure.png"
xvfb-run -a -s "-screen 0 1800x600x24" pvbatch "$root/scripts/clefts_image.py" \
  --plugin "$plugin" --out "$images/scallop_clefts.png"
echo "pictures written to $images"
