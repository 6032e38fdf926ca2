#!/usr/bin/env bash
# Builds build-sanitize/ with clang, AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the
# test that caused it, leaks included) and the libFuzzer harnesses, then runs a label of the suite there:
#   bash scripts/sanitize.sh unit     the unit tests (what CI runs; builds only what they need)
#   bash scripts/sanitize.sh sumo     the SUMO suite
#   bash scripts/sanitize.sh all      everything
# Needs scripts/setup.sh's packages (clang and its sanitizer/libFuzzer runtimes are among them).
set -euo pipefail
cd "$(dirname "$0")/.."
label="${1:-unit}"
export SUMO_HOME=/usr/share/sumo
case "$label" in
  unit) bash scripts/sanitize_build.sh --target unit_tests; select=(-L unit) ;;
  sumo) bash scripts/sanitize_build.sh; select=(-L sumo) ;;
  all) bash scripts/sanitize_build.sh; select=() ;;
  *) echo "sanitize.sh: expected unit, sumo or all, got '$label'" >&2; exit 2 ;;
esac
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp:print_suppressions=0}"
# Ddpg/Td3.SolvesTheSyntheticTask (10,000 updates each, learning quality) take about 170 s here; the
# update code they run is run sanitized by Checkpoint.RoundTrip (2 x 2,700 updates per algorithm), and
# they themselves run in the main suite.
ctest --test-dir build-sanitize --output-on-failure -j2 "${select[@]}" -E '^(Ddpg|Td3)\.SolvesTheSyntheticTask'

