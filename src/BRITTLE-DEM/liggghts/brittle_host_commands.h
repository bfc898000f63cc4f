/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: the input commands of LAMMPS 2021 that
   the examples use and LIGGGHTS lacks, so that the decks run in both hosts
   (examples/host/liggghts.in chooses them; doc/liggghts.rst):
     create_bonds many G1 G2 BTYPE RMIN RMAX    as LAMMPS's (bond per pair in range)
     comm_modify [vel yes|no] [cutoff C]        as LIGGGHTS's communicate single ...
     brittle/host/create_box N REGION [bond/types N] [extra/bond/per/atom N]
                                                LAMMPS's create_box keywords: LIGGGHTS's
                                                create_box sets no bond types
     brittle/host/pair_zero CUTOFF              no pair style (LIGGGHTS has no pair
                                                zero): the ghost cutoff CUTOFF + skin
     brittle/host/none ...                      does nothing (pair_coeff of pair zero)
     brittle/host/thermo_style custom ...       thermo_style with LAMMPS's keywords ebond
                                                and pxx ... pyz, which LIGGGHTS lacks, as
                                                computes pe bond and pressure
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS

CommandStyle(create_bonds,BrittleHostCreateBonds)
CommandStyle(comm_modify,BrittleHostCommModify)
CommandStyle(brittle/host/create_box,BrittleHostCreateBox)
CommandStyle(brittle/host/pair_zero,BrittleHostPairZero)
CommandStyle(brittle/host/none,BrittleHostNone)
CommandStyle(brittle/host/thermo_style,BrittleHostThermoStyle)

#else

#ifndef LMP_BRITTLE_HOST_COMMANDS_H
#define LMP_BRITTLE_HOST_COMMANDS_H

#include "command.h"

namespace LAMMPS_NS {

class BrittleHostCreateBonds : public Command {
 public:
  BrittleHostCreateBonds(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **);
};
class BrittleHostCommModify : public Command {
 public:
  BrittleHostCommModify(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **);
};
class BrittleHostCreateBox : public Command {
 public:
  BrittleHostCreateBox(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **);
};
class BrittleHostPairZero : public Command {
 public:
  BrittleHostPairZero(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **);
};
class BrittleHostThermoStyle : public Command {
 public:
  BrittleHostThermoStyle(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **);
};
class BrittleHostNone : public Command {
 public:
  BrittleHostNone(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) {}
};

}    // namespace LAMMPS_NS

#endif
#endif
