/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the crack-tip rule of pairs track (brittle/quasistatic).

   At every crack tip of the tracker (a triangle with one broken edge):
   - K_I and K_II by the interaction integral over the annulus r_in..r_out
     (in disk diameters) about the tip's ideal point, in the frame of the
     crack's own direction within the domain (brittle_tip_integral.h);
   - the kink theta_c and K_eq of the maximum tangential stress criterion
     (brittle_mts.h);
   - the edge the tip breaks when K_eq reaches K_IC: the exit that keeps
     the lattice path nearest the line from the ideal point along the
     crack's direction turned by theta_c
     (brittle_crack_tracker.h).
   The tip reads K itself, so no lattice factor enters, and nothing in it
   depends on how the lattice lies but the path's staircase. No LAMMPS
   types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIP_RULE_H
#define BRITTLE_TIP_RULE_H

#include "brittle_crack_tracker.h"
#include "brittle_mts.h"

#include <functional>
#include <map>
#include <vector>

namespace BrittleDEM {

struct TipDomainSize {
  double r_in = 2.0, r_out = 6.0;    // in disk diameters
  bool kinked = true;                // tip_integral kinked or kinked/t (brittle_tip_rule.cpp)
  bool t_term = true;                // tip_integral kinked/t, the default: a young branch with the T term (brittle_kink_functions.h)
};

struct TipMaterial {
  double E, nu;    // of the lattice (plane stress)
  double d;        // disk diameter
};

struct TipAdvance {
  int triangle;     // the tip
  double K_I, K_II;
  MtsKink kink;     // meaningful where K_I > 0
  CrackTracker::Advance advance;    // exit < 0: the tip cannot advance
};

// What a tip's evaluation takes from the lattice's geometry and cracks
// alone: its ideal line, frame, material, and the interaction integral as
// a linear form of the displacements (brittle_tip_integral.h). It holds
// while no edge of the tracker breaks; a run keeps it between checks.
struct TipGeometry {
  CrackTracker::Line line;     // the ideal line
  double fx, fy;               // the frame's direction
  TipMaterial material;
  std::vector<int> disk;       // M_m = sum_q w[4 q + 2 m + c] u[3 disk[q] + c]
  std::vector<double> w;
  double kink;                 // != 0: M reads the parent's K, the branch turned by this from it
  // tip_integral kinked/t, a young branch: the parent's T (T = sum tw[2 q + c] u_c(tdisk[q]))
  // and the branch's length; the branch tip's K by the kink functions with the T term
  std::vector<int> tdisk;
  std::vector<double> tw;
  double branch_length;
};
using TipCache = std::map<int, TipGeometry>;    // by tip triangle

// u: 3 per disk (ux, uy, rotation), the disks at the tracker's positions;
// material(t): tip t's; wanted(t): whether to evaluate tip t (all if empty);
// cache: the tips' geometry, reused where present (the caller clears it
// when an edge breaks).
// A tip's domain is at most the crack's length behind it (a short crack,
// e.g. one just started at a free surface): both radii shrink in proportion,
// r_out to 1.5 d at least (the first ring of triangles).
std::vector<TipAdvance> evaluate_tips(const CrackTracker &tracker, const std::vector<double> &u, const TipDomainSize &size,
                                      const std::function<TipMaterial(int)> &material,
                                      const std::function<bool(int)> &wanted = {},
                                      TipCache *cache = nullptr);

}    // namespace BrittleDEM

#endif
