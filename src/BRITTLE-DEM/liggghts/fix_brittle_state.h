/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: the fix that holds the lattice state
   (brittle_state.h). It replaces ../fix_brittle_state.h in the LIGGGHTS
   build (scripts/build-liggghts-from-source.sh), because the LAMMPS one is
   LAMMPS 2021's fix property/atom with a custom integer array i2_NAME, and
   LIGGGHTS has neither: its fix property/atom is a different class (per-atom
   doubles of its own), and its Atom has no custom arrays. This fix keeps
   the integer array itself, with the atoms as they grow, sort and migrate.
   Its limits (doc/liggghts.rst): no data-file section (write_data does not
   write the state, read_data cannot read it back) and no restart records.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(BRITTLE/STATE,FixBrittleState)

#else

#ifndef LMP_FIX_BRITTLE_STATE_H
#define LMP_FIX_BRITTLE_STATE_H

#include "fix.h"

#include <array>
#include <string>

namespace LAMMPS_NS {

class FixBrittleState : public Fix {
 public:
  static constexpr const char *SECTION = "BRITTLE_BONDS";

  // "ID all property/atom i2_NAME N ghost no" (LAMMPS's form), made as this fix
  static void add(class LAMMPS *, const std::string &command);
  static std::string read_command();

  FixBrittleState(class LAMMPS *, int, char **);
  ~FixBrittleState();
  int setmask();
  void grow_arrays(int);
  void copy_arrays(int, int, int);
  void set_arrays(int);
  int pack_exchange(int, double *);
  int unpack_exchange(int, double *);
  double memory_usage();

  static FixBrittleState *of(class LAMMPS *);

  // no data file carries forces or energy accounts in LIGGGHTS
  void hand_over_forces(class FixBrittleContinue *) {}
  void hand_over_break(class FixBrittleBreak *) {}
  bool take_released(const char *, double &) { return false; }
  bool take_boundary(const char *, std::array<double, 4> &) { return false; }

  const std::string &array_name() const { return name; }
  int columns() const { return ncols; }
  int **rows;

 private:
  std::string name;
  int ncols;
};

}    // namespace LAMMPS_NS

#endif
#endif
