/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: command brittle/lattice, fills a region with the hexagonal
   lattice of bonded disks at any angle (doc/brittle_lattice.rst):

     brittle/lattice REGION d D material E NU RHO [phi PHI]
                     [disk X Y | centroid X Y] [exclude REGION2]
                     [type T] [bondtype B] [h H] [damp Z]

   It sets the disks' diameters and masses (RHO the density, m = RHO h
   pi D^2 / 4), bond_coeff B from E and nu, bonds every pair of touching
   disks it created, and prints the disks, bonds, kn, kt and the critical
   time step.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(brittle/lattice,BrittleLattice);
// clang-format on
#else

#ifndef LMP_BRITTLE_LATTICE_H
#define LMP_BRITTLE_LATTICE_H

#include "command.h"

namespace LAMMPS_NS {

class BrittleLattice : public Command {
 public:
  BrittleLattice(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  void check_setup();
  class Region *region_arg(const char *keyword, const char *name);
};

}    // namespace LAMMPS_NS

#endif
#endif
