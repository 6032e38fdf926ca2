#!/usr/bin/env bash
# Installs FrenetTrack's Debian packages (only those missing, so a second run is quick) and builds build/.
# Usage: bash scripts/setup.sh          (run as root on Debian 12; uses sudo otherwise)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  sumo sumo-tools                 # SUMO 1.15: libsumo/libtraci C++, sumo, netconvert
  libeigen3-dev                   # linear algebra for geometry, vehicle models and networks
  libproj-dev                     # geo-referenced nets
  libyaml-cpp-dev                 # scenario and training configs
  libpugixml-dev                  # reading .net.xml before SUMO starts (validation)
  libcli11-dev                    # command line
  nlohmann-json3-dev              # metrics and bench JSON
  libgtest-dev libgmock-dev       # tests
  libbenchmark-dev                # micro-benchmarks
  xvfb xauth                      # sumo-gui replays and screenshots in headless tests
  gnuplot-nox                     # eval --plots (pngcairo)
  libopenmpi-dev openmpi-bin      # parallel training rollouts (mpirun -np N frenettrack train ...)
  clang libclang-rt-14-dev        # fuzzers (libFuzzer) and the sanitized test build
  iproute2                        # ss, for the network-exposure test
  python3-dev pybind11-dev        # the Python module (frenettrack._core)
  python3-numpy python3-pytest    # its arrays; its tests
)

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
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j2
