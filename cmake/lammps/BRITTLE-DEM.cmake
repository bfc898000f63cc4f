# BRITTLE-DEM as a package of a LAMMPS CMake build. scripts/install-into-lammps.sh
# copies this file to the LAMMPS tree's cmake/Modules/Packages/ and adds the
# package to its CMakeLists.txt; LAMMPS then compiles src/BRITTLE-DEM/*.cpp
# into liblammps with -D PKG_BRITTLE-DEM=on. The quasi-static solver needs
# Eigen 3 and uses CHOLMOD (SuiteSparse) where it is found.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(lammps PRIVATE Eigen3::Eigen)
find_path(BRITTLE_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(BRITTLE_CHOLMOD_LIBRARY cholmod)
if(BRITTLE_CHOLMOD_INCLUDE_DIR AND BRITTLE_CHOLMOD_LIBRARY)
  target_include_directories(lammps PRIVATE ${BRITTLE_CHOLMOD_INCLUDE_DIR})
  target_compile_definitions(lammps PRIVATE BRITTLE_DEM_CHOLMOD)
  target_link_libraries(lammps PRIVATE ${BRITTLE_CHOLMOD_LIBRARY})
  message(STATUS "BRITTLE-DEM: quasi-static solver with CHOLMOD (${BRITTLE_CHOLMOD_LIBRARY})")
else()
  message(STATUS "BRITTLE-DEM: quasi-static solver with Eigen's SimplicialLDLT (no CHOLMOD)")
endif()
