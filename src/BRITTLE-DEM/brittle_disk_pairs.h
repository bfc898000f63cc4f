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
#include "brittle_pair_criterion.h"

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

// Which pairs the criterion evaluates (keyword pairs of fix brittle/break).
// INTACT: pairs of two intact bonds (the paper's convention). ANY: also a
// pair with one broken bond, from the bonds' own forces. TIP: also a pair
// with one broken bond, from the mean stress of the disk's intact pairs:
// the crack has entered the pair's triangle through the broken bond, and the
// pair stands for the segment that continues it across the intact one.
// TRACK: pairs of two intact bonds in triangles no crack has entered, and
// the crack tips of brittle/quasistatic (brittle_crack_tracker.h).
enum class PairSet { INTACT, ANY, TIP, TRACK };

// For every pair the criterion evaluates, visit(i, j, c, o): i and j the
// pair's bonds (j counter-clockwise from i), c the one that breaks when the
// pair reaches K_IC and o the other (indices into bonds). A pair of two
// broken bonds is never evaluated. tag_of(bond index) gives the partner's
// atom ID.
// for_each_pair over the nb bonds in the counter-clockwise order of sort_by_angle()
template <class Bond, class TagOf, class Visit>
void for_each_sorted_pair(const Bond *bonds, const int *order, int nb, PairSet set, TagOf tag_of,
                          Visit visit)
{
  const bool intact_only = set == PairSet::INTACT || set == PairSet::TRACK;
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

template <class Bond, class TagOf, class Visit>
void for_each_pair(const Bond *bonds, int n, PairSet set, TagOf tag_of, Visit visit)
{
  if (n < 2) return;
  int order[MAX_DISK_BONDS];
  const int nb = sort_by_angle(bonds, n, order);
  for_each_sorted_pair(bonds, order, nb, set, tag_of, visit);
}

// The stress of every pair the criterion evaluates: visit(i, j, c, o, p),
// as for_each_pair, with p the pair's stress. sample(q) is bond q as a
// BondSample, constants(c) the PairConstants of the pair whose breaking bond
// is c. With PairSet::TIP a pair with a broken bond reads the mean tensor of
// the disk's intact pairs across its own line (stress_across); a disk with
// no intact pair has no tip pair.
template <class Bond, class TagOf, class Sample, class Constants, class Visit>
void for_each_pair_stress(const Bond *bonds, int n, PairSet set, TagOf tag_of, Sample sample,
                          Constants constants, Visit visit)
{
  if (n < 2) return;
  int order[MAX_DISK_BONDS];    // sorted once for both passes
  const int nb = sort_by_angle(bonds, n, order);
  bool any_broken = false;
  for (int q = 0; q < nb; q++) any_broken |= bonds[q].broken;
  // no broken bond: every set evaluates the same pairs, each from its own
  // bonds, and no tip pair needs the mean (the common case, in one pass)
  if (!any_broken) {
    for_each_sorted_pair(bonds, order, nb, set, tag_of, [&](int i, int j, int c, int o) {
      visit(i, j, c, o, pair_stress(sample(i), sample(j), constants(c)));
    });
    return;
  }
  StressTensor mean{0.0, 0.0, 0.0};
  int intact = 0;
  // TIP: the intact pairs' stresses, by the index of their first bond, kept
  // from the pass that averages them for the second pass
  PairStress seen[MAX_DISK_BONDS];
  bool have[MAX_DISK_BONDS] = {false};
  if (set == PairSet::TIP)
    for_each_sorted_pair(bonds, order, nb, PairSet::INTACT, tag_of, [&](int i, int j, int c, int) {
      seen[i] = pair_stress(sample(i), sample(j), constants(c));
      have[i] = true;
      const StressTensor t = stress_tensor(seen[i]);
      mean.xx += t.xx;
      mean.yy += t.yy;
      mean.xy += t.xy;
      intact++;
    });
  if (intact > 0) {
    mean.xx /= intact;
    mean.yy /= intact;
    mean.xy /= intact;
  }
  for_each_sorted_pair(bonds, order, nb, set, tag_of, [&](int i, int j, int c, int o) {
    if (set == PairSet::TIP && (bonds[i].broken || bonds[j].broken)) {
      if (intact == 0) return;
      constexpr double INV_SQRT3 = 1.0 / SQRT3;
      const double nx = (bonds[i].ex + bonds[j].ex) * INV_SQRT3;
      const double ny = (bonds[i].ey + bonds[j].ey) * INV_SQRT3;
      visit(i, j, c, o, stress_across(mean, nx, ny, constants(c).k_factor));
    } else {
      visit(i, j, c, o, have[i] ? seen[i] : pair_stress(sample(i), sample(j), constants(c)));
    }
  });
}

}    // namespace BrittleDEM

#endif
