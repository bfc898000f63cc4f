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

   Damping: the bonds' dampers (cn along e, ct along t) have the structure
   of the stiffness, so the same two modes have the decay rates
     translation  c_t = sum_b (cn_b + ct_b / 3) / m
     rotation     c_r = sum_b ct_b l0_b^2 / (2 I)
   and modal damping ratios zeta = c / (2 w). LAMMPS's velocity Verlet,
   whose forces at step n+1 see the half-step velocities, is then stable
   for w dt < 2 (sqrt(1 + zeta^2) - zeta): its amplification matrix
   reaches spectral radius 1 there (an exact result for one mode, derived
   numerically and checked in tests/decks/in.guard's damped cases). The
   dampers are stiffness-like (c ~ sqrt(m k)), so zeta grows with w: a
   bond damping fraction 0.3 already halves the highest mode's limit.
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIMESTEP_H
#define BRITTLE_TIMESTEP_H

#include <cmath>

namespace BrittleDEM {

inline double disc_inertia(double m, double r) { return 0.5 * m * r * r; }

// velocity Verlet is stable for dt < 2 / w; infinity without stiffness;
// with the damping rate c (zeta = c / 2w), for dt < 2 (sqrt(1 + zeta^2) - zeta) / w
inline double critical_step(double w2, double c = 0.0)
{
  if (!(w2 > 0.0)) return INFINITY;
  const double w = std::sqrt(w2), zeta = 0.5 * c / w;
  return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
}

// squared angular frequencies and damping rates of one disk from its bonds
struct DiskFrequencies {
  double trans2 = 0.0, rot2 = 0.0;
  double trans_c = 0.0, rot_c = 0.0;

  void add_bond(double kn, double kt, double l0, double m, double r, double cn = 0.0,
                double ct = 0.0)
  {
    const double I = disc_inertia(m, r);
    trans2 += (kn + kt / 3.0) / m;
    rot2 += kt * l0 * l0 / (2.0 * I);
    trans_c += (cn + ct / 3.0) / m;
    rot_c += ct * l0 * l0 / (2.0 * I);
  }
  double dt_trans() const { return critical_step(trans2, trans_c); }
  double dt_rot() const { return critical_step(rot2, rot_c); }
  double dt() const { return std::fmin(dt_trans(), dt_rot()); }
  double max2() const { return trans2 > rot2 ? trans2 : rot2; }
  bool rotation_limits() const { return dt_rot() < dt_trans(); }
};

}    // namespace BrittleDEM

#endif
