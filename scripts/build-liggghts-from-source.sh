#!/usr/bin/env bash
# Build LIGGGHTS-PUBLIC 3.8.0 from Debian's liggghts source package with
# BRITTLE-DEM compiled in (LIGGGHTS has no runtime style registration: the
# package's styles go in through its make system's style_*.h), into a cache
# that later runs reuse (only the package's files are compiled again):
#   CACHE/source             the pristine source (orig tarball, + Debian's patches if the mirror has them)
#   CACHE/tree               its copy with MOLECULE, the host fixes below and BRITTLE-DEM
#   CACHE/bin/lmp_liggghts   the executable
# Usage: scripts/build-liggghts-from-source.sh [CACHE]   (default
# /var/cache/brittle-dem/liggghts). Then configure this project with
# -D BRITTLE_DEM_SOURCE_LIGGGHTS=CACHE to add its tests to ctest.
# doc/liggghts.rst describes the route, the host layer and its limits.
set -euo pipefail
die() { echo "build-liggghts-from-source: $*" >&2; exit 1; }
cache=${1:-/var/cache/brittle-dem/liggghts}
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
[ "$jobs" -gt 2 ] && jobs=2 || true
command -v mpicxx > /dev/null || die "mpicxx is missing; run scripts/setup-debian.sh as root"
[ -f /usr/include/fmt/format.h ] || die "libfmt-dev is missing; run scripts/setup-debian.sh as root"
# (awk reads all of apt-cache's output: no SIGPIPE under pipefail)
ver=$(apt-cache showsrc liggghts 2>/dev/null | awk '/^Version: / && v == "" {v = $2} END {print v}' || true)
[ -n "$ver" ] || die "apt knows no liggghts source package (no deb-src entry? run scripts/setup-debian.sh)"
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)
t0=$(date +%s)
stamp() { echo "build-liggghts-from-source: $1 ($(( $(date +%s) - t0 )) s)"; }

# ---- the pristine source tree, once per version
pristine=$cache/source
if [ "$(cat "$pristine/VERSION.debian" 2>/dev/null)" != "$ver" ]; then
  rm -rf "$pristine" "$cache/tree" "$cache/bin"
  work=$(mktemp -d)
  # the Debian patch tarball may be missing from the mirror while the orig
  # tarball is there: apt-get then fails, having fetched the orig tarball
  (cd "$work" && apt-get source --download-only "liggghts=$ver" > apt-source.log 2>&1) || true
  orig=$(ls "$work"/liggghts_*.orig.tar.* 2>/dev/null | head -1 || true)
  [ -n "$orig" ] || { cat "$work/apt-source.log" >&2; die "apt-get source liggghts=$ver fetched no orig tarball"; }
  mkdir "$pristine"
  tar xf "$orig" -C "$pristine" --strip-components=1
  deb=$(ls "$work"/liggghts_*.debian.tar.* 2>/dev/null | head -1 || true)
  if [ -n "$deb" ]; then
    tar xf "$deb" -C "$pristine"
    if [ -f "$pristine/debian/patches/series" ]; then
      while read -r p _; do
        case "$p" in ''|'#'*) continue ;; esac
        patch -d "$pristine" -p1 -s < "$pristine/debian/patches/$p" || die "Debian patch $p does not apply"
      done < "$pristine/debian/patches/series"
    fi
    echo "orig tarball and Debian's patches" > "$pristine/SOURCE.debian"
  else
    echo "orig tarball only: the Debian patch tarball is missing from the mirror" > "$pristine/SOURCE.debian"
    echo "build-liggghts-from-source: NOTE: the Debian patch tarball of liggghts $ver is missing" \
         "from the mirror; building from the orig tarball $(basename "$orig") alone"
  fi
  echo "$ver" > "$pristine/VERSION.debian"
  rm -rf "$work"
  stamp "unpacked Debian's liggghts $ver source ($(cat "$pristine/SOURCE.debian"))"
fi

# ---- the build tree: LIGGGHTS's traditional make, machine "brittle"
tree=$cache/tree
src=$tree/src
if [ ! -d "$tree" ]; then
  cp -r "$pristine" "$tree"
  (cd "$src" && make -s yes-molecule > /dev/null)
  stamp "copied the source to the build tree $tree"
fi
# host fixes, each made once (no-ops when Debian's patches made them):
# for g++ 12, needed with the orig tarball alone
#  - utils.h: a static_cast of a temporary ostringstream that C++11 rejects
grep -q 'static_cast< std::ostringstream & >' "$src/utils.h" && perl -0pi -e 's/return static_cast< std::ostringstream & >\(\( std::ostringstream\(\) << std::dec << a \) \).str\(\);/std::ostringstream strs;\n    strs << std::dec << a;\n    return strs.str();/' "$src/utils.h" || true
#  - finish.cpp: an ordered comparison of a pointer with 0
grep -q 'numneigh > 0' "$src/finish.cpp" && sed -i 's/if (neighbor->lists\[m\]->numneigh > 0) {/if (neighbor->lists[m]->numneigh != NULL) {/' "$src/finish.cpp" || true
#  - dump mesh/vtk includes VTK unconditionally; this build has no VTK
rm -f "$src/dump_mesh_vtk.cpp" "$src/dump_mesh_vtk.h"
# two backports to LIGGGHTS's input parser, of features of LAMMPS since
# 2014/2016 that the decks use (src/BRITTLE-DEM/liggghts/patches):
#   input-immediate-format:   $(expr:%.6g), an immediate variable's format
#   variable-boolean-strings: words compared by == and != in if conditions
for p in "$here"/src/BRITTLE-DEM/liggghts/patches/*.patch; do
  if ! patch -d "$tree" -p1 -R -s -f --dry-run < "$p" > /dev/null 2>&1; then
    patch -d "$tree" -p1 -s -N < "$p" || die "the LIGGGHTS patch $(basename "$p") does not apply"
  fi
done
cholmod_inc= ; cholmod_def= ; cholmod_lib=
if [ -f /usr/include/suitesparse/cholmod.h ]; then
  cholmod_inc=-I/usr/include/suitesparse; cholmod_def=-DBRITTLE_DEM_CHOLMOD; cholmod_lib=-lcholmod
fi
mk=$(mktemp)
cat > "$mk" <<EOF
# LIGGGHTS-PUBLIC with BRITTLE-DEM: MPI, no VTK (scripts/build-liggghts-from-source.sh).
# -fpermissive -w: LIGGGHTS 3.8's own sources predate g++ 12; the package's
# are warning-free with -Wall -Wextra in the LAMMPS build.
SHELL = /bin/sh
CC =		mpicxx
CCFLAGS =	-O2 -std=c++11 -fpermissive -w
DEPFLAGS =	-M
LINK =		mpicxx
LINKFLAGS =	-O2
LIB =		-lstdc++
SIZE =		size
LMP_INC =	-DLAMMPS_GZIP -DOMPI_SKIP_MPICXX -DBRITTLE_HOST_LIGGGHTS $cholmod_def
include	Makefile.package.settings
include	Makefile.package
EXTRA_INC = \$(LMP_INC) \$(PKG_INC) \$(PKG_SYSINC) -I/usr/include/eigen3 $cholmod_inc
EXTRA_PATH = \$(PKG_PATH) \$(PKG_SYSPATH)
EXTRA_LIB = \$(PKG_LIB) \$(PKG_SYSLIB) -lfmt $cholmod_lib
vpath %.cpp ..
vpath %.h ..
\$(EXE):	\$(OBJ)
	\$(LINK) \$(LINKFLAGS) \$(EXTRA_PATH) \$(OBJ) \$(EXTRA_LIB) \$(LIB) -o \$(EXE)
%.o:%.cpp
	\$(CC) \$(CCFLAGS) \$(EXTRA_INC) -c \$<
%.d:%.cpp
	\$(CC) \$(CCFLAGS) \$(EXTRA_INC) \$(DEPFLAGS) \$< > \$@
DEPENDS = \$(OBJ:.o=.d)
sinclude \$(DEPENDS)
EOF
cmp -s "$mk" "$src/MAKE/Makefile.brittle" || cp "$mk" "$src/MAKE/Makefile.brittle"
rm -f "$mk"

# ---- BRITTLE-DEM into the tree: its sources, less the LAMMPS-only state fix,
# plus the LIGGGHTS replacements of src/BRITTLE-DEM/liggghts. Files are
# copied only when they changed, so that make compiles only those again.
stage=$(mktemp -d)
cp "$here"/src/BRITTLE-DEM/*.h "$here"/src/BRITTLE-DEM/*.cpp "$stage"/
rm -f "$stage"/fix_brittle_state.h "$stage"/fix_brittle_state.cpp "$stage"/brittle_break_data.h "$stage"/brittle_break_data.cpp \
  "$stage"/brittle_energy_data.h "$stage"/brittle_energy_data.cpp
cp "$here"/src/BRITTLE-DEM/liggghts/*.h "$here"/src/BRITTLE-DEM/liggghts/*.cpp "$stage"/
# LIGGGHTS makes computes with (LAMMPS *, int &iarg, int narg, char **):
# register the package's computes through BrittleHost::ComputeStyleOf
sed -i -E 's/^ComputeStyle\(([^,]+),([A-Za-z]+)\);?/ComputeStyle(\1,BrittleHost::ComputeStyleOf<\2>)/' "$stage"/compute_brittle_*.h
# LIGGGHTS chains its style macros with else: no ';' after a style line
sed -i -E 's/^((Bond|Fix|Compute|Command)Style\(.*\));[[:space:]]*$/\1/' "$stage"/*.h
for f in "$stage"/*; do
  cmp -s "$f" "$src/$(basename "$f")" || cp "$f" "$src/"
done
basename -a "$stage"/* > "$src/BRITTLE-DEM.files"
rm -rf "$stage"

(cd "$src" && make -j"$jobs" brittle > "$cache/build.log" 2>&1) \
  || { grep -B2 -A8 'error' "$cache/build.log" | head -60; die "the LIGGGHTS build failed ($cache/build.log)"; }
mkdir -p "$cache/bin"
cp "$src/lmp_brittle" "$cache/bin/lmp_liggghts"
stamp "LIGGGHTS $ver with BRITTLE-DEM: $cache/bin/lmp_liggghts"
