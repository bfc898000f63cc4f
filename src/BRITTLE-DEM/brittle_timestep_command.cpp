/* ----------------------------------------------------------------------
   BRITTLE-DEM: brittle/timestep F (see brittle_timestep_command.h)
------------------------------------------------------------------------- */

#include "brittle_timestep_command.h"

#include "bond_brittle.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "force.h"
#include "input.h"

#include <cmath>

using namespace LAMMPS_NS;

void BrittleTimestep::command(int narg, char **arg)
{
  if (narg != 1) BrittleHost::all(error, FLERR, "Illegal brittle/timestep command: expected 'brittle/timestep F'");
  const double fraction = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(fraction > 0.0) || !std::isfinite(fraction))
    BrittleHost::all(error, FLERR, "Brittle/timestep: F = {} must be finite and > 0 (a fraction of the critical step)",
               arg[0]);
  if (!domain->box_exist) BrittleHost::all(error, FLERR, "Brittle/timestep: no atoms yet, create them first");
  auto *bond = BondBrittle::of(lmp);
  if (!bond) BrittleHost::all(error, FLERR, "Brittle/timestep requires bond_style brittle");
  const BondBrittle::TimestepEstimate t = bond->critical_timestep();
  if (!std::isfinite(t.dt))
    BrittleHost::all(error, FLERR, "Brittle/timestep: the bonds have no stiffness, no critical time step");
  const double dt = fraction * t.dt;
  if (comm->me == 0)
    utils::logmesg(lmp, "Brittle/timestep: {} x critical time step {:.6g} (disk {}) = {:.6g}\n",
                   fraction, t.dt, t.atom, dt);
  BrittleHost::command(input, fmt::format("timestep {:.17g}", dt));
}
