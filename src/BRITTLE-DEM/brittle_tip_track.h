/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: pairs track in a run (fix brittle/break), the crack-tip
   rule that brittle/quasistatic applies to its gathered lattice
   (brittle_tip_rule.h), applied by every rank to what it sees.

   - Reference positions: each disk's unwrapped position at the fix's
     first setup (the fix keeps them through exchange and restart files);
     displacements are measured from them, as the static solver's are
     from its lattice at rest.
   - Ghosts: every check sends each ghost its owner's reference position
     (shifted like x across periodic boundaries), displacement and bond
     slots (partner, flags, bond type), so a rank knows which lattice
     triangles around its disks the cracks have crossed.
   - Each rank builds a crack tracker over its owned and ghost disks
     (again whenever the neighbour lists are rebuilt, as local indices
     change then), and evaluates the tips whose smallest-ID disk it owns.
     While no bond breaks, a tip's line, frame and integral (a linear form
     of the displacements) stay as they are: a check then costs a dot
     product per tip.
     The ghost cutoff (raised by fix brittle/break's init) covers every
     triangle such a tip reads: its integral's domain, and the 64
     triangles a pre-crack's line is fitted to. So the tips' K and
     advances do not depend on the number of ranks.
   - Ideal lines: a pre-crack's tips start from the lines brittle/crack
     kept (bond style brittle's, added at every setup where missing);
     the line of each advance is kept for the bond it broke,
     by the bond's atom IDs, the same on every rank (the ruptures are);
     its point relative to the bond's midpoint, so that it holds for any
     periodic image. They go into the fix's restart data.
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_TIP_TRACK_H
#define LMP_BRITTLE_TIP_TRACK_H

#include "brittle_crack_tracker.h"
#include "brittle_tip_lines.h"
#include "brittle_tip_rule.h"
#include "pointers.h"

#include <array>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class BrittleState;

class BrittleTipTrack : protected Pointers {
 public:
  // a tip that reached K_IC: the bond it breaks and the line of the advance
  struct Advance {
    tagint a, b;       // the exit bond's atom IDs, a < b
    tagint opposite;   // the tip triangle's disk across the exit
    double K_eq;       // MTS equivalent K of the tip
    int type;          // the exit bond's type
    double xm, ym;     // the exit bond's midpoint now
    double line[4];    // the advance's ideal line: point - reference midpoint of a-b, direction
  };

  BrittleTipTrack(class LAMMPS *, const BrittleDEM::TipDomainSize &);

  // doubles per atom that a check sends to ghosts
  static int comm_size(int nslots) { return 4 + 3 * nslots; }
  // the ghost cutoff the tips need with disks of diameter d
  double ghost_cutoff(double d) const;

  // Before the pairs of a check: send the owned disks' data to the ghosts,
  // (re)build the tracker, count the broken edges, mark the disks near a
  // tip. reference: the owned disks' reference positions.
  void prepare(class Fix *fix, const BrittleState &state, double **reference);
  // owned disk k lies within r_in of a tip: its pairs do not nucleate
  bool near_tip(int k) const { return near[k] != 0; }
  // the triangle of disk k and its partners i, j (local indices) has a broken edge
  // at a run's setup: the atoms may have been sorted and the neighbor lists
  // rebuilt, and Verlet::setup sets neighbor->ncalls back to 0, so the next
  // prepare builds the tracker anew
  void invalidate() { tracker.reset(); }
  bool entered(int k, int i, int j) const;
  // the tips of this rank (their smallest-ID disk is owned) with K_eq > 0
  std::vector<Advance> tips() const;
  // keep the line of an advance for its bond (called on every rank with the same list)
  void keep_line(tagint a, tagint b, const double line[4]);
  // keep the lines of 'from' (a pre-crack's tips) whose bonds have none yet
  void add_missing_lines(const BrittleTipLines &from);
  const BrittleTipLines &kept() const { return lines; }
  // every kept line, 6 doubles each (a, b, line), for restart files
  std::vector<double> kept_lines() const { return lines.packed(); }
  void restore_lines(const double *v, int nlines);

  int pack_forward(int n, int *list, double *buf, int pbc_flag, int *pbc);
  void unpack_forward(int n, int first, double *buf);

 private:
  BrittleDEM::TipDomainSize size;
  // per local atom, as sent: reference position, displacement (ux, uy and
  // a rotation slot left 0, the layout evaluate_tips reads), slots
  std::vector<double> ref, disp, slots;
  int nslots = 0;
  std::unique_ptr<BrittleDEM::CrackTracker> tracker;
  bigint built_at = -1;    // neighbor->ncalls when the tracker was built (within a run)
  int built_nall = -1;
  // the tracker's links: their local ends, the slots holding them, type
  struct Link {
    int i, si, j, sj;    // sj < 0: j has no copy of the bond
    int type;
  };
  std::vector<Link> links;
  std::multimap<std::pair<tagint, tagint>, int> link_of;    // by atom IDs
  BrittleTipLines lines;
  std::vector<char> near, touched;
  std::vector<char> last_broken;    // the links' broken flags when near, touched and the cache were made
  mutable BrittleDEM::TipCache cache;    // the tips' geometry while no link breaks

  void fill_owned(const BrittleState &state, double **reference);
  void build();
  void store_line(int link);
  bool broken(int s_index, int atom) const;
};

}    // namespace LAMMPS_NS

#endif
