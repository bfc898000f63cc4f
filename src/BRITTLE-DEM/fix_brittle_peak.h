/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: fix brittle/peak, the running peak of an equal-style
   variable (a load, a stress), sampled every N steps from the setup of
   each run. Global vector: the last value, the peak, their ratio (the
   load as a fraction of its peak, for fix halt) and the step of the peak.
   The peak is kept in restart files. It replaces the max() of a fix
   vector, which LAMMPS 29Sep2021 evaluates badly inside fix halt on more
   than one rank (see doc/fix_brittle_peak.rst).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(brittle/peak,FixBrittlePeak);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_PEAK_H
#define LMP_FIX_BRITTLE_PEAK_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixBrittlePeak : public Fix {
 public:
  FixBrittlePeak(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  std::string name;      // the variable, without v_
  int ivariable;
  double last, peak;
  bigint peak_step;
  int sampled;           // 1 once a value was taken

  void sample();
  bigint next_sample() const;    // the next step that is a multiple of N
};

}    // namespace LAMMPS_NS

#endif
#endif
