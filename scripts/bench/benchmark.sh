#!/usr/bin/env bash
# The README's benchmark: every controller on every test net in five conditions, 10 seeds, 10 and 20 m/s,
# one `frenettrack eval` per net and condition, two at a time; then the tables (results_tables.py).
# Usage: scripts/bench/benchmark.sh OUT_DIR [FRENETTRACK]      (from the repository's root)
set -euo pipefail
out=${1:?usage: scripts/bench/benchmark.sh OUT_DIR [FRENETTRACK]}
ft=${2:-build/frenettrack}
mkdir -p "$out"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
nets="scenarios/mountain.yaml scenarios/overpass.yaml scenarios/corpus/acosta.yaml scenarios/corpus/pasubio.yaml
      scenarios/corpus/joined.yaml scenarios/corpus/osm_town.yaml"
# name lag delay plant
conditions="nominal 0.2 0.1 dynamic
inside 0.3 0.2 dynamic
slower 0.4 0.3 dynamic
faster 0.05 0.02 dynamic
kinematic 0.2 0.1 kinematic"
controllers=ddpg,td3,ppo,ddpg_cartesian,ppo_cartesian,feedforward,mpc,lqr,pure_pursuit,stanley
jobs=()
while read -r name lag delay plant; do
  for net in $nets; do
    base=$(basename "$net" .yaml)
    jobs+=("$ft eval --scenarios $net --seeds 10 --speed 10,20 --lag $lag --delay $delay --plant $plant \
--controllers $controllers --gains policy/models/classic_gains.json --csv $out/${name}_$base.csv")
  done
done <<< "$conditions"
start=$(date +%s)
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c '{} > /dev/null 2>&1 || echo "failed (exit $?): {}" >&2'
echo "benchmark: ${#jobs[@]} evals in $(( $(date +%s) - start )) s; tables: /usr/bin/python3 scripts/bench/results_tables.py $out"
