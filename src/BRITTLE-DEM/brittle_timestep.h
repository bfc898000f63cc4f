/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: critical time step of velocity Verlet for bonded disks.

   Pure functions, no LAMMPS types. Each disk accumulates its bonds:
     translation  w_t^2 = sum_b (kn_b + kt_b / 3) / m
     rotation     w_r^2 = sum_b kt_b l0_b^2 / (2 I),   I = m r^2 / 2 (a disc)
   and the critical step is dt_c = 2 / max(w_t, w_r).
   For a uniform hexagonal lattice (6 bonds) these are the highest
   frequencies of the two branches, (6 kn + 2 kt) / m at the zone edge and
   3 kt l0^2 / I at the zone centre (uniform spin of every disk); the
   exact maximum of the coupled x, y, theta dispersion lies within 1% of
   the larger of the two (checked in tests/test_timestep.cpp).
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIMESTEP_H
#define BRITTLE_TIMESTEP_H

#include <cmath>

namespace BrittleDEM {

inline double disc_inertia(double m, double r) { return 0.5 * m * r * r; }

// squared angular frequencies of one disk from its bonds
struct DiskFrequencies {
  double trans2 = 0.0, rot2 = 0.0;

  void add_bond(double kn, double kt, double l0, double m, double r)
  {
    trans2 += (kn + kt / 3.0) / m;
    rot2 += kt * l0 * l0 / (2.0 * disc_inertia(m, r));
  }
  double max2() const { return trans2 > rot2 ? trans2 : rot2; }
  bool rotation_limits() const { return rot2 > trans2; }
};

// velocity Verlet is stable for dt < 2 / w; infinity without stiffness
inline double critical_step(double w2)
{
  return w2 > 0.0 ? 2.0 / std::sqrt(w2) : INFINITY;
}

}    // namespace BrittleDEM

#endif
