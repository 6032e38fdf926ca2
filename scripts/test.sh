#!/usr/bin/env bash
# Runs the whole test suite on an existing build/ (`bash scripts/setup.sh test` makes it), then the unit
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer and each fuzzer for a short budget
# (clang builds in build-sanitize/). Extra arguments go to the first ctest, e.g. `bash scripts/test.sh -L unit`.
# FRENETTRACK_FUZZ_SECONDS sets the fuzz budget per target (default 20; 0 skips fuzzing and sanitizers).
# FRENETTRACK_BUILD_DIR names another build folder than build/ (one made for the other SUMO).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${FRENETTRACK_BUILD_DIR:-build}"
# Each test gets the SUMO_HOME of the SUMO its build links (tests/CMakeLists.txt); this is for the rest.
export SUMO_HOME=/usr/share/sumo
# The suite covers the optional parts too: build/ must have been configured with their packages.
for need in tests python mpi; do
  if ! grep -qsx "$need ON" "$build/features.txt"; then
    echo "test.sh: $build/ was configured without $need (its packages were missing): run \`bash scripts/setup.sh test\` first" >&2
    exit 2
  fi
done
ctest --test-dir "$build" --output-on-failure -j2 "$@"
fuzz_seconds="${FRENETTRACK_FUZZ_SECONDS:-20}"
if [ "$fuzz_seconds" != 0 ]; then
  bash scripts/sanitize.sh unit
  bash scripts/fuzz.sh "$fuzz_seconds"
fi
