/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: per-atom state of the bonded disk lattice.

   Each atom row holds its rotation angle theta and, per bond slot, the
   partner's tag, flags and the bond's reference length and angle offset.
   Slots are keyed by partner tag, so the state survives any reordering
   of bond lists (read_data, newton off). The rows live in an integer
   array of fix BRITTLE_STATE (FixBrittleState, a fix property/atom: it
   brings exchange, sorting and restart files, and may exist before
   read_data), with doubles stored bit-exactly as two ints. Data files
   hold the state in that fix's section BRITTLE_BONDS, one line per atom
   and per slot in full precision (fix_brittle_state.h).
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_STATE_H
#define LMP_BRITTLE_STATE_H

#include "lmptype.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

namespace LAMMPS_NS {

class BrittleState {
 public:
  static constexpr const char *FIX_ID = "BRITTLE_STATE";
  static constexpr const char *ARRAY_NAME = "brittle_state";
  static constexpr int DEFAULT_SLOTS = 6;
  static constexpr int MAX_SLOTS = 64;    // bonds per atom the state can hold

  // BROKEN: no cohesion, a compression-only contact unless NO_CONTACT;
  // DROPPED: a broken bond whose crack opened wide, removed from the bond
  // topology (the slot stays, so the rupture is still counted);
  // FACE: its contact pushes along a crack-face normal (brittle_face_contact.h)
  // whose angle psi to the bond is packed in the flags' bits from FACE_SHIFT
  enum SlotFlag { BROKEN = 1, NO_CONTACT = 2, DROPPED = 4, FACE = 8 };
  // partner of a dropped slot whose atom was deleted (and the IDs reset):
  // no atom ID matches it; the slot still counts its rupture, once
  static constexpr int GONE_PARTNER = -1;
  static constexpr int FACE_SHIFT = 8;
  static constexpr int FACE_STEPS = 1 << 21;    // per pi/2: 7.5e-7 rad resolution
  static constexpr double HALF_PI = 1.57079632679489661923;

  // flags of a face contact at angle psi in [-pi/2, pi/2] (ints, so exact in restarts)
  static int face_flags(double psi)
  {
    const long q = std::lround(psi / HALF_PI * FACE_STEPS) + FACE_STEPS;
    return FACE | (int) (q << FACE_SHIFT);
  }
  static double face_psi(int flags)
  {
    return (double) ((flags >> FACE_SHIFT) - FACE_STEPS) * HALF_PI / FACE_STEPS;
  }

  // Make sure the storage fix exists with at least nslots slots.
  // Creates "fix BRITTLE_STATE all property/atom i2_brittle_state N" (as FixBrittleState),
  // or grows it, keeping its contents. Returns the slot count.
  static int ensure(class LAMMPS *lmp, int nslots);
  // Slot count of an existing storage fix, 0 if there is none.
  static int slots_of(class LAMMPS *lmp);

  // Bind to the current storage (call again after atoms may have grown).
  bool bind(class LAMMPS *lmp);

  static int columns(int nslots) { return 2 + 6 * nslots; }
  // whether slot s of atom i and slot r of atom j hold the same state: the
  // same flags, l0 and a0 to round-off (the two copies of a bond across a
  // periodic boundary see images whose positions differ in the last bits)
  bool same_slot(int i, int s, int j, int r) const
  {
    const double tol = 1e-12;
    const double dl = l0(i, s) - l0(j, r), da = std::remainder(a0(i, s) - a0(j, r), 6.283185307179586);
    // a face angle is quantised from each copy's own a0: one step apart at most
    const int fi = flags(i, s), fj = flags(j, r), low = (1 << FACE_SHIFT) - 1;
    const bool same_flags = (fi & low) == (fj & low) && std::abs((fi >> FACE_SHIFT) - (fj >> FACE_SHIFT)) <= 1;
    return same_flags && std::fabs(dl) <= tol * std::fabs(l0(i, s)) && std::fabs(da) <= tol;
  }

  double theta(int i) const { return get_double(row(i)); }
  void set_theta(int i, double v) { put_double(row(i), v); }

  // slot of atom i bonded to partner, -1 if none
  int find(int i, tagint partner) const
  {
    const int *r = row(i);
    for (int s = 0; s < nslots; s++)
      if (r[2 + 6 * s] == partner) return s;
    return -1;
  }
  // new slot of atom i for partner, -1 if all slots are taken
  int add(int i, tagint partner, double l0, double a0)
  {
    int s = find(i, 0);
    if (s < 0) return -1;
    int *r = slot(i, s);
    r[0] = partner;
    r[1] = 0;
    put_double(r + 2, l0);
    put_double(r + 4, a0);
    return s;
  }
  void clear_slot(int i, int s) { std::memset(slot(i, s), 0, 6 * sizeof(int)); }
  // every value of slot s of atom i (a data file's line)
  void set_slot(int i, int s, tagint partner, int flags, double l0, double a0)
  {
    int *r = slot(i, s);
    r[0] = (int) partner;
    r[1] = flags;
    put_double(r + 2, l0);
    put_double(r + 4, a0);
  }

  tagint partner(int i, int s) const { return slot(i, s)[0]; }
  void set_partner(int i, int s, tagint p) { slot(i, s)[0] = (int) p; }
  int flags(int i, int s) const { return slot(i, s)[1]; }
  void set_flags(int i, int s, int f) { slot(i, s)[1] = f; }
  double l0(int i, int s) const { return get_double(slot(i, s) + 2); }
  double a0(int i, int s) const { return get_double(slot(i, s) + 4); }
  void set_a0(int i, int s, double v) { put_double(slot(i, s) + 4, v); }

  int nslots = 0;

 private:
  int **rows = nullptr;

  int *row(int i) const { return rows[i]; }
  int *slot(int i, int s) const { return rows[i] + 2 + 6 * s; }
  static double get_double(const int *p)
  {
    double v;
    std::memcpy(&v, p, sizeof(double));
    return v;
  }
  static void put_double(int *p, double v) { std::memcpy(p, &v, sizeof(double)); }
};

}    // namespace LAMMPS_NS

#endif
