#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment, then the package, its data and its command are used
# from another folder with no PYTHONPATH. Usage: bash scripts/check_pip_install.sh [PYTHON]
# (the suite runs it; PYTHON defaults to /usr/bin/python3, whose numpy the venv sees).
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
python="${1:-/usr/bin/python3}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/frenettrack-pip.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
"$python" -m venv --system-site-packages "$tmp/venv"
# The objects build/ compiled are reused through ccache, as scripts/setup.sh does for its second build.
if command -v ccache >/dev/null; then
  export CCACHE_DIR="$src/.ccache" CCACHE_BASEDIR="$src" CCACHE_NOHASHDIR=1
  # Python's own compiler name (x86_64-linux-gnu-g++) would be another ccache key than setup.sh's c++.
  export CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER=c++"
fi
export CMAKE_GENERATOR="Unix Makefiles" CMAKE_BUILD_PARALLEL_LEVEL=2
"$tmp/venv/bin/python" -m pip install -q --disable-pip-version-check "$src"
cd "$tmp"
unset PYTHONPATH
test -f venv/share/frenettrack/policy/models/ddpg_frenet.policy
venv/bin/python -c '
import importlib.metadata, sys, frenettrack
assert frenettrack.__file__.startswith(sys.argv[1]), frenettrack.__file__
meta = importlib.metadata.version("frenettrack")
assert meta == frenettrack.__version__, (meta, frenettrack.__version__)  # pyproject.toml and CMake agree
frenettrack.controllers.make("ddpg")  # its bundled policy, from the package data
print("installed", meta, "SUMO", frenettrack.sumo_version)' "$tmp/venv/"
venv/bin/python "$src/python/examples/quickstart.py"
venv/bin/frenettrack run | grep -E "^scenario   venv/share/frenettrack/scenarios/default.yaml|^ended"
