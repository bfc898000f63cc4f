/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: C entry points to the package's pure laws (no LAMMPS
   types), for drivers outside LAMMPS: the Python quasi-static reference
   solver calls the same pair criterion as fix brittle/break through
   ctypes, so there is one implementation of MODEL.md section 3.
------------------------------------------------------------------------- */

#ifndef BRITTLE_PURE_C_H
#define BRITTLE_PURE_C_H

extern "C" {
// K_tt of n pairs of adjacent bonds (MODEL.md 3). Pair p's bonds are the
// 6 doubles bi[6p .. 6p+5] and bj[6p .. 6p+5], each (ex, ey, N, T, dn, dt)
// seen from the pair's disk, bj 60 degrees counter-clockwise from bi. The
// constants are those of pair_constants(d, h, E, nu). Writes K_tt to
// ktt[p] and, when beta is not null, the principal angle to beta[p].
void brittle_pair_ktt(int n, const double *bi, const double *bj, double d, double h, double E,
                      double nu, double *ktt, double *beta);
}

#endif
