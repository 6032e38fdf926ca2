#!/usr/bin/env bash
# Builds build-sanitize/ with clang, AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the
# test) and the libFuzzer harnesses, then runs ctest there. Arguments go to ctest:
#   bash scripts/sanitize.sh -L unit     the unit tests (what CI runs)
#   bash scripts/sanitize.sh -L sumo     the SUMO suite
#   bash scripts/sanitize.sh             everything
# Needs scripts/setup.sh's packages (clang and its libFuzzer/sanitizer runtimes are among them).
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
if [ ! -f build-sanitize/CMakeCache.txt ]; then
  cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" -DFRENETTRACK_SANITIZE=ON -DFRENETTRACK_FUZZ=ON >/dev/null
fi
cmake --build build-sanitize -j2
# Leaks are checked too (LeakSanitizer); a report or a UB finding aborts the test that caused it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir build-sanitize --output-on-failure -j2 "$@"
