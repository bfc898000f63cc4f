/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: internal fix that integrates each disk's rotation angle
   (theta += dt omega_z, after the integrators' drift) and sends theta to
   ghost atoms before every force computation. Created by bond brittle.
   It also guards the run: the critical time step is reported at setup,
   and a non-finite position, velocity, force or torque, or a disk that
   moves its radius or turns 1 rad in one step, stops the run naming the
   atoms. Before each re-neighboring it lets bond brittle drop
   widely opened cracks from the topology.
   It also remembers, per atom, its ID and its bond partners' IDs at the
   last init: reset_atom_ids renumbers both, keeping each atom's bond
   order, so the state (keyed by partner IDs) can then be re-keyed.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(BRITTLE/ROTATION,FixBrittleRotation);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_ROTATION_H
#define LMP_FIX_BRITTLE_ROTATION_H

#include "brittle_host.h"
#include "brittle_integrator_check.h"
#include "brittle_state.h"
#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixBrittleRotation : public Fix {
 public:
  static constexpr const char *FIX_ID = "BRITTLE_ROTATION";

  FixBrittleRotation(class LAMMPS *, int, char **);
  ~FixBrittleRotation() override;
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

  int pack_forward_comm(int, int *, double *, int, int *) BRITTLE_HOST_OVERRIDE;
  void unpack_forward_comm(int, int, double *) BRITTLE_HOST_OVERRIDE;
  BRITTLE_HOST_FORWARD_COMM

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  // after reset_atom_ids: move the state's partner IDs to the new ones;
  // returns the number of atoms whose ID changed (on all ranks)
  bigint rekey_state();
  // remember every owned atom's ID and bond partners (call after rekey_state)
  void record_ids();

 private:
  struct Rename {    // slot s of atom i gets partner ID "to"
    int i, s;
    tagint to;
  };
  BrittleState state;
  BrittleIntegratorCheck integrators;    // warns at setup about an integrator that cannot serve
  class BondBrittle *bond;    // the bond style, set at init
  int width;                  // partners remembered per atom
  tagint *seen_tag;           // the atom's ID at the last record_ids(); 0: unknown
  tagint **seen_partners;     // its bond partners then, in bond order
  void send_theta_to_ghosts();
  void stop_if_not_finite(int nbad, const tagint *bad);
  void allocate_ids(int nmax);
};

}    // namespace LAMMPS_NS

#endif
#endif
