#!/usr/bin/env bash
# The README's real-network table: MPC and DDPG on random routes of the sumo-tools nets and the corpus,
# among generated traffic, then the reference's curvature on the same routes (no SUMO), joined by
# scripts/bench/real_networks_table.py. Usage: bash scripts/bench/real_networks.sh OUT_DIR [SEEDS]
# FRENETTRACK=BIN runs another build (e.g. build-sumo-pip/frenettrack, SUMO 1.28).
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:?usage: real_networks.sh OUT_DIR [SEEDS]}"
seeds="${2:-20}"
bin="${FRENETTRACK:-build/frenettrack}"
mkdir -p "$out"
scenarios=(scenarios/sumo_tools/a10kw.yaml scenarios/sumo_tools/highway.yaml scenarios/sumo_tools/ramp.yaml
           scenarios/sumo_tools/drt.yaml scenarios/sumo_tools/bs3d.yaml scenarios/corpus/acosta.yaml
           scenarios/corpus/pasubio.yaml scenarios/corpus/joined.yaml scenarios/corpus/osm_town.yaml)
"$bin" reference "${scenarios[@]}" --seeds "$seeds" --json "$out/reference.json" > /dev/null
"$bin" eval --scenarios "${scenarios[@]}" --controllers mpc,ddpg --gains policy/models/classic_gains.json \
  --seeds "$seeds" --speed 10,20 --csv "$out/eval.csv" --json "$out/eval.json" > "$out/eval.txt"
/usr/bin/python3 scripts/bench/real_networks_table.py "$out"
