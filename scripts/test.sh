#!/usr/bin/env bash
# Install, build, and run the whole test suite; exits non-zero on any failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
cd "$build"
# A failed test is run once more (the Xvfb-backed tests can lose their display on a loaded
# machine); a real failure fails both times.
ctest --output-on-failure -j "$(nproc)" --repeat until-pass:2 "$@"
