#!/usr/bin/env bash
# The benchmark (docs/benchmark.md): every controller on every test net in five conditions, 10 seeds, 10 and 20 m/s,
# one `frenettrack eval` per net and condition, two at a time; then the tables (results_tables.py, which
# also holds the list of nets, conditions and controllers: `--plan`).
# Usage: scripts/bench/benchmark.sh OUT_DIR [FRENETTRACK]      (from the repository's root)
#        scripts/bench/benchmark.sh --dry-run                  (print the evals, run none)
set -euo pipefail
out=${1:?usage: scripts/bench/benchmark.sh OUT_DIR [FRENETTRACK]}
ft=${2:-build/frenettrack}
dry=false
if [ "$out" = --dry-run ]; then dry=true; out=OUT_DIR; fi
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=()
while read -r name lag delay plant base net controllers shield suffix; do
  if [ "$shield" = shield ]; then flag=" --shield"; else flag=""; fi
  if [ "$suffix" = - ]; then suffix=""; fi
  jobs+=("$ft eval --scenarios $net --seeds 10 --speed 10,20 --lag $lag --delay $delay --plant $plant \
--controllers $controllers --gains policy/models/classic_gains.json$flag --jobs 1 --csv $out/${name}_$base$suffix.csv")
done < <(/usr/bin/python3 "$(dirname "$0")/results_tables.py" --plan)
if $dry; then
  printf '%s\n' "${jobs[@]}"
  exit 0
fi
mkdir -p "$out"
start=$(date +%s)
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1 || echo "failed (exit $?): {}" >&2'
echo "benchmark: ${#jobs[@]} evals in $(( $(date +%s) - start )) s; tables: /usr/bin/python3 scripts/bench/results_tables.py $out"
