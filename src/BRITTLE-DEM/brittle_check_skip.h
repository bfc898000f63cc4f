/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/break skip yes. A check may be left out when
   it provably finds no bond at K_IC, so the run breaks the same bonds at
   the same steps as one that checks every time.

   The proof. Between checks, bonds only break (never heal), so a disk's
   pairs are those of the last check or fewer, and a tip pair (pairs tip)
   reads the mean tensor of the disk's intact pairs. With N = kn dn and
   T = kt dt (intact bonds), a pair's s_n, s_t and trace S are linear in
   its two bonds' (dn, dt) (pair_derivatives()). Let D be the largest of
   |change of dn| + w |change of dt| over the intact bonds since the last
   check (w > 0 a fixed weight). Then a pair's principal stresses change
   by at most G D and its A = S - 2 s_n by at most a D (pair_growth()). A
   pair's ratio is s_I scale (scale = k_factor / (alpha K_IC)), s_I its
   principal stress within 45 degrees of its bisector: the larger one
   unless A > 0. So its ratio stays below 1 while D is below its budget:
     - (1 - upper) / (G scale), upper its larger principal stress times
       scale (whichever branch);
     - or, while A > 0 cannot have reached 0 (D below A / a), also
       (1 - ratio) / (G scale).
   A tip pair's tensor changes by at most its disk's largest change of an
   intact pair's, so it takes that growth (and |dA| <= 2 |d sigma|). Which
   pairs a disk has depends on the angles between its bonds: that stays
   while every bond has turned by less than half the smallest distance of
   a gap between consecutive bonds from the limits of adjacency (60
   degrees +- ADJACENT_TOLERANCE, and 0).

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

// A pair's S, s_n and s_t are linear in its bonds' (dn_i, dt_i, dn_j, dt_j)
// (pair_stress(), with N = kn dn and T = kt dt). Its principal stresses change
// by at most |dS/2| + |dS/2 - ds_n| + |ds_t|, and A = S - 2 s_n by |dS - 2 ds_n|;
// each term, over the changes of a bond with |d(dn)| + w |d(dt)| <= D, by D
// max(|its dn coefficient|, |its dt coefficient| / w), summed over the two bonds.
struct PairDerivatives {
  double S[4], s_n[4], s_t[4];    // by dn_i, dt_i, dn_j, dt_j
};

inline PairDerivatives pair_derivatives(const PairConstants &c, double kn, double kt)
{
  const double A_n = c.stiffness * (SQRT3 * c.inv_nn + c.inv_tt);
  const double A_t = c.stiffness * (c.inv_nn - SQRT3 * c.inv_tt);
  const double n = 0.5 * kn * c.inv_dh, t = 0.5 * kt * c.inv_dh;
  return {{A_n, A_t, A_n, -A_t}, {SQRT3 * n, t, SQRT3 * n, -t}, {-n, SQRT3 * t, n, SQRT3 * t}};
}

struct PairGrowth {
  double principal;    // growth of the principal stresses per unit D
  double a;            // of A
};

// the terms a dS + b ds_n + e ds_t whose sum bounds the change of the
// principal stresses, and the one of A
constexpr double PRINCIPAL_TERMS[3][3] = {{0.5, 0.0, 0.0}, {0.5, -1.0, 0.0}, {0.0, 0.0, 1.0}};
constexpr double A_TERM[3] = {1.0, -2.0, 0.0};

// a term's coefficient of variable q (dn_i, dt_i, dn_j, dt_j)
inline double term_coefficient(const PairDerivatives &d, int q, const double *t)
{
  return t[0] * d.S[q] + t[1] * d.s_n[q] + t[2] * d.s_t[q];
}

// a pair read with constants c, its bonds' stiffnesses in [kn_lo, kn_hi] and
// [kt_lo, kt_hi] (each coefficient is linear in one stiffness: its largest
// magnitude is at an end of the range), D of weight w
inline PairGrowth pair_growth(const PairConstants &c, double kn_lo, double kn_hi, double kt_lo, double kt_hi,
                              double w)
{
  const PairDerivatives lo = pair_derivatives(c, kn_lo, kt_lo), hi = pair_derivatives(c, kn_hi, kt_hi);
  // a term's bound per unit D, both bonds
  auto term = [&](const double *t) {
    double sum = 0.0;
    for (int bond = 0; bond < 2; bond++) {
      double most[2];
      for (int v = 0; v < 2; v++) {
        const int q = 2 * bond + v;
        most[v] = std::max(std::fabs(term_coefficient(lo, q, t)), std::fabs(term_coefficient(hi, q, t)));
      }
      sum += std::max(most[0], most[1] / w);
    }
    return sum;
  };
  return {term(PRINCIPAL_TERMS[0]) + term(PRINCIPAL_TERMS[1]) + term(PRINCIPAL_TERMS[2]), term(A_TERM)};
}

// the weight w of the measure D that balances a pair's dn and dt terms
// (any w > 0 gives a bound; this one for bonds of stiffness kn, kt)
inline double change_weight_of(const PairConstants &c, double kn, double kt)
{
  const PairDerivatives d = pair_derivatives(c, kn, kt);
  auto per = [&](int q) {
    double sum = 0.0;
    for (const double *t : PRINCIPAL_TERMS) sum += std::fabs(term_coefficient(d, q, t));
    return sum;
  };
  return per(0) > 0.0 && per(1) > 0.0 ? per(1) / per(0) : 1.0;
}

// a bound on the tie of set_principal(), below which A counts as 0
inline double tie_of(const PairStress &p)
{
  return 1.0e-12 * (std::fabs(p.s_I + p.s_II) + std::fabs(p.s_n) + std::fabs(p.s_t));
}

// one disk's budget (DiskBound::add_intact, add_tip, then budget())
struct DiskBound {
  double intact;    // the smallest budget of its intact pairs
  double tip;       // the smallest budget of its tip pairs, in units of 1 / growth
  double growth;    // the largest principal growth of its intact pairs per unit D
  DiskBound() : intact(1.0e300), tip(1.0e300), growth(0.0) {}
  void add_intact(const PairStress &p, double scale, const PairGrowth &g)
  {
    const double l = g.principal, G = scale * l;
    const double upper = std::max(p.s_I, p.s_II) * scale, ratio = p.s_I * scale;
    const double room = 1.0 - SKIP_ROOM;
    double b = (room - upper) / G;
    if (p.A > 0.0) {
      // s_I is the smaller principal stress while A stays above the tie of set_principal()
      const double flip = (p.A - tie_of(p)) / g.a;
      b = std::max(b, std::min(flip, (room - ratio) / G));
    }
    intact = std::min(intact, std::max(b, 0.0));
    growth = std::max(growth, l);
  }
  // a tip pair: its tensor, and so its A, changes by at most the growth of
  // the disk's intact pairs (|dA| <= 2 |d sigma|); in units of that growth
  void add_tip(const PairStress &p, double scale)
  {
    const double room = 1.0 - SKIP_ROOM;
    double b = (room - std::max(p.s_I, p.s_II) * scale) / scale;
    if (p.A > 0.0) b = std::max(b, std::min(0.5 * (p.A - tie_of(p)), (room - p.s_I * scale) / scale));
    tip = std::min(tip, std::max(b, 0.0));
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
