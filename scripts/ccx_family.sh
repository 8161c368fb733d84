#!/usr/bin/env bash
# CalculiX on the valve family: every member's CalculiX deck (intact and after the resections
# named by --procedures), solved by ccx, one table row per case (scripts/ccx_family.py has the
# columns). Usage: scripts/ccx_family.sh OUT [ccx_family.py options], e.g.
#   scripts/ccx_family.sh /tmp/ccx_family --only n01_baseline_36x10 --procedures none
# Builds first (scripts/setup.sh). Exit status: the cases that did not reach full pressure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MITRALKIT_BUILD_DIR:-$root/build}"
out="${1:?usage: scripts/ccx_family.sh OUT [options]}"
shift
"$root/scripts/setup.sh" > /dev/null
PYTHONPATH="$build/lib/python" exec /usr/bin/python3 "$root/scripts/ccx_family.py" --out "$out" "$@"
