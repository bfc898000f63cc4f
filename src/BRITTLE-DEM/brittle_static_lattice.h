/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the lattice of brittle/quasistatic, gathered on one rank:
   the disks and bonds in atom-ID order, their linear statics
   (brittle_static_system.h), and the fracture criterion of fix
   brittle/break evaluated on the unit-load solution (the same pair
   selection, brittle_disk_pairs.h, and pair stress,
   brittle_pair_criterion.h). K_tt is positively homogeneous in the load
   factor, so a pair reaches K_IC at lambda = K_IC / K_tt(unit load).
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_STATIC_LATTICE_H
#define LMP_BRITTLE_STATIC_LATTICE_H

#include "brittle_contact_law.h"
#include "brittle_crack_tracker.h"
#include "brittle_static_system.h"
#include "brittle_tip_lines.h"
#include "lmptype.h"

#include <map>
#include <memory>
#include <vector>

namespace LAMMPS_NS {

class BondBrittle;
class FixBrittleBreak;

class BrittleStaticLattice {
 public:
  struct Disk {
    tagint tag;
    double x, y, radius, theta;
    int mask;
  };
  struct Link {
    int a, b;              // disk indices, tag of a < tag of b
    int type;              // bond type (0: dropped from the topology)
    double l0, ex, ey;     // reference length, present direction from a to b
    int flags;             // BrittleState flags
    BrittleDEM::LinearRows line;    // rows of dn and dt
    double face_row[6];    // row of a face contact's gap (FACE flag)
    double face_nx, face_ny, face_lever;
    double angle;          // direction of (ex, ey), set by the constructor
    BrittleDEM::ContactStiffness k;    // kn, kt, set by the constructor
  };
  // a pair that reaches K_IC at load factor lambda, breaking bond 'bond'
  struct Critical {
    double lambda;
    double K1;           // its K_tt at unit load
    int bond, disk, other;    // the bond, the pair's disk, its other bond's partner (indices)
  };

  BrittleStaticLattice(std::vector<Disk> disks, std::vector<Link> links,
                       std::vector<double> imposed, BondBrittle *bond, FixBrittleBreak *fix,
                       BrittleDEM::StaticSystem::Options options);

  // solve at unit load and find what breaks next under the fix's rule
  // (empty: no pair is in tension)
  std::vector<Critical> next_ruptures();
  // solve at unit load only (u(), reaction()), without the criterion
  void solve();
  // per disk, the largest K_tt / (alpha K_IC) of its pairs at unit load, at the last solve
  const std::vector<double> &ratios() const { return ratio_unit; }
  void break_bond(int b);    // with a contact if the fix keeps contacts
  // pairs track: the ideal lines the tips start from, by the bonds' atom IDs
  void keep_tip_lines(const BrittleTipLines &lines);
  // pairs track: the ideal line (as BrittleTipLines keeps it) of the tip
  // advance that breaks bond b, found by the last next_ruptures; false if none
  bool advance_line(int b, BrittleTipLines::Line &line) const;

  const std::vector<double> &u() const { return displacement; }
  const std::vector<Disk> &disks() const { return disk; }
  const std::vector<double> &imposed() const { return held; }
  const std::vector<Link> &links() const { return link; }
  const BrittleDEM::StaticSystem &system() const { return *sys; }
  // the elastic energy bond b holds at unit load (released when it breaks)
  double released_unit(int b) const;
  // the force the imposed displacements apply at unit load, summed over
  // the disks with mask bit 'bits', component c
  double reaction(int bits, int c) const;

 private:
  std::vector<Disk> disk;
  std::vector<Link> link;
  BondBrittle *bond;
  FixBrittleBreak *fix;
  std::unique_ptr<BrittleDEM::StaticSystem> sys;
  std::vector<double> displacement, forces, ratio_unit;
  std::vector<char> in_group;
  std::vector<double> held;    // the imposed displacements at unit load
  double k_scale = 0.0;        // the largest K_tt at unit load of the first solve
  // pairs track: the lattice's triangles and crack tips, and the ideal
  // lines of the advances found by the last next_ruptures, by exit link
  std::unique_ptr<BrittleDEM::CrackTracker> tracker;
  std::map<int, BrittleDEM::CrackTracker::Line> advancing;

  std::vector<char> near_tip;    // disks within r_in of a tip (pairs track)
  void find_tips();
  void track_tips(std::vector<Critical> &found, double &top);

  double line_dn(int b) const;
  double line_dt(int b) const;
  // bond b's midpoint at rest, where a tip line's point is measured from
  void midpoint(int b, double &mx, double &my) const;
};

}    // namespace LAMMPS_NS

#endif
