/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/break skip yes. A check may be left out when
   it provably finds no bond at K_IC, so the run breaks the same bonds at
   the same steps as one that checks every time.

   The proof. Between checks, bonds only break (never heal), so a disk's
   pairs are those of the last check or fewer, and a tip pair (pairs tip)
   reads the mean tensor of the disk's intact pairs. With N = kn dn and
   T = kt dt (intact bonds), a pair's s_n, s_t and trace S are linear in
   its two bonds' (dn, dt), so its principal stresses and A = S - 2 s_n
   change by at most sums over the two bonds of a coefficient times
   |change of dn| + c |change of dt| (|d lambda| <= |dS| + |ds_n| + |ds_t|,
   |dA| <= |dS| + 2 |ds_n|); c is a fixed weight, any c > 0 holds. Let D
   be the largest of |change of dn| + c |change of dt| over the intact
   bonds since the last check. A pair's ratio is s_I scale (scale =
   k_factor / (alpha K_IC)), s_I its principal stress within 45 degrees of
   its bisector: the larger one unless A > 0. So a pair's ratio stays
   below 1 while D is below its budget:
     - (1 - upper) / G, upper its larger principal stress times scale and G
       its growth per unit D (any branch);
     - or, while A > 0 cannot have reached 0 (D below A / (2 a)), also
       (1 - ratio) / G.
   A tip pair's mean tensor changes by at most its disk's largest change of
   an intact pair's, so it takes that growth and the larger principal
   stress. Which pairs a disk has depends on the angles between its bonds:
   that stays while every bond has turned by less than half the smallest
   distance of a gap between consecutive bonds from the limits of
   adjacency (60 degrees +- ADJACENT_TOLERANCE, and 0).

   No LAMMPS types; fix brittle/break gathers the numbers and bond brittle
   measures D.
------------------------------------------------------------------------- */

#ifndef BRITTLE_CHECK_SKIP_H
#define BRITTLE_CHECK_SKIP_H

#include "brittle_disk_pairs.h"
#include "brittle_pair_criterion.h"

#include <algorithm>
#include <cmath>

namespace BrittleDEM {

// room kept below 1 for round-off: a ratio bounded by 1 - ROOM computes below 1
constexpr double SKIP_ROOM = 1.0e-9;

// what a check leaves for the skips after it (the smallest over the disks)
// (constructors, not member initializers: LAMMPS's in-tree build is C++11)
struct CheckBound {
  double budget;    // the largest D a skip can allow
  double margin;    // smallest distance of a gap from a change of the pairs (radians)
  CheckBound(double b = 1.0e300, double m = 4.0) : budget(b), margin(m) {}
};

// how far the bonds have moved since the check (the largest over the bonds)
struct BondChange {
  double d;        // |change of dn| + c |change of dt|, intact bonds
  double angle;    // change of any bond's direction
  BondChange() : d(0.0), angle(0.0) {}
};

// per bond of an intact pair read with constants c, its bonds' stiffnesses
// at most kn, kt: the coefficients of |change of dn| and |change of dt| in
// the change of the principal stresses (l_n, l_t) and of A (a_n, a_t)
struct PairGrowth {
  double l_n, l_t, a_n, a_t;
};

inline PairGrowth pair_growth(const PairConstants &c, double kn, double kt)
{
  const double trace_n = c.stiffness * (SQRT3 * c.inv_nn + c.inv_tt);    // dS per |d dn|
  const double trace_t = c.stiffness * (c.inv_nn + SQRT3 * c.inv_tt);    // dS per |d dt|
  const double sn_n = 0.5 * SQRT3 * kn * c.inv_dh, sn_t = 0.5 * kt * c.inv_dh;    // ds_n
  const double st_n = 0.5 * kn * c.inv_dh, st_t = 0.5 * SQRT3 * kt * c.inv_dh;    // ds_t
  return {trace_n + sn_n + st_n, trace_t + sn_t + st_t, trace_n + 2.0 * sn_n, trace_t + 2.0 * sn_t};
}

// the weight c of the measure D that matches the growth of these constants
inline double change_weight_of(const PairGrowth &g) { return g.l_t / g.l_n; }

// the growth of a pair's ratio per unit D (its two bonds), of weight c
inline double per_unit_change(double coefficient_n, double coefficient_t, double c)
{
  return 2.0 * std::max(coefficient_n, coefficient_t / c);
}

// one disk's budget (DiskBound::add_intact, add_tip, then budget())
struct DiskBound {
  double intact;    // the smallest budget of its intact pairs
  double tip;       // the smallest (1 - upper) / scale of its tip pairs
  double growth;    // the largest principal growth of its intact pairs per unit D
  DiskBound() : intact(1.0e300), tip(1.0e300), growth(0.0) {}
  void add_intact(const PairStress &p, double scale, const PairGrowth &g, double c)
  {
    const double l = per_unit_change(g.l_n, g.l_t, c), G = scale * l;
    const double upper = std::max(p.s_I, p.s_II) * scale, ratio = p.s_I * scale;
    const double room = 1.0 - SKIP_ROOM;
    double b = (room - upper) / G;
    if (p.A > 0.0) {
      // s_I is the smaller principal stress while A stays above the tie of set_principal()
      const double tie = 1.0e-12 * (std::fabs(p.s_I + p.s_II) + std::fabs(p.s_n) + std::fabs(p.s_t));
      const double flip = (p.A - tie) / per_unit_change(g.a_n, g.a_t, c);
      b = std::max(b, std::min(flip, (room - ratio) / G));
    }
    intact = std::min(intact, std::max(b, 0.0));
    growth = std::max(growth, l);
  }
  void add_tip(const PairStress &p, double scale)
  {
    tip = std::min(tip, std::max((1.0 - SKIP_ROOM - std::max(p.s_I, p.s_II) * scale) / scale, 0.0));
  }
  double budget() const { return std::min(intact, growth > 0.0 ? tip / growth : tip); }
};

// the smallest distance of a gap between consecutive bonds (sorted) from 0
// and from the limits of adjacency
template <class Bond> double adjacency_margin(const Bond *bonds, int n)
{
  if (n < 2) return 4.0;
  int order[MAX_DISK_BONDS];
  const int nb = sort_by_angle(bonds, n, order);
  double margin = 4.0;
  for (int q = 0; q < nb; q++) {
    const double gap = gap_between(bonds[order[q]], bonds[order[(q + 1) % nb]]);
    margin = std::min({margin, gap, std::fabs(gap - (PI / 3.0 - ADJACENT_TOLERANCE)),
                       std::fabs(gap - (PI / 3.0 + ADJACENT_TOLERANCE))});
  }
  return margin;
}

// whether the check can be left out: no ratio can have reached 1 (with room
// for round-off) and no disk's pairs can have changed
inline bool skip_is_safe(const CheckBound &b, const BondChange &c)
{
  return c.d < b.budget && 2.0 * c.angle < b.margin * (1.0 - SKIP_ROOM);
}

}    // namespace BrittleDEM

#endif
