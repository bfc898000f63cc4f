# BRITTLE-DEM for LAMMPS's traditional make: `make yes-brittle-dem` runs this
# with 1 (install), `make no-brittle-dem` with 0 (remove), `make pu` with 2
# (update). It copies the package's sources into src/ and adds what the
# quasi-static solver needs to Makefile.package: Eigen 3's headers, and
# CHOLMOD (SuiteSparse) where its header is found.
mode=$1
LC_ALL=C
export LC_ALL

eigen=/usr/include/eigen3
cholmod=/usr/include/suitesparse

# copy (or remove) one file, only where it differs
sync_file () {
  if [ "$mode" = 0 ]; then
    rm -f ../$1
  elif ! cmp -s $1 ../$1; then
    cp $1 ..
    [ "$mode" = 2 ] && echo "  updating src/$1"
  fi
}

for f in *.cpp *.h; do
  [ -f "$f" ] && sync_file "$f"
done

# Makefile.package: drop this package's entries, then add them back on install
if [ -e ../Makefile.package ]; then
  sed -i -e 's|-I[^ \t]*eigen3 ||g' -e 's|-I[^ \t]*suitesparse ||g' \
         -e 's|-DBRITTLE_DEM_CHOLMOD ||g' -e 's|-lcholmod ||g' ../Makefile.package
  if [ "$mode" = 1 ] || [ "$mode" = 2 ]; then
    [ -d "$eigen" ] || echo "BRITTLE-DEM: no Eigen 3 headers in $eigen: set PKG_INC in Makefile.package"
    sed -i -e "s|^PKG_INC =[ \t]*|&-I$eigen |" ../Makefile.package
    if [ -f "$cholmod/cholmod.h" ]; then
      sed -i -e "s|^PKG_INC =[ \t]*|&-I$cholmod -DBRITTLE_DEM_CHOLMOD |" \
             -e "s|^PKG_SYSLIB =[ \t]*|&-lcholmod |" ../Makefile.package
    fi
  fi
fi
