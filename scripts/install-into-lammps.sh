#!/usr/bin/env bash
# Put BRITTLE-DEM into a LAMMPS source tree, for both of its build systems:
#   scripts/install-into-lammps.sh /path/to/lammps
# then either (CMake)
#   cmake -S /path/to/lammps/cmake -B build -D PKG_BRITTLE-DEM=on -D PKG_MOLECULE=on ...
# or (make, from /path/to/lammps/src)
#   make yes-molecule yes-brittle-dem && make mpi
# It copies src/BRITTLE-DEM (with its Install.sh for make) and the CMake
# package module, and adds BRITTLE-DEM to the CMake package lists. Running it
# again updates the copy; the edits are made once.
set -euo pipefail
die() { echo "install-into-lammps: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: $0 LAMMPS_SOURCE_DIR"
lammps=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")/.." && pwd)
cm="$lammps/cmake/CMakeLists.txt"
[ -f "$lammps/src/lammps.h" ] && [ -f "$cm" ] || die "$lammps is not a LAMMPS source tree (no src/lammps.h, cmake/CMakeLists.txt)"

rm -rf "$lammps/src/BRITTLE-DEM"
cp -r "$here/src/BRITTLE-DEM" "$lammps/src/BRITTLE-DEM"
cp "$here/cmake/lammps/BRITTLE-DEM.cmake" "$lammps/cmake/Modules/Packages/BRITTLE-DEM.cmake"

# the package list (after PLUGIN's neighbour in the alphabet would do; the
# list's order does not matter) and the packages that include a module
if ! grep -q '^  BRITTLE-DEM$' "$cm"; then
  grep -q '^set(STANDARD_PACKAGES$' "$cm" || die "$cm has no STANDARD_PACKAGES list to add the package to"
  sed -i '/^set(STANDARD_PACKAGES$/a\  BRITTLE-DEM' "$cm"
fi
if ! grep -q 'foreach(PKG_WITH_INCL BRITTLE-DEM ' "$cm"; then
  grep -q 'foreach(PKG_WITH_INCL KSPACE ' "$cm" || die "$cm has no PKG_WITH_INCL list for the package's module"
  sed -i 's/foreach(PKG_WITH_INCL KSPACE /foreach(PKG_WITH_INCL BRITTLE-DEM KSPACE /' "$cm"
fi
echo "install-into-lammps: BRITTLE-DEM is in $lammps (src/BRITTLE-DEM, cmake/Modules/Packages/BRITTLE-DEM.cmake)"
