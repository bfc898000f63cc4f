/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/break's state in data files, the part of the
   BRITTLE_BONDS section (fix_brittle_state.h) that its restart data holds
   too. Under pairs track: "track N", N lines "tipline A B l0 l1 l2 l3" (a
   broken bond's atom IDs and its tip line) and per atom "atom-ID -1 X Y"
   (its reference position, the lattice at rest). Under timing crossing:
   "crossing STEP" (the last check's step) and per atom "atom-ID -2 ..."
   and "atom-ID -3 ...", four (partner-ID, ratio) pairs each, the ratios of
   its bonds at that check. Written after the forces line and with each
   atom's angle line; read back into the fix at the setup of its first run.
   The pre-cracks' tip lines of bond style brittle (brittle_tip_lines.h),
   with or without the fix: "pretips N", N lines "pretip A B l0 l1 l2 l3",
   read back into the bond style when the section is complete.
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_BREAK_DATA_H
#define LMP_BRITTLE_BREAK_DATA_H

#include "brittle_crossing.h"
#include "brittle_tip_lines.h"
#include "lmptype.h"

#include <array>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

class FixBrittleBreak;

class BrittleBreakData {
 public:
  static constexpr int VALUES = 8;    // values of a row after atom-ID and its kind

  // writing: take the state of the fix brittle/break that has one, and the
  // pre-cracks' tip lines (every rank)
  void capture(class Modify *modify, const BrittleTipLines &precrack);
  bigint extra_lines(bigint natoms) const;    // the lines it adds to the section
  int rows_per_atom() const;
  // atom i's rows: buf[r][1] its kind (< 0, as ubuf), then VALUES values; returns the count
  int pack(int i, double id, double **buf) const;
  void write_global(FILE *fp) const;
  static void write_row(FILE *fp, tagint id, int kind, const double *values);

  // reading: at the section's first line
  void reset();
  // one of its global lines ("track", "tipline", "crossing"); stops with an
  // error naming a malformed one. False: not its line
  bool read_global(const char *line, class Error *error, const char *section);
  // a row kind (< 0) the file announced, and how many values it has (0: none)
  int values_of(long long kind) const;
  void keep_row(tagint tag, long long kind, const double *values);
  int rows_per_atom_read() const;
  bigint global_lines_read() const;
  std::string row_forms() const;    // for error messages
  // (every rank) to the fix, once, if every owned atom has its rows
  void hand_over(FixBrittleBreak *to, class LAMMPS *lmp);
  // (every rank) the pre-cracks' tip lines read, if the file has them
  void hand_over_precrack(BrittleTipLines &to) const;

 private:
  FixBrittleBreak *source = nullptr;
  bool track = false, crossing = false;
  std::vector<double> lines, pretips;
  bigint last_check = -1;
  // read
  bool file_track = false, file_crossing = false;
  bigint file_lines = 0, file_last_check = -1, file_pretips = -1;
  std::vector<double> read_lines, read_pretips;
  std::unordered_map<tagint, std::array<double, 2>> reference;
  std::unordered_map<tagint, std::array<double, BrittleDEM::CROSSING_COLUMNS>> ratios;
};

}    // namespace LAMMPS_NS

#endif
