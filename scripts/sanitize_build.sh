#!/usr/bin/env bash
# Configures build-sanitize/ once (clang, ASan + UBSan without recovery, libFuzzer harnesses) and builds
# the given targets there. Used by scripts/sanitize.sh and scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build-sanitize/CMakeCache.txt ]; then
  cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -gline-tables-only" -DFRENETTRACK_SANITIZE=ON -DFRENETTRACK_FUZZ=ON >/dev/null
fi
cmake --build build-sanitize -j2 "$@"
