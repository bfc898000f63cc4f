/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: command brittle/timestep F, sets the time step to F times
   the critical time step of the bonds (brittle_timestep.h) and prints it.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(brittle/timestep,BrittleTimestep);
// clang-format on
#else

#ifndef LMP_BRITTLE_TIMESTEP_COMMAND_H
#define LMP_BRITTLE_TIMESTEP_COMMAND_H

#include "command.h"

namespace LAMMPS_NS {

class BrittleTimestep : public Command {
 public:
  BrittleTimestep(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
