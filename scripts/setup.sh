#!/usr/bin/env bash
# Installs FrenetTrack's Debian packages (only those missing, so a second run is quick) and builds build/.
# Usage: bash scripts/setup.sh        what `frenettrack run` needs (the README's first command)
#        bash scripts/setup.sh test   all of it: the tests, the Python module, parallel training, plots,
#                                     sumo-gui under Xvfb, the sanitizers and fuzzers (the second command)
# Run as root on Debian 12 (uses sudo otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"

run_packages=(
  build-essential cmake pkg-config
  sumo sumo-tools                 # SUMO 1.15: libsumo/libtraci C++, sumo, netconvert; SUMOConfig.cmake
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
  libopenmpi-dev openmpi-bin      # parallel training rollouts (mpirun -np N frenettrack train ...)
  gnuplot-nox                     # eval --plots (pngcairo)
  xvfb xauth                      # sumo-gui replays and screenshots in headless tests
  clang libclang-rt-14-dev        # fuzzers (libFuzzer) and the sanitized test build
  iproute2                        # ss, for the network-exposure test
)
case "$mode" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "setup.sh: expected no argument (what run needs) or 'test' (everything), got '$mode'" >&2; exit 2 ;;
esac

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

export SUMO_HOME=/usr/share/sumo
build_type="${FRENETTRACK_BUILD_TYPE:-Release}"
# The optional parts (tests, Python module, MPI) are built when their packages are there.
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j2
