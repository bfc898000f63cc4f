/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: LAMMPS 2021's fix halt, which
   LIGGGHTS lacks, in the form the decks use:
     fix ID group halt N v_NAME OP VALUE [error continue]
   (OP one of < <= > >= == !=). Every N steps it evaluates the equal-style
   variable; when the condition holds it ends the run after that step, as
   LAMMPS's does with error continue, and the input goes on. It stops the
   run through LIGGGHTS's own way out of the time-step loop, the quit
   request of its signal handler, which it withdraws when the run ends.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(halt,FixBrittleHostHalt)

#else

#ifndef LMP_FIX_BRITTLE_HOST_HALT_H
#define LMP_FIX_BRITTLE_HOST_HALT_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixBrittleHostHalt : public Fix {
 public:
  FixBrittleHostHalt(class LAMMPS *, int, char **);
  int setmask();
  void init();
  void end_of_step();
  void post_run();

 private:
  std::string name;    // the variable, without v_
  int ivar, op;
  double value;
  bool halted;
};

}    // namespace LAMMPS_NS

#endif
#endif
