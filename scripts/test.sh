#!/usr/bin/env bash
# Runs the whole test suite on an existing build/ (scripts/setup.sh makes it).
# Extra arguments go to ctest, e.g. `bash scripts/test.sh -L unit`.
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
ctest --test-dir build --output-on-failure -j2 "$@"
