#!/usr/bin/env bash
# Build Debian's LAMMPS (the installed liblammps-dev version) from Debian's
# own source package, the ways a user who compiles LAMMPS would install
# BRITTLE-DEM, into a cache that later runs reuse (only the package's files
# are compiled again):
#   CACHE/intree/lmp_intree   CMake, MOLECULE GRANULAR PLUGIN and BRITTLE-DEM in-tree
#   CACHE/host/lmp_plugin     CMake, MOLECULE GRANULAR PLUGIN: loads build/libbrittledem_plugin.so
#   CACHE/make/lmp_mpi        traditional make, `make yes-brittle-dem` (with --make)
# Usage: scripts/build-lammps-from-source.sh [--make] [CACHE]   (default CACHE
# /var/cache/brittle-dem/lammps). Then configure this project with
# -D BRITTLE_DEM_SOURCE_LAMMPS=CACHE to add their tests to ctest.
set -euo pipefail
die() { echo "build-lammps-from-source: $*" >&2; exit 1; }
with_make=no
if [ "${1:-}" = --make ]; then with_make=yes; shift; fi
cache=${1:-/var/cache/brittle-dem/lammps}
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
ver=$(dpkg-query -W -f='${source:Version}' liblammps-dev 2>/dev/null) \
  || die "liblammps-dev is not installed; run scripts/setup-debian.sh as root"
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)
t0=$(date +%s)
stamp() { echo "build-lammps-from-source: $1 ($(( $(date +%s) - t0 )) s)"; }

# the pristine source tree, once per version
pristine=$cache/source
if [ "$(cat "$pristine/VERSION.debian" 2>/dev/null)" != "$ver" ]; then
  rm -rf "$pristine" "$cache"/tree-* "$cache"/intree "$cache"/host "$cache"/make
  work=$(mktemp -d)
  (cd "$work" && apt-get source --download-only "lammps=$ver" > apt-source.log 2>&1) \
    || die "apt-get source lammps=$ver failed (no deb-src entry? run scripts/setup-debian.sh)"
  tar xf "$work"/lammps_*.orig.tar.* -C "$work"
  mv "$work"/lammps-*/ "$pristine"
  echo "$ver" > "$pristine/VERSION.debian"
  rm -rf "$work"
  stamp "unpacked Debian's lammps $ver source"
fi
common=(-D CMAKE_BUILD_TYPE=Release -D BUILD_MPI=on -D PKG_MOLECULE=on -D PKG_GRANULAR=on
        -D PKG_PLUGIN=on -D BUILD_TOOLS=off -D BUILD_LAMMPS_SHELL=off)

# CMake, no package: the plugin's host
if [ ! -x "$cache/host/lmp_plugin" ]; then
  # plugin load works only with LAMMPS as a shared library
  cmake -S "$pristine/cmake" -B "$cache/host" "${common[@]}" -D BUILD_SHARED_LIBS=on \
    -D LAMMPS_MACHINE=plugin > "$cache/host.cmake.log"
fi
cmake --build "$cache/host" -j"$jobs" > "$cache/host.build.log" || { tail -20 "$cache/host.build.log"; die "the host build failed"; }
stamp "CMake build with PLUGIN: $cache/host/lmp_plugin"

# CMake, the package in-tree
tree=$cache/tree-cmake
[ -d "$tree" ] || cp -r "$pristine" "$tree"
bash "$here/scripts/install-into-lammps.sh" "$tree" > /dev/null
if [ ! -f "$cache/intree/CMakeCache.txt" ]; then
  cmake -S "$tree/cmake" -B "$cache/intree" "${common[@]}" -D PKG_BRITTLE-DEM=on \
    -D LAMMPS_MACHINE=intree > "$cache/intree.cmake.log"
fi
cmake --build "$cache/intree" -j"$jobs" > "$cache/intree.build.log" || { tail -20 "$cache/intree.build.log"; die "the in-tree build failed"; }
stamp "CMake build with BRITTLE-DEM in-tree: $cache/intree/lmp_intree"

if [ "$with_make" = yes ]; then
  tree=$cache/tree-make
  [ -d "$tree" ] || cp -r "$pristine" "$tree"
  bash "$here/scripts/install-into-lammps.sh" "$tree" > /dev/null
  (cd "$tree/src" && make -s yes-molecule yes-granular yes-plugin yes-brittle-dem > /dev/null \
     && make -s -j"$jobs" mpi LMP_INC="-DLAMMPS_SMALLBIG -DLAMMPS_GZIP" > "$cache/make.build.log" 2>&1) \
    || { tail -20 "$cache/make.build.log"; die "the make build failed"; }
  mkdir -p "$cache/make"
  cp "$tree/src/lmp_mpi" "$cache/make/lmp_mpi"
  stamp "make build with BRITTLE-DEM: $cache/make/lmp_mpi"
fi
