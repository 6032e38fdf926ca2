#!/usr/bin/env bash
# Installs FrenetTrack from BUILD into a fresh prefix, builds this project against the installed package
# and uses its controller by name: directly, and through run, eval and test.
# Usage: bash tests/downstream/check.sh BUILD WORK   (prints "downstream ok" when everything held)
set -euo pipefail
build="$1" work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The package, not the source tree: configure from outside with only the prefix known.
cmake -S "$here" -B "$work/b" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/b" -j2 >/dev/null
data="$work/prefix/share/frenettrack"
cd "$work"
"$work/b/weave" demo "$data/scenarios/default.yaml"
"$work/b/weave" run "$data/scenarios/default.yaml" --controller weave --json run.json 2>/dev/null | grep "^controller weave"
"$work/b/weave" eval --scenarios "$data/scenarios/default.yaml" --controllers weave,mpc --seeds 1 2>/dev/null | grep "^| default"
cat > weave_test.yaml <<YAML
# The default scenario with weave under test.
net: $data/networks/s_curve/s_curve.net.xml
routes: [$data/scenarios/s_curve.rou.xml]
ego: {route: [e1, e2, e3, e4], lane: 0, depart_pos: 40.0, speed: 15.0, plant: kinematic}  # its criteria: the kinematic plant
duration: 120
seed: 42
controller: weave
criteria:
  completed: {eq: true}
  collisions: {eq: 0}
  lateral_rmse_m: {max: 0.1}
YAML
"$work/b/weave" test weave_test.yaml 2>/dev/null | tail -2
# The installed frenettrack finds its data in share/frenettrack, not in the source tree.
"$work/prefix/bin/frenettrack" run --controller mpc 2>/dev/null | grep "^scenario   prefix/share/frenettrack/scenarios/default.yaml"
echo "downstream ok"
