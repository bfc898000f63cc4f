/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: stress intensity from a pair of adjacent contacts of a
   disk (MODEL.md section 3). Pure functions of bond forces and
   displacements, no LAMMPS types: the fracture fix and a future implicit
   solver share them.
------------------------------------------------------------------------- */

#ifndef BRITTLE_PAIR_CRITERION_H
#define BRITTLE_PAIR_CRITERION_H

#include "brittle_contact_law.h"

#include <cmath>

namespace BrittleDEM {

// One bond of disk k to a neighbour b, seen from k: direction e_kb, the
// normal force N (> 0 in tension) and tangential force T acting on k along
// e_kb and t_kb = rot90(e_kb), and the displacements dn, dt of section 2.
struct BondSample {
  double ex, ey;
  double N, T;
  double dn, dt;
};

struct PairStress {
  double s_n, s_t;      // mean tractions on the lattice line of the pair
  double e_nn, e_tt;    // mean strains across and along it
  double A;             // s_tt - s_nn, 0 at a tie
  double s_I, s_II;     // principal stresses; s_I's axis within 45 deg of n
  double K_tt;          // effective stress intensity, s_I sqrt(pi d / 2)
  double nx, ny;        // the bisector n
};

// The constants of a pair's disk and bond type: d the disk diameter, h the
// thickness, E and nu the material (plane stress). Computed once per disk,
// so the hot path has no division or square root but one.
struct PairConstants {
  double inv_dh;       // 1 / (d h): tractions from forces
  double inv_nn;       // 1 / (2 sqrt3 d): strain across the line
  double inv_tt;       // 1 / (2 d): strain along it
  double stiffness;    // E / (1 - nu): the stress trace from the strain trace
  double k_factor;     // sqrt(pi d / 2): K from stress
};

inline PairConstants pair_constants(double d, double h, double E, double nu)
{
  return {1.0 / (d * h), 1.0 / (2.0 * SQRT3 * d), 1.0 / (2.0 * d), E / (1.0 - nu),
          std::sqrt(0.5 * PI * d)};
}

// From the tractions s_n, s_t on a pair's line and the trace S of the
// stress: A, s_I, s_II and K_tt. s_I is the principal stress whose axis lies
// within 45 degrees of n: the larger one where s_nn > s_tt (A < 0), the
// smaller where A > 0. At A = 0 both axes are 45 degrees from n: take the
// more tensile one, also when round-off leaves A a few ulps from 0. (Equal
// to s_n + s_t tan(beta) with beta = -atan(2 s_t / A) / 2, without the
// trigonometry.)
inline void set_principal(PairStress &p, double S, double k_factor)
{
  const double A = S - 2.0 * p.s_n;    // s_tt - s_nn
  const double tie = 1e-13 * (std::fabs(S) + std::fabs(p.s_n) + std::fabs(p.s_t));
  const double radius = std::sqrt(0.25 * A * A + p.s_t * p.s_t);
  p.A = std::fabs(A) <= tie ? 0.0 : A;
  p.s_I = 0.5 * S + (p.A > 0.0 ? -radius : radius);
  p.s_II = S - p.s_I;
  p.K_tt = p.s_I * k_factor;
}

// ki and kj are 60 degrees apart, kj counter-clockwise from ki.
inline PairStress pair_stress(const BondSample &ki, const BondSample &kj, const PairConstants &c)
{
  constexpr double INV_SQRT3 = 1.0 / SQRT3;
  PairStress p;
  p.nx = (ki.ex + kj.ex) * INV_SQRT3;
  p.ny = (ki.ey + kj.ey) * INV_SQRT3;
  const double fn = 0.5 * (SQRT3 * ki.N + ki.T + SQRT3 * kj.N - kj.T);
  const double ft = 0.5 * (-ki.N + SQRT3 * ki.T + kj.N + SQRT3 * kj.T);
  p.s_n = fn * c.inv_dh;
  p.s_t = ft * c.inv_dh;
  p.e_nn = (SQRT3 * ki.dn + ki.dt + SQRT3 * kj.dn - kj.dt) * c.inv_nn;
  p.e_tt = (ki.dn - SQRT3 * ki.dt + kj.dn + SQRT3 * kj.dt) * c.inv_tt;
  set_principal(p, c.stiffness * (p.e_nn + p.e_tt), c.k_factor);    // S: trace of the stress
  return p;
}

inline PairStress pair_stress(const BondSample &ki, const BondSample &kj, double d, double h,
                              double E, double nu)
{
  return pair_stress(ki, kj, pair_constants(d, h, E, nu));
}

// A pair's mean stress as a Cartesian tensor: s_nn = s_n, s_nt = s_t,
// s_tt = S - s_n in the frame n, t = rot90(n).
struct StressTensor {
  double xx, yy, xy;
};

inline StressTensor stress_tensor(const PairStress &p)
{
  const double nn = p.s_n, tt = p.s_I + p.s_II - p.s_n, nt = p.s_t;
  const double cc = p.nx * p.nx, ss = p.ny * p.ny, cs = p.nx * p.ny;
  return {nn * cc + tt * ss - 2.0 * nt * cs, nn * ss + tt * cc + 2.0 * nt * cs,
          (nn - tt) * cs + nt * (cc - ss)};
}

// The stress s read across a lattice line of normal (nx, ny), as a pair
// with that bisector reads it: the tractions on the line, and s_I, the
// principal stress whose axis lies within 45 degrees of n. Strains are not
// known here (e_nn = e_tt = 0).
inline PairStress stress_across(const StressTensor &s, double nx, double ny, double k_factor)
{
  PairStress p{};
  p.nx = nx;
  p.ny = ny;
  p.s_n = s.xx * nx * nx + s.yy * ny * ny + 2.0 * s.xy * nx * ny;
  p.s_t = (s.yy - s.xx) * nx * ny + s.xy * (nx * nx - ny * ny);
  set_principal(p, s.xx + s.yy, k_factor);
  return p;
}

// The principal axis of s_I, from the bisector n towards t (|beta| <= pi/4).
inline double principal_angle(const PairStress &p)
{
  if (p.s_t == 0.0) return 0.0;
  if (p.A == 0.0) return std::copysign(0.25 * PI, p.s_t);
  return -0.5 * std::atan(2.0 * p.s_t / p.A);
}

}    // namespace BrittleDEM

#endif
