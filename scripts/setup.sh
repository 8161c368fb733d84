#!/usr/bin/env bash
# Installs the Debian packages MitralKit needs (skipping those already there), then configures
# and builds the plugin in build/ (or $MITRALKIT_BUILD_DIR). Safe to run again.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"

packages=(
  cmake make g++                                   # toolchain
  paraview paraview-dev python3-paraview           # ParaView 5.11 with its own VTK, Eigen, MPI
  libopenmpi-dev openmpi-bin libdouble-conversion-dev
  python3-numpy python3-scipy python3-meshio       # test peers and sample-data generator
  calculix-ccx                                     # solves the exported CalculiX decks
  xvfb xauth imagemagick                           # headless rendering and screenshots
  clang-14 libclang-rt-14-dev                      # libFuzzer for the fuzzing test
)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "== installing: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "== all Debian packages present"
fi

echo "== configuring and building in $build"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)"
