/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: which pairs of a disk's bonds the criterion evaluates, and
   which bond of a pair breaks (MODEL.md 3): the bonds in counter-clockwise
   order, adjacent ones 60 degrees apart, the more tensioned intact bond of
   the pair (ties to the smaller partner ID). One definition for fix
   brittle/break and the quasi-static solver; no LAMMPS types.

   Bond is any struct with the members angle (direction from the disk), N
   (normal force, > 0 in tension) and broken.
------------------------------------------------------------------------- */

#ifndef BRITTLE_DISK_PAIRS_H
#define BRITTLE_DISK_PAIRS_H

#include "brittle_contact_law.h"

#include <algorithm>
#include <cmath>

namespace BrittleDEM {

// pairs of bonds whose directions are this close to 60 degrees are adjacent
constexpr double ADJACENT_TOLERANCE = 0.3;
constexpr int MAX_DISK_BONDS = 16;    // bonds per disk the criterion looks at

// the first n (at most MAX_DISK_BONDS) bonds in counter-clockwise order
// (insertion sort: at most a few); returns their count
template <class Bond> int sort_by_angle(const Bond *bonds, int n, int *order)
{
  const int nb = std::min(n, MAX_DISK_BONDS);
  for (int q = 0; q < nb; q++) {
    int r = q;
    while (r > 0 && bonds[order[r - 1]].angle > bonds[q].angle) {
      order[r] = order[r - 1];
      r--;
    }
    order[r] = q;
  }
  return nb;
}

// the angle from bond a to the next bond b counter-clockwise, in [0, 2 pi)
template <class Bond> double gap_between(const Bond &a, const Bond &b)
{
  const double gap = b.angle - a.angle;
  return gap < 0.0 ? gap + 2.0 * PI : gap;
}

// For every pair the criterion evaluates, visit(i, j, c, o): i and j the
// pair's bonds (j counter-clockwise from i), c the one that breaks when the
// pair reaches K_IC and o the other (indices into bonds). intact_only: a
// pair with a broken bond is skipped (pairs intact); else only a pair of
// two broken bonds is. tag_of(bond index) gives the partner's atom ID.
template <class Bond, class TagOf, class Visit>
void for_each_pair(const Bond *bonds, int n, bool intact_only, TagOf tag_of, Visit visit)
{
  if (n < 2) return;
  int order[MAX_DISK_BONDS];
  const int nb = sort_by_angle(bonds, n, order);
  for (int q = 0; q < nb; q++) {
    const int i = order[q], j = order[(q + 1) % nb];
    const Bond &bi = bonds[i], &bj = bonds[j];
    if (std::fabs(gap_between(bi, bj) - PI / 3.0) > ADJACENT_TOLERANCE) continue;    // not adjacent
    if (bi.broken && bj.broken) continue;
    if (intact_only && (bi.broken || bj.broken)) continue;
    // the more tensioned intact bond of the pair; ties go to the smaller partner ID
    const bool i_first =
        bj.broken || (!bi.broken && (bi.N > bj.N || (bi.N == bj.N && tag_of(i) < tag_of(j))));
    visit(i, j, i_first ? i : j, i_first ? j : i);
  }
}

}    // namespace BrittleDEM

#endif
