/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: warnings for runs that would go ahead silently wrong. The
   disks of bond brittle are discs that turn: their integrator must advance
   omega with a disc's inertia (fix nve/sphere disc), and a 2D run needs
   fix enforce2d. Checked at each run's setup, each warning once per fix.
------------------------------------------------------------------------- */

#ifndef BRITTLE_INTEGRATOR_CHECK_H
#define BRITTLE_INTEGRATOR_CHECK_H

#include <set>
#include <string>

namespace LAMMPS_NS {
class LAMMPS;

class BrittleIntegratorCheck {
 public:
  void warn(LAMMPS *lmp);

 private:
  std::set<std::string> told;    // fix IDs (or "enforce2d") already warned about
};
}    // namespace LAMMPS_NS

#endif
