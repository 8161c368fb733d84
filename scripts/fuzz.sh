#!/usr/bin/env bash
# Builds the libFuzzer target over the VTK-free core (Testing/Fuzz/FuzzValveCore.cxx) with
# AddressSanitizer and UndefinedBehaviorSanitizer, and fuzzes it for SECONDS on a fresh copy of
# the seed corpus. Exits non-zero on any crash, sanitizer report, leak, timeout or build error.
#
#   bash scripts/fuzz.sh [SECONDS] [WORKDIR]     # defaults: 60, build-fuzz/
#   bash scripts/fuzz.sh replay [WORKDIR]        # each seed-corpus input once, seed 1
#
# Random fuzzing runs only here, on request. The replay is what ctest runs (fuzz.CorpusReplay):
# every input of Testing/Fuzz/corpus once, in order, with a fixed seed and no mutation, so the
# test does the same work on every run and a failure reproduces.
#
# Environment: FUZZ_CXX (default clang++-14), FUZZ_JOBS (parallel compiles, default nproc),
# FUZZ_ARGS (extra libFuzzer flags). A crashing input is kept as WORKDIR/artifacts/crash-*;
# reproduce it with `WORKDIR/FuzzValveCore WORKDIR/artifacts/crash-...`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
work="${2:-$root/build-fuzz}"
cxx="${FUZZ_CXX:-clang++-14}"
jobs="${FUZZ_JOBS:-$(nproc)}"
if [ "$seconds" != replay ] && { ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; }; then
  echo "fuzz.sh: SECONDS must be a positive whole number or 'replay', got '$seconds'" >&2
  exit 2
fi
if ! command -v "$cxx" > /dev/null; then
  echo "fuzz.sh: $cxx not found (apt-get install clang-14 libclang-rt-14-dev, or set FUZZ_CXX)" >&2
  exit 2
fi
mkdir -p "$work/obj"
work="$(cd "$work" && pwd)"

# --- Build: the core sources and the target, each object rebuilt when it is older than its
# source or than any core header.
flags=(-std=c++17 -g -O1 -Wall -Wextra -fno-omit-frame-pointer "-fsanitize=address,undefined"
  -fno-sanitize-recover=all -I"$root/Filters/Core" -I/usr/include/eigen3)
# The newest of the given files.
newest() {
  local newest_file="" file
  for file in "$@"; do
    if [ -z "$newest_file" ] || [ "$file" -nt "$newest_file" ]; then
      newest_file="$file"
    fi
  done
  echo "$newest_file"
}
core_header="$(newest "$root"/Filters/Core/*.h)"
# The target also includes its own headers (Testing/Fuzz/*.h); the core objects do not.
target_header="$(newest "$core_header" "$root"/Testing/Fuzz/*.h)"
sources=("$root"/Filters/Core/*.cxx "$root/Testing/Fuzz/FuzzValveCore.cxx")
stale=()
for source in "${sources[@]}"; do
  object="$work/obj/$(basename "${source%.cxx}").o"
  header="$core_header"
  if [ "$(basename "$source")" = FuzzValveCore.cxx ]; then
    header="$target_header"
  fi
  if [ ! -f "$object" ] || [ "$source" -nt "$object" ] || [ "$header" -nt "$object" ]; then
    stale+=("$source")
  fi
done
build_start=$SECONDS
if [ "${#stale[@]}" -gt 0 ]; then
  echo "fuzz.sh: compiling ${#stale[@]} source(s) with $cxx (-j$jobs)"
  # shellcheck disable=SC2016 # the inner script expands its own arguments
  printf '%s\n' "${stale[@]}" | xargs -P "$jobs" -I{} sh -c '
    source="$1"; shift; work="$1"; shift; cxx="$1"; shift
    name="$(basename "$source" .cxx)"
    case "$name" in FuzzValveCore) instrument=fuzzer ;; *) instrument=fuzzer-no-link ;; esac
    "$cxx" "$@" -fsanitize="$instrument" -c "$source" -o "$work/obj/$name.o.tmp" &&
      mv "$work/obj/$name.o.tmp" "$work/obj/$name.o"
  ' sh {} "$work" "$cxx" "${flags[@]}"
fi
objects=()
for source in "${sources[@]}"; do
  objects+=("$work/obj/$(basename "${source%.cxx}").o")
done
binary="$work/FuzzValveCore"
"$cxx" -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all "${objects[@]}" -o "$binary"
echo "fuzz.sh: built $binary in $((SECONDS - build_start)) s"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# --- Replay: every seed input once (libFuzzer runs files given by name and does not mutate).
if [ "$seconds" = replay ]; then
  mapfile -t inputs < <(find "$root/Testing/Fuzz/corpus" -type f | LC_ALL=C sort)
  if [ "${#inputs[@]}" -eq 0 ]; then
    echo "fuzz.sh: no inputs in $root/Testing/Fuzz/corpus" >&2
    exit 1
  fi
  log="$work/replay.log"
  status=0
  "$binary" -seed=1 -timeout=10 -rss_limit_mb=2048 "${inputs[@]}" > "$log" 2>&1 || status=$?
  executed="$(grep -c '^Executed ' "$log" || true)"
  if [ "$status" -ne 0 ] || [ "$executed" -ne "${#inputs[@]}" ]; then
    tail -n 80 "$log" >&2
    echo "fuzz.sh: FAILED replay (exit $status): $executed of ${#inputs[@]} inputs ran; log $log" >&2
    exit 1
  fi
  echo "fuzz.sh: PASSED replay of ${#inputs[@]} corpus inputs (seed 1), no crash"
  exit 0
fi

# --- Run on a fresh copy of the seed corpus (what it finds stays in WORKDIR/corpus).
rm -rf "$work/corpus" "$work/artifacts"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$root"/Testing/Fuzz/corpus/* "$work/corpus/"
log="$work/fuzz.log"
status=0
# shellcheck disable=SC2086 # FUZZ_ARGS is a list of flags
"$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/artifacts/" ${FUZZ_ARGS:-} "$work/corpus" > "$log" 2>&1 || status=$?
executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)"
if [ "$status" -ne 0 ]; then
  tail -n 80 "$log" >&2
  echo "fuzz.sh: FAILED (exit $status) after ${executions:-?} executions; log $log," \
    "inputs in $work/artifacts/" >&2
  exit 1
fi
echo "fuzz.sh: $(find "$work/corpus" -type f | wc -l) corpus inputs, $(sed -n 's/.*\(cov: [0-9]*\).*/\1/p' "$log" | tail -n 1)"
echo "fuzz.sh: PASSED ${executions:-?} executions in $seconds s (${rate:-?} exec/s), no crash"
