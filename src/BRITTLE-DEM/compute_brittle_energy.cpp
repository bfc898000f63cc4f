/* ----------------------------------------------------------------------
   BRITTLE-DEM: compute brittle/energy (see compute_brittle_energy.h)
------------------------------------------------------------------------- */

#include "compute_brittle_energy.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_timestep.h"
#include "error.h"
#include "fix_brittle_boundary.h"
#include "fix_brittle_break.h"
#include "force.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
constexpr int NTERMS = 7;
}

ComputeBrittleEnergy::ComputeBrittleEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bond(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute brittle/energy takes no arguments");
  scalar_flag = vector_flag = 1;
  size_vector = NTERMS;
  extscalar = extvector = 1;
  peflag = 1;    // the bond energy must be tallied on the steps this is used
  timeflag = 1;
  vector = new double[NTERMS];
}

ComputeBrittleEnergy::~ComputeBrittleEnergy()
{
  delete[] vector;
}

void ComputeBrittleEnergy::init()
{
  bond = BondBrittle::of(lmp);
  if (!bond) error->all(FLERR, "Compute brittle/energy requires bond_style brittle");
  bond->request_energy_accounting();
}

void ComputeBrittleEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (update->eflag_global != invoked_vector)
    error->all(FLERR, "Compute brittle/energy: energy was not tallied on needed timestep");

  // a fix that asks at the end of a step, before fix BRITTLE/DISSIPATION booked it
  if (update->whichflag == 1 && !update->setupflag) bond->book_dissipation();

  double **v = atom->v, **omega = atom->omega;
  const double *rmass = atom->rmass, *radius = atom->radius;
  double **f = atom->f, **torque = atom->torque;
  double mine[4] = {bond->energy, 0.0, 0.0, 0.0}, all[4];
  for (int i = 0; i < atom->nlocal; i++) {
    const double inertia = BrittleDEM::disc_inertia(rmass[i], radius[i]);
    mine[1] += 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    mine[2] += 0.5 * inertia * omega[i][2] * omega[i][2];
    mine[3] += BrittleDEM::force_square(f[i], torque ? torque[i] : nullptr, rmass[i], radius[i]);
  }
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);

  double released = 0.0, work = 0.0;
  for (int f = 0; f < modify->nfix; f++) {
    if (auto *b = dynamic_cast<FixBrittleBreak *>(modify->fix[f])) released += b->released_energy();
    if (auto *w = dynamic_cast<FixBrittleBoundary *>(modify->fix[f])) work += w->work();
  }
  vector[0] = all[0];
  vector[1] = all[1];
  vector[2] = all[2];
  vector[3] = bond->dissipated_energy();
  vector[4] = released;
  vector[5] = work;
  vector[6] = -0.125 * update->dt * update->dt * all[3];
}

double ComputeBrittleEnergy::compute_scalar()
{
  compute_vector();
  invoked_scalar = update->ntimestep;
  scalar = vector[0] + vector[1] + vector[2] + vector[3] + vector[4] - vector[5] + vector[6];
  return scalar;
}
