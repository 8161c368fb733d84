#!/usr/bin/env bash
# MitralKit benchmarks: time per filter, output cells, time per million cells, writer MB/s and
# peak memory for leaflets of about 3.4 k, 54 k, 0.9 M and 3.7 M triangles (each with chordae, a
# P2 resection and a deck), the meshio peer writing the same meshes, and the interactive
# figures (a widget move, the whole default chain), and ValveClosure's solve at the default
# resolution and refinements up to 54 k triangles (time per node). Usage: scripts/benchmark.sh [MAX_SIZE]
# where MAX_SIZE (1-4) limits the workloads (default 4: all). Builds first (scripts/setup.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"
max="${1:-4}"
"$root/scripts/setup.sh" > /dev/null
bench="$build/bin/MitralBenchmark"
cloud="$root/Data/normal_valve.csv"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "MitralKit benchmark, $(date -u +%Y-%m-%d), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo
echo "Interactive, default resolution (120 x 15), median of 51 runs:"
echo
echo "| step | median |"
echo "|---|---|"
"$bench" "$cloud" interactive 51 | sed 's/^| /| /'
plugin="$(ls "$build"/lib/paraview-*/plugins/MitralKit/MitralKit.so | head -1)"
read -r widget_ms _ <<< "$(pvpython "$root/scripts/benchmark_widget.py" "$plugin" "$cloud" 51 2>/dev/null | tail -1)"
echo "| widget move in pvpython (proxies, UpdatePipeline) | $widget_ms ms |"
echo
echo "ValveClosure at its defaults (chordae, 20 load steps to 120 mmHg) on the normal sample:"
echo
closure_triangles=3360; [ "$max" -ge 2 ] && closure_triangles=54000
"$bench" "$cloud" closure "$closure_triangles"
summary=()
sizes=("120 15" "480 60" "1920 240" "3840 480")
for k in $(seq 0 $((max - 1))); do
  read -r around down <<< "${sizes[$k]}"
  echo
  echo "Leaflet $around x $down nodes ($((2 * around * (down - 1))) triangles), with chordae, a P2 resection and a deck:"
  echo
  repeats=3; [ "$k" -ge 2 ] && repeats=1
  /usr/bin/time -f "%M" -o "$work/rss" "$bench" "$cloud" "$around" "$down" "$work" "$repeats" | tee "$work/run.txt"
  ours=$(awk -F'|' '/AbaqusWriter/ {gsub(/ /, "", $4); print $4}' "$work/run.txt")
  read -r peer_s peer_mb elements <<< "$(/usr/bin/python3 "$root/scripts/benchmark_meshio.py" "$work/benchmark.vtu" "$work/meshio.inp")"
  deck_mb=$(awk '/peak RSS/ {print $(NF-1)}' "$work/run.txt")
  mesh_mb=$(awk '/peak RSS/ {print $7}' "$work/run.txt")
  rss_mb=$(awk '{printf "%.1f", $1 / 1024}' "$work/rss")
  echo "meshio peer: $peer_s s for the same $elements elements ($peer_mb MB); throughput ratio (elements/s) ours : meshio = $(awk -v a="$peer_s" -v b="$ours" 'BEGIN {printf "%.1f", a / b}') : 1; peak RSS $rss_mb MB = $(awk -v r="$rss_mb" -v m="$mesh_mb" 'BEGIN {printf "%.1f", r / m}') x the final mesh"
done

# The users' path: SaveData in pvpython (the AbaqusWriter proxy), on the same meshes as above,
# in the same run as meshio's MB/s on them.
echo
echo "SaveData in pvpython (leaflet + chordae, Abaqus deck), median of 3:"
echo
echo "| leaflet nodes | elements | deck MB | SaveData s | SaveData MB/s |"
echo "|---|---|---|---|---|"
for k in $(seq 0 $((max < 3 ? max - 1 : 2))); do
  read -r around down <<< "${sizes[$k]}"
  read -r s mb rate elements <<< "$(pvpython "$root/scripts/benchmark_savedata.py" "$plugin" "$cloud" "$around" "$down" "$work/savedata.inp" 3 2>/dev/null | tail -1)"
  echo "| $around x $down | $elements | $mb | $s | $rate |"
done
