/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the T stress of a crack tip in the lattice, for pairs
   track's young branches (brittle_kink_functions.h).

   About a tip in its frame (x1 along the crack), the stress of an elastic
   body near a straight crack is Williams' series: the K_I and K_II terms
   (r^-1/2), T (sigma_11 = T, r^0) and the r^1/2 terms. A weighted
   least-squares fit of these five terms to the stresses of the lattice's
   intact triangles whose centroids lie in the annulus r_in..r_out reads T
   (the over-deterministic method). Each triangle's stress is Hooke's law
   (plane stress) of the strain of the linear interpolation of its disks'
   displacements, so T is a linear form of the displacements, built once
   per tip from the positions. Exact for a uniform stress (affine
   displacements); the r^3/2 and higher terms and the lattice's own
   discreteness make the rest of its error. No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIP_TSTRESS_H
#define BRITTLE_TIP_TSTRESS_H

#include <vector>

namespace BrittleDEM {

struct TStressTriangle {
  int disk[3];           // its disks
  double x[3], y[3];     // their positions
};

// T = sum over q of w[2 q + c] u_c(disk[q]): the form of T about the point
// (px, py) in the frame of the unit direction (tx, ty), fitted over the
// triangles whose centroids lie within r_in..r_out of it. False (and empty)
// if too few triangles or a singular fit.
bool tstress_weights(double px, double py, double tx, double ty, double r_in, double r_out, double E, double nu,
                     const std::vector<TStressTriangle> &triangles, std::vector<int> &disk, std::vector<double> &w);

}    // namespace BrittleDEM

#endif
