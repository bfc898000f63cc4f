/* ----------------------------------------------------------------------
   BRITTLE-DEM: the dampers' work at the full steps (see
   fix_brittle_dissipation.h)
------------------------------------------------------------------------- */

#include "fix_brittle_dissipation.h"

#include "bond_brittle.h"
#include "brittle_host.h"
#include "error.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixBrittleDissipation::FixBrittleDissipation(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg)
{
  if (narg != 3) BrittleHost::all(error, FLERR, "Illegal fix {} command: it takes no arguments", style);
}

int FixBrittleDissipation::setmask()
{
  return END_OF_STEP;
}

// the power at the run's first step, from the forces its setup left
void FixBrittleDissipation::setup(int)
{
  if (BondBrittle *bond = BondBrittle::of(lmp)) bond->start_dissipation();
}

void FixBrittleDissipation::end_of_step()
{
  if (BondBrittle *bond = BondBrittle::of(lmp)) bond->book_dissipation();
}
