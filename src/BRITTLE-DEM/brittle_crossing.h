/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/break ... timing crossing. A check finds a bond
   over K_IC up to N steps after its ratio crossed 1; the bond's forces
   acted on its disks in the meantime. Interpolating the ratio linearly
   between the last check and this one gives the crossing time, and the
   impulse the bond gave after it is taken back, so that the run follows
   the model in which the bond breaks at the crossing (the error of the
   timing goes from O(dt) to O(dt^2)). Each disk keeps, per bond, its ratio
   at the last check in a row of partner IDs and ratios. No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_CROSSING_H
#define BRITTLE_CROSSING_H

namespace BrittleDEM {

constexpr int CROSSING_BONDS = 8;    // bonds per disk whose last ratio is kept
constexpr int CROSSING_COLUMNS = 2 * CROSSING_BONDS;

// the ratio of the bond to partner at the last check, -1 if none was kept
// (row: partner ID, ratio; IDs as doubles, exact below 2^53; 0 ends it)
inline double last_ratio(const double *row, double partner)
{
  for (int q = 0; q < CROSSING_BONDS && row[2 * q] != 0.0; q++)
    if (row[2 * q] == partner) return row[2 * q + 1];
  return -1.0;
}

// keep the n ratios of this check (at most CROSSING_BONDS; ratio < 0: not
// evaluated, not kept)
inline void keep_ratios(double *row, const double *partners, const double *ratios, int n)
{
  int m = 0;
  for (int q = 0; q < n && m < CROSSING_BONDS; q++) {
    if (ratios[q] < 0.0) continue;
    row[2 * m] = partners[q];
    row[2 * m + 1] = ratios[q];
    m++;
  }
  for (; m < CROSSING_BONDS; m++) row[2 * m] = row[2 * m + 1] = 0.0;
}

// the fraction of the interval since the last check that lies after the
// crossing of 1, from the ratio then (before, < 0 if unknown) and now (>= 1);
// 0 where the ratio did not rise through 1 (it was over it, or is unknown)
inline double late_fraction(double before, double now)
{
  if (!(before >= 0.0 && before < 1.0 && now >= 1.0)) return 0.0;
  return (now - 1.0) / (now - before);
}

}    // namespace BrittleDEM

#endif
