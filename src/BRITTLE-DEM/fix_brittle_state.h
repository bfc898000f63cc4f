/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the fix that holds the lattice state (brittle_state.h) and
   writes it to data files at any size.

   It is LAMMPS's fix property/atom (style name "property/atom", so that it
   may exist before read_data makes the box, and restart files of earlier
   versions match it), with a data-file section of its own: BRITTLE_BONDS,
   one short line per atom and per bond slot, doubles in full precision
   (%.17g, exact through strtod), so no line comes near the 255 characters
   read_data reads. Its line count is announced by a header line, which
   read_data passes to this fix when it is named in the fix keyword:

     read_data FILE fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS

   A read_data without it stops at that header line, whose text names the
   command. The rows of the first format (section BRITTLE_STATE, one row
   of integers per atom, written by fix property/atom) are still read.
   The section also carries the forces and torques of the last step, as
   restart files do (fix brittle/continue), with the digest of the state
   they belong to, so that a run continued from a data file starts from
   the same half kick as the unsplit run. It carries fix brittle/break's
   pairs track and timing crossing state too, as restart files do
   (brittle_break_data.h), and bond style brittle's pre-crack tip lines
   (brittle_tip_lines.h), which this fix's global restart data holds, and
   the energy accounts of compute brittle/energy (brittle_energy_data.h).
------------------------------------------------------------------------- */

#ifndef LMP_FIX_BRITTLE_STATE_H
#define LMP_FIX_BRITTLE_STATE_H

#include "brittle_break_data.h"
#include "brittle_energy_data.h"
#include "fix_property_atom.h"

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace LAMMPS_NS {

class FixBrittleState : public FixPropertyAtom {
 public:
  static constexpr const char *SECTION = "BRITTLE_BONDS";
  // the lines of the section: first "forces yes DIGEST" or "forces no",
  // then per atom "atom-ID 0 theta [fx fy fz tx ty tz]", and per slot
  // s = 1..N "atom-ID s partner-ID flags l0 a0", "atom-ID s 0" if empty
  static constexpr int COLUMNS = 10;    // packed per line: ID, s, then up to 8 values

  // "fix ID group property/atom ..." made as this class
  static void add(class LAMMPS *, const std::string &command);
  // the user command that reads the section back
  static std::string read_command();

  FixBrittleState(class LAMMPS *, int, char **);
  // the lattice state's fix, if it exists
  static FixBrittleState *of(class LAMMPS *);

  // (on every rank) give the forces read from a data file to fix
  // brittle/continue, once, if every owned atom has them
  void hand_over_forces(class FixBrittleContinue *);
  // (on every rank) give fix brittle/break its state read from a data file
  // (pairs track, timing crossing), once, if every owned atom has it
  void hand_over_break(class FixBrittleBreak *to) { break_data.hand_over(to, lmp); }
  // (every rank) a fix's energy account read from a data file, by its ID, once
  bool take_released(const char *fix_id, double &r) { return energy_data.take_released(fix_id, r); }
  bool take_boundary(const char *fix_id, std::array<double, 4> &a) { return energy_data.take_boundary(fix_id, a); }

  void read_data_header(char *) override;
  bigint read_data_skip_lines(char *) override;
  void read_data_section(char *, int, char *, tagint) override;
  void write_data_header(FILE *, int) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;
  // bond style brittle's pre-crack tip lines (brittle_tip_lines.h) go in
  // the restart file's global part of this fix
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  bigint announced_lines;    // of the last header line read; -1: none
  int announced_slots;
  // written: whether the forces of the last step are the state's, and its digest
  bool writes_forces;
  uint64_t written_digest;
  // read: the forces line's verdict, and the owned atoms' forces by atom ID
  bool file_has_forces;
  uint64_t file_digest;
  std::unordered_map<tagint, std::array<double, 6>> read_forces;
  BrittleBreakData break_data;    // fix brittle/break's part, written and read
  BrittleEnergyData energy_data;  // the energy accounts, written and read
  // lines read of the announced ones, and per owned atom (each needs 1 + slots)
  bigint lines_read;
  std::unordered_map<tagint, int> lines_of_atom;
  void check_complete();
  int slots() const;
  bool ours(const char *keyword) const;
  void read_line(char *line, tagint id_offset, class BrittleState &state);
  void read_forces_line(char *line);
  const BrittleTipLines &precrack_tips() const;

};

}    // namespace LAMMPS_NS

#endif
