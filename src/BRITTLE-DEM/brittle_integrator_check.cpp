/* ----------------------------------------------------------------------
   BRITTLE-DEM: integrator warnings (see brittle_integrator_check.h)
------------------------------------------------------------------------- */

#include "brittle_integrator_check.h"

#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_nve_sphere.h"
#include "group.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"
#include "brittle_host.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;


void BrittleIntegratorCheck::warn(LAMMPS *lmp)
{
  // (a run of no steps moves nothing: run 0 only sets up)
  if (lmp->update->whichflag != 1 || lmp->update->nsteps == 0 || lmp->comm->me != 0) return;
  Modify *modify = lmp->modify;
  bool plane = false;
  for (int k = 0; k < modify->nfix; k++) {
    Fix *fix = modify->fix[k];
    if (std::strcmp(fix->style, "enforce2d") == 0) plane = true;
    if (!fix->time_integrate || told.count(fix->id)) continue;
    const std::string style = fix->style;
    if (style == "nve/sphere" || style == "nve/sphere/omp") {
      if (std::fabs(BrittleHost::nve_sphere_inertia(lmp, fix) - 0.5) > 1e-12) {
        BrittleHost::warning(lmp->error, FLERR, fmt::format(
            "Bond brittle: fix {} nve/sphere turns the disks as spheres (inertia 2/5 m r^2); "
            "bond brittle's disks are discs: use 'fix {} {} nve/sphere disc'",
            fix->id, fix->id, lmp->group->names[fix->igroup]));
        told.insert(fix->id);
      }
    } else if (style == "nve" || style == "nve/limit" || style == "nve/omp") {
      BrittleHost::warning(lmp->error, FLERR, fmt::format(
          "Bond brittle: fix {} {} moves the disks but does not turn them (omega stays fixed "
          "while the bonds apply torques): use 'fix {} {} nve/sphere disc'",
          fix->id, style, fix->id, lmp->group->names[fix->igroup]));
      told.insert(fix->id);
    }
  }
  if (lmp->domain->dimension == 2 && !plane && !told.count("enforce2d")) {
    BrittleHost::warning(lmp->error, FLERR, "Bond brittle: no fix enforce2d in this 2D run: out-of-plane forces and "
                       "velocities that other commands introduce would grow; use 'fix ID all "
                       "enforce2d'");
    told.insert("enforce2d");
  }
}
