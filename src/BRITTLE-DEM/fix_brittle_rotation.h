/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: internal fix that integrates each disk's rotation angle
   (theta += dt omega_z, after the integrators' drift) and sends theta to
   ghost atoms before every force computation. Created by bond brittle.
   It also guards the run: the critical time step is reported at setup,
   and a non-finite position, velocity, force or torque, or a disk that
   moves its radius or turns 1 rad in one step, stops the run naming the
   atoms. Before each re-neighboring it lets bond brittle drop
   widely opened cracks from the topology.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(BRITTLE/ROTATION,FixBrittleRotation);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_ROTATION_H
#define LMP_FIX_BRITTLE_ROTATION_H

#include "brittle_state.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixBrittleRotation : public Fix {
 public:
  static constexpr const char *FIX_ID = "BRITTLE_ROTATION";

  FixBrittleRotation(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void min_pre_neighbor() override;
  void setup_pre_force(int) override;
  void post_integrate() override;
  void pre_force(int) override;
  void min_pre_force(int) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 private:
  BrittleState state;
  class BondBrittle *bond;    // the bond style, set at init
  void send_theta_to_ghosts();
  void stop_if_not_finite(int nbad, const tagint *bad);
};

}    // namespace LAMMPS_NS

#endif
#endif
