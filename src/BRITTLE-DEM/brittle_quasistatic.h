/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: brittle/quasistatic, exact quasi-static crack growth of
   the linear lattice under imposed displacements, event by event: the
   equilibrium at unit load, the load factor at which the next pair
   reaches K_IC (the criterion of a fix brittle/break), the rupture, and
   again, with no time steps (doc/brittle_quasistatic.rst).
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(brittle/quasistatic,BrittleQuasistatic);
// clang-format on
#else

#ifndef LMP_BRITTLE_QUASISTATIC_H
#define LMP_BRITTLE_QUASISTATIC_H

#include "command.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class BrittleStaticLattice;

class BrittleQuasistatic : public Command {
 public:
  BrittleQuasistatic(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  struct Displace {
    int group;
    double value[3];      // x, y, theta per unit load; NaN: free
    std::string var[3];   // or an atom-style variable's name, evaluated per atom
  };
  std::vector<Displace> displace;
  int measure_group = -1, measure_component = -1;
  bigint stop_ruptures = -1;
  double stop_drop = 0.0;
  double stop_reach[3] = {0.0, 0.0, -1.0};
  std::string series_file;
  int dump_every = 0, print_every = 10, max_columns = 400;
  bool leave_loaded = true;
  std::string prefix = "qs";

  class FixBrittleBreak *fix = nullptr;
  class BondBrittle *bond = nullptr;

  void parse(int, char **);
  // per owned atom, the imposed (x, y, theta) at unit load, NaN where free
  std::vector<double> imposed_here();
  std::unique_ptr<BrittleStaticLattice> gather();
  void set_variable(const std::string &name, double value);
};

}    // namespace LAMMPS_NS

#endif
#endif
