/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the energy accounts of compute brittle/energy in data files
   (the BRITTLE_BONDS section, fix_brittle_state.h), as restart files keep
   them: the accumulated terms a state alone does not give.
     "dissipated D P S"       bond style brittle: the dampers' dissipation,
                              their power at step S (the trapezoid's last point)
     "released ID R"          each fix brittle/break: the energy its ruptures released
     "boundary ID W P RX RY"  each fix brittle/boundary: its work, power and reaction
   The bond style takes its line when the section is complete; each fix
   takes its own, by fix ID, at the setup of its first run (once).
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_ENERGY_DATA_H
#define LMP_BRITTLE_ENERGY_DATA_H

#include "lmptype.h"

#include <array>
#include <cstdio>
#include <map>
#include <string>

namespace LAMMPS_NS {

class BrittleEnergyData {
 public:
  // writing (rank 0): the accounts of the bond style and the fixes now
  void capture(class LAMMPS *lmp);
  bigint extra_lines() const;
  void write_global(FILE *fp) const;

  // reading (every rank): at the section's first line
  void reset();
  // one of its lines; stops with an error naming a malformed one. False: not its line
  bool read_global(const char *line, class Error *error, const char *section);
  bigint global_lines_read() const { return lines_read; }
  // when the section is complete: the bond style's account
  void hand_over_bond(class LAMMPS *lmp);
  // at a fix's first setup: its account, if the file had one for its ID (then forgotten)
  bool take_released(const std::string &id, double &released);
  bool take_boundary(const std::string &id, std::array<double, 4> &account);

 private:
  bool has_bond = false;
  std::array<double, 3> bond{};    // dissipated, power, step
  std::map<std::string, double> released;
  std::map<std::string, std::array<double, 4>> boundary;
  bigint lines_read = 0;
};

}    // namespace LAMMPS_NS

#endif
