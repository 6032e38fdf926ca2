#!/usr/bin/env bash
# Runs the whole test suite on an existing build/ (scripts/setup.sh makes it), then the unit tests again
# under AddressSanitizer + UndefinedBehaviorSanitizer and each fuzzer for a short budget (clang builds in
# build-sanitize/). Extra arguments go to the first ctest, e.g. `bash scripts/test.sh -L unit`.
# FRENETTRACK_FUZZ_SECONDS sets the fuzz budget per target (default 20; 0 skips fuzzing and sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
ctest --test-dir build --output-on-failure -j2 "$@"
fuzz_seconds="${FRENETTRACK_FUZZ_SECONDS:-20}"
if [ "$fuzz_seconds" != 0 ]; then
  bash scripts/sanitize.sh unit
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
