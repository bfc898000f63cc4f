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

  // the measured load: a group's disks, a component, the sense of its imposed
  // displacement and its mean value
  struct Measure {
    int bits, component;
    double sense, displacement;
  };
  // what the events have given (on rank 0)
  struct Tally {
    bigint events = 0, ruptures = 0;
    double peak = -1.0e300, lambda_peak = 0.0, first = 0.0, lambda_first = 0.0, last = 0.0,
           lambda_last = 0.0, first_unit_load = 0.0, first_x = 0.0, first_y = 0.0;
  };
  enum Status { GO_ON, LAST, STOP, FAILED };

  void parse(int, char **);
  Measure measure_of(const BrittleStaticLattice *lattice);
  // rank 0: solve, find the next ruptures, break them in the lattice, write
  // the series line; packed: the ruptures (FixBrittleBreak::Rupture fields)
  Status next_event(BrittleStaticLattice &lattice, const Measure &m, FILE *series, Tally &t,
                    std::vector<double> &packed, double &lambda, std::string &reason);
  FILE *open_series(const Measure &m);
  // per owned atom, the imposed (x, y, theta) at unit load, NaN where free
  std::vector<double> imposed_here();
  std::unique_ptr<BrittleStaticLattice> gather();
  void set_variable(const std::string &name, double value);
};

}    // namespace LAMMPS_NS

#endif
#endif
