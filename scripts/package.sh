#!/usr/bin/env bash
# Builds FrenetTrack's Debian package from a portable build (build-package/, no -march=native) and checks
# it: what it holds, and that its binary runs the default scenario from a temporary folder it is unpacked
# into. Prints the package's path last.
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=/usr/share/sumo
# No tests there: cpack's install step builds every target of the build folder.
cmake -S . -B build-package -DCMAKE_BUILD_TYPE=Release -DFRENETTRACK_NATIVE=OFF -DFRENETTRACK_TESTS=OFF >/dev/null
cmake --build build-package -j2 --target frenettrack ft_python >/dev/null
rm -f build-package/frenettrack_*.deb
(cd build-package && cpack -G DEB >/dev/null)
deb="$(ls build-package/frenettrack_*.deb)"
contents="$(dpkg-deb -c "$deb")"
for f in ./usr/bin/frenettrack ./usr/lib/libft_scenario.a ./usr/lib/cmake/FrenetTrack/FrenetTrackConfig.cmake \
         ./usr/include/frenettrack/policy/controller_registry.h ./usr/include/frenettrack/common/version.h \
         ./usr/share/frenettrack/policy/models/ddpg_frenet.policy ./usr/share/frenettrack/scenarios/default.yaml \
         ./usr/share/frenettrack/networks/s_curve/s_curve.net.xml ./usr/lib/python3/dist-packages/frenettrack/__init__.py; do
  grep -q " $f\$" <<<"$contents" || { echo "package.sh: $deb lacks $f" >&2; exit 1; }
done
grep -q "_core.cpython-.*\.so$" <<<"$contents" || { echo "package.sh: $deb lacks the Python extension" >&2; exit 1; }
depends="$(dpkg-deb -f "$deb" Depends)"
for d in sumo python3-numpy libyaml-cpp libproj; do
  grep -q "$d" <<<"$depends" || { echo "package.sh: $deb does not depend on $d (Depends: $depends)" >&2; exit 1; }
done
if objdump -d build-package/frenettrack | grep -qE "%zmm|%ymm"; then
  echo "package.sh: the packaged binary uses AVX registers: not a portable build" >&2
  exit 1
fi
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
dpkg-deb -x "$deb" "$root"
(cd "$root" && ./usr/bin/frenettrack run --controller mpc 2>/dev/null | grep -E "^(scenario|ended)")
echo "package ok: $deb"
