/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the stress intensities of a young branch, for pairs track.

   A straight branch of length l kinked by theta from a crack tip whose
   field is K_I, K_II and the T stress has, at its own tip (in its own
   frame), exactly
     k_p = F_pI(theta) K_I + F_pII(theta) K_II + G_p(theta) T sqrt(l)
   (the field has no other length). F and G here are the finite-element
   values of benchmarks/kink_functions.py (l -> 0, theta 0 to 90 deg in
   steps of 10 and at the MTS kink of pure mode II, 70.53 deg; checked
   there: the identity at theta 0 within 4e-5, two extrapolations within
   2.3e-3, parity within 1.7e-3), interpolated by cubics; F_I,I, F_II,II
   and G_I are even in theta, the others odd. (tip_integral kinked uses
   Cotterell and Rice's first-order F and no G instead: brittle_tip_rule.cpp.)
   No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_KINK_FUNCTIONS_H
#define BRITTLE_KINK_FUNCTIONS_H

namespace BrittleDEM {

struct KinkFunctions {
  double F[2][2];    // F[p][q]: k_p per K_q (p, q = I, II)
  double G[2];       // G[p]: k_p per T sqrt(l)
};

// theta in radians, |theta| <= pi/2 (beyond: the value at pi/2)
KinkFunctions kink_functions(double theta);

}    // namespace BrittleDEM

#endif
