/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: internal fix that books the dampers' work at the full
   steps. Velocity Verlet kicks the disks with the damping forces of step
   n (computed from the half-step velocities) over [t_n - dt/2, t_n + dt/2],
   and the kinetic energy those kicks take is dt F_d(n) . v(n), with the
   full-step velocities v(n) = (v(n-1/2) + v(n+1/2)) / 2. Bond brittle keeps
   each owned disk's damping force and torque from the force computation;
   at the end of every step, when the velocities are the full-step ones,
   this fix has it book the trapezoid rule of that power. Created by bond
   brittle; it does nothing unless compute brittle/energy asked for the
   account and some bond type is damped.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(BRITTLE/DISSIPATION,FixBrittleDissipation);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_DISSIPATION_H
#define LMP_FIX_BRITTLE_DISSIPATION_H

#include "fix.h"

namespace LAMMPS_NS {

class FixBrittleDissipation : public Fix {
 public:
  static constexpr const char *FIX_ID = "BRITTLE_DISSIPATION";

  FixBrittleDissipation(class LAMMPS *, int, char **);
  int setmask() override;
  void setup(int) override;
  void end_of_step() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
