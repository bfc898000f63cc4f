/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: compute brittle/pieces, whether the body has come apart
   (doc/compute_brittle_pieces.rst):

     compute ID group brittle/pieces groups G1 G2
     compute ID group brittle/pieces line x1 y1 x2 y2

   Pieces are the sets of disks of the group joined through intact bonds
   (bond type > 0, not broken by fix brittle/break). Output:
     scalar = vector[1]
     1 separated: 1 if no piece holds disks of both G1 and G2 (or of both
       sides of the line), else 0
     2 pieces, single disks included
     3 pieces of two disks or more
   Found by a union-find within each rank and label propagation between
   ranks, with ghost labels by LAMMPS's forward communication (as compute
   fragment/atom): the same on any number of ranks.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(brittle/pieces,ComputeBrittlePieces);
// clang-format on
#else

#ifndef LMP_COMPUTE_BRITTLE_PIECES_H
#define LMP_COMPUTE_BRITTLE_PIECES_H

#include "brittle_host.h"
#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeBrittlePieces : public BrittleHost::Compute {
 public:
  ComputeBrittlePieces(class LAMMPS *, int, char **);
  ~ComputeBrittlePieces() override;
  void init() override {}
  double compute_scalar() override;
  void compute_vector() override;
  int pack_forward_comm(int, int *, double *, int, int *) BRITTLE_HOST_OVERRIDE;
  void unpack_forward_comm(int, int, double *) BRITTLE_HOST_OVERRIDE;
  BRITTLE_HOST_FORWARD_COMM

 private:
  int mode;                      // GROUPS or LINE
  int g1bit, g2bit;              // group bits of G1, G2
  double line[4];                // x1 y1 x2 y2
  std::vector<double> label;     // per local and ghost atom
  std::vector<int> start, partners;    // intact bonds of local atoms (CSR)
  std::vector<int> root;               // a local atom's piece within the rank
  double result[3];

  void intact_bonds();
  void local_pieces();
  int find_root(int i);
  void flood(bool minimum);
  int side(int i) const;    // +1, -1 (or 0 on the line; GROUPS: 1 in G1, -1 in G2)
};

}    // namespace LAMMPS_NS

#endif
#endif
