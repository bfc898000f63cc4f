/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8 (scripts/build-liggghts-from-source.sh
   copies this file into its src/): LAMMPS 2021's base class of input
   commands. LIGGGHTS has none: it makes a command style's class with
   (LAMMPS *) and calls its command(int, char **) (Input::command_creator),
   which this base declares virtual, as LAMMPS 2021 does.
------------------------------------------------------------------------- */

#ifndef LMP_COMMAND_H
#define LMP_COMMAND_H

#include "pointers.h"

namespace LAMMPS_NS {

class Command : protected Pointers {
 public:
  Command(class LAMMPS *lmp) : Pointers(lmp) {}
  virtual ~Command() {}
  virtual void command(int, char **) = 0;
};

}    // namespace LAMMPS_NS

#endif
