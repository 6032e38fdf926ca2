#!/usr/bin/env bash
# Generated traffic on the city nets at several densities: per net and density the background vehicles,
# SUMO's junction collisions and teleports, and the ego's standing by cause (MPC with the tuned gains,
# 10 m/s), joined by scripts/bench/traffic_flow_table.py. Each run is a `run`: only it reads SUMO's log.
# Usage: bash scripts/bench/traffic_flow.sh OUT_DIR [SEEDS] [DENSITIES]   (defaults: 5, "2 4 6")
# FRENETTRACK=BIN runs another binary (default build/frenettrack).
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:?usage: traffic_flow.sh OUT_DIR [SEEDS] [DENSITIES]}"
seeds="${2:-5}"
densities="${3:-2 4 6}"
bin="${FRENETTRACK:-build/frenettrack}"
scenarios=(scenarios/sumo_tools/drt.yaml scenarios/sumo_tools/bs3d.yaml scenarios/corpus/acosta.yaml
           scenarios/corpus/pasubio.yaml scenarios/corpus/joined.yaml scenarios/corpus/osm_town.yaml)
mkdir -p "$out/scenarios"
jobs="$out/jobs.txt"
: > "$jobs"
for s in "${scenarios[@]}"; do
  name="$(basename "$s" .yaml)"
  net="$(sed -n 's/^net: *//p' "$s")"
  case "$net" in /*) ;; *) net="$(cd "$(dirname "$s")" && realpath "$net")" ;; esac
  grep -q '^traffic: {density: [0-9.]*}$' "$s" || { echo "traffic_flow.sh: $s: expected a line 'traffic: {density: D}'" >&2; exit 2; }
  for d in $densities; do
    variant="$out/scenarios/${name}_d$d.yaml"
    sed -e "s#^net: .*#net: $net#" -e "s/^traffic: {density: [0-9.]*}$/traffic: {density: $d}/" "$s" > "$variant"
    for k in $(seq 1 "$seeds"); do
      run="$out/${name}_d${d}_s$k"
      echo "$bin run $variant --controller mpc --gains policy/models/classic_gains.json --seed $k --speed 10" \
           "--json $run.json > $run.out 2> $run.err || echo \$? > $run.rc" >> "$jobs"
    done
  done
done
xargs -P "$(nproc)" -I{} bash -c '{}' < "$jobs"
/usr/bin/python3 scripts/bench/traffic_flow_table.py "$out"
