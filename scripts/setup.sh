#!/usr/bin/env bash
# Installs FrenetTrack's Debian packages (only those missing, so a second run is quick) and builds build/.
# Usage: bash scripts/setup.sh [test] [--sumo debian|pip]
#        (no mode)  what `frenettrack run` needs (the README's first command)
#        test       all of it: the tests, the Python module, parallel training, plots, sumo-gui under Xvfb,
#                   the sanitizers and fuzzers (the second command)
#        --sumo debian  build against Debian's SUMO 1.15 (packages sumo, sumo-tools)
#        --sumo pip     build against SUMO's eclipse-sumo wheel (SUMO_PIP_VERSION below), which this script
#                       installs with SUMO's Python libsumo, traci and sumolib into .venv/ (git-ignored)
#        FRENETTRACK_BUILD_DIR=DIR builds there instead of build/ (CI builds the second SUMO beside the first).
# Run as root on Debian 12 (uses sudo otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
mode=run
sumo=debian  # the default SUMO; docs/sumo.md says why
while (($#)); do
  case "$1" in
    run|test) mode="$1" ;;
    --sumo) sumo="${2:-}"; shift ;;
    --sumo=*) sumo="${1#--sumo=}" ;;
    *) echo "setup.sh: expected [test] [--sumo debian|pip], got '$1'" >&2; exit 2 ;;
  esac
  shift
done
case "$sumo" in
  debian|pip) ;;
  *) echo "setup.sh: --sumo: expected debian or pip, got '$sumo'" >&2; exit 2 ;;
esac
build_dir="${FRENETTRACK_BUILD_DIR:-build}"
# The pinned SUMO release of --sumo pip (the wheel carries libsumocpp, libtracicpp, headers and SUMOConfig.cmake).
SUMO_PIP_VERSION=1.28.0

run_packages=(
  build-essential cmake pkg-config
  libeigen3-dev                   # linear algebra for geometry, vehicle models and networks
  libproj-dev                     # geo-referenced nets
  libyaml-cpp-dev                 # scenario and training configs
  libpugixml-dev                  # reading .net.xml before SUMO starts (validation)
  libcli11-dev                    # command line
  nlohmann-json3-dev              # metrics and bench JSON
)
test_packages=(
  libgtest-dev libgmock-dev       # the test suite
  python3-dev pybind11-dev        # the Python module (frenettrack._core)
  python3-numpy python3-pytest    # its arrays; its tests
  python3-torch python3-pandas python3-matplotlib  # Stable-Baselines3's dependencies (bench train --sb3, its example)
  libopenblas0-pthread            # torch's BLAS: with the reference BLAS, Stable-Baselines3 trains 15x slower
  libopenmpi-dev openmpi-bin      # parallel training rollouts (mpirun -np N frenettrack train ...)
  gnuplot-nox                     # eval --plots (pngcairo)
  xvfb xauth                      # sumo-gui replays and screenshots in headless tests
  clang libclang-rt-14-dev        # fuzzers (libFuzzer) and the sanitized test build
  iproute2                        # ss, for the network-exposure test
  ccache                          # CI's second build (the other SUMO) reuses the first's SUMO-free objects
)
debian_sumo=(sumo sumo-tools)     # SUMO 1.15: libsumo/libtraci C++, sumo, netconvert; SUMOConfig.cmake
pip_venv=(python3-venv python3-pip)  # .venv/: the eclipse-sumo wheel, gymnasium for the Python tests
packages=("${run_packages[@]}")
[ "$mode" = test ] && packages+=("${test_packages[@]}")
# The suite's real-world corpus (Bologna's acosta, pasubio, joined) ships only in Debian's sumo-tools, so
# the test set-up has Debian's SUMO whichever SUMO it builds against.
if [ "$sumo" = debian ] || [ "$mode" = test ]; then packages+=("${debian_sumo[@]}"); fi
if [ "$sumo" = pip ] || [ "$mode" = test ]; then packages+=("${pip_venv[@]}"); fi

missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}"
fi

# The virtual environment for what Debian has not (the SUMO wheel, gymnasium for the Python tests).
# --system-site-packages: Debian's numpy, pytest and torch stay in use (a torch from pip is a CUDA build).
if [ "$sumo" = pip ] || [ "$mode" = test ]; then
  [ -x .venv/bin/python ] || /usr/bin/python3 -m venv --system-site-packages .venv
fi
if [ "$mode" = test ]; then
  # --no-deps: every package is pinned in the file, and pip would replace Debian's torch (which calls
  # itself 1.13.0a0, below Stable-Baselines3's torch>=1.13) with a CUDA build of several GB.
  .venv/bin/python -m pip install -q --disable-pip-version-check --no-deps -r scripts/requirements-test.txt
fi
sumo_args=()
if [ "$sumo" = pip ]; then
  .venv/bin/python -m pip install -q --disable-pip-version-check "eclipse-sumo==$SUMO_PIP_VERSION" \
    "sumo-data==$SUMO_PIP_VERSION" "libsumo==$SUMO_PIP_VERSION" "traci==$SUMO_PIP_VERSION" "sumolib==$SUMO_PIP_VERSION"
  sumo_home="$(.venv/bin/python -c 'import os, sumo; print(os.path.dirname(sumo.__file__))')"
  sumo_args=(-DSUMO_DIR="$sumo_home/cmake")
else
  sumo_home=/usr/share/sumo
  sumo_args=(-DSUMO_DIR=/usr/share/sumo/cmake)
fi
export SUMO_HOME="$sumo_home"
build_type="${FRENETTRACK_BUILD_TYPE:-Release}"
# A build folder made for the other SUMO is configured anew rather than mixing two SUMOs' paths.
if [ -f "$build_dir/CMakeCache.txt" ] && ! grep -qsx "SUMO_DIR:PATH=${sumo_args[0]#-DSUMO_DIR=}" "$build_dir/CMakeCache.txt"; then
  echo "setup: $build_dir/ was configured for another SUMO; configuring it for --sumo $sumo"
  rm -f "$build_dir/CMakeCache.txt"
fi
# With ccache (the test set-up has it), objects that do not see SUMO are compiled once for both SUMOs'
# builds; its cache is the clone's own (.ccache/, git-ignored), so a fresh clone starts cold.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_DIR="$PWD/.ccache" CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The optional parts (tests, Python module, MPI) are built when their packages are there.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" "${sumo_args[@]}" "${launcher[@]}" >/dev/null
cmake --build "$build_dir" -j2
