#!/usr/bin/env bash
# Runs every libFuzzer harness for SECONDS each (default 180), two at a time, from the seed corpus in
# tests/fuzz/corpus/ plus the past findings in tests/fuzz/regressions/. New coverage goes to a scratch folder, never
# into the repository. Any crash, hang (> 10 s per input), out-of-memory (> 2 GiB) or sanitizer report
# fails the run; the input that caused it is left in build-sanitize/fuzz-findings/ to become a
# regression case (tests/fuzz/regressions/<target>/).
#   bash scripts/fuzz.sh            the documented run (5 x 180 s)
#   bash scripts/fuzz.sh 20         CI's short budget
#   bash scripts/fuzz.sh 180 checkpoint recording    only these targets
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-180}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(scenario train_config checkpoint recording frenet_csv)
export SUMO_HOME=/usr/share/sumo
bash scripts/sanitize_build.sh --target fuzzers
findings=build-sanitize/fuzz-findings
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$findings"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp:print_suppressions=0"

run_one() {
  local t=$1
  mkdir -p "$scratch/$t"
  if build-sanitize/fuzz/fuzz_"$t" "$scratch/$t" tests/fuzz/corpus/"$t" tests/fuzz/regressions/"$t" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$findings/$t-" >"$scratch/$t.log" 2>&1; then
    echo "fuzz $t: ok, $(grep -o 'stat::number_of_executed_units: [0-9]*' "$scratch/$t.log" | grep -o '[0-9]*$') inputs in ${seconds} s, $(grep -o 'cov: [0-9]*' "$scratch/$t.log" | tail -1)"
  else
    echo "fuzz $t: FAILED"
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$scratch/$t.log" | head -5
    return 1
  fi
}
export -f run_one
export seconds scratch findings
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one {}'
