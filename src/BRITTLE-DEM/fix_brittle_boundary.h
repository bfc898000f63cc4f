/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/boundary, a displacement-controlled boundary
   that keeps account of its work. The group's atoms move with the given
   velocity components (NULL: that component is free, so a boundary can
   be a frictionless moving wall); the force on a held component is
   removed, as fix setforce does, and the boundary's work
   W = integral of -(force removed) . v dt is accumulated.
   fix_modify ID velocity vx vy changes the velocities between runs with
   the account kept; the kinetic energy the group gains or loses when its
   velocities are set is the boundary's work too.
   Global vector: reaction fx, fy (force of the body on the group, as
   fix setforce reports it) and the work W.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(brittle/boundary,FixBrittleBoundary);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_BOUNDARY_H
#define LMP_FIX_BRITTLE_BOUNDARY_H

#include "fix.h"

#include <array>

namespace LAMMPS_NS {

class FixBrittleBoundary : public Fix {
 public:
  FixBrittleBoundary(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int modify_param(int, char **) override;

  double work() const { return work_done; }
  // work, power and reaction, as restart files keep them (data files, brittle_energy_data.h)
  std::array<double, 4> account() const { return {work_done, power, reaction[0], reaction[1]}; }
  void restore_account(const std::array<double, 4> &a);

 private:
  double velocity[2];
  int held[2];
  double reaction[2];
  double power;        // the boundary's power at the last force computation
  bool restored;       // reaction and power came from a restart file
  // the first value of the second restart format (the first began with the work)
  static constexpr double RESTART_FORMAT = -2.0e300;
  double work_done;

  void hold(bool count_work, bool book = true);
  double parse_velocity(const char *word, int c, const char *command);
  void set_velocities();
};

}    // namespace LAMMPS_NS

#endif
#endif
