/* ----------------------------------------------------------------------
   BRITTLE-DEM: rotation angles of the disks (see fix_brittle_rotation.h)
------------------------------------------------------------------------- */

#include "fix_brittle_rotation.h"

#include "atom.h"
#include "bond_brittle.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

FixBrittleRotation::FixBrittleRotation(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), bond(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal fix {} command: it takes no arguments", style);
  if (!atom->omega_flag) error->all(FLERR, "Fix {} requires atom attribute omega", style);
  comm_forward = 1;
}

int FixBrittleRotation::setmask()
{
  return POST_INTEGRATE | PRE_FORCE | MIN_PRE_FORCE | PRE_NEIGHBOR | MIN_PRE_NEIGHBOR;
}

void FixBrittleRotation::init()
{
  if (!state.bind(lmp)) error->all(FLERR, "Fix {} needs the per-atom state of bond brittle", style);
  bond = BondBrittle::of(lmp);
}

void FixBrittleRotation::setup_pre_neighbor()
{
  pre_neighbor();
}

void FixBrittleRotation::min_pre_neighbor()
{
  pre_neighbor();
}

void FixBrittleRotation::pre_neighbor()
{
  if (bond) bond->drop_open_cracks();
}

void FixBrittleRotation::setup(int)
{
  if (bond) bond->report_timestep();
}

// the integrators have drifted x with the half-step velocity: drift theta
// with the half-step spin, so theta stays the time integral of omega_z.
// The same pass checks that the step left every number finite (the forces
// are those of the last step): a cheap check that names the atoms at once
// instead of a NaN spreading through the lattice.
void FixBrittleRotation::post_integrate()
{
  state.bind(lmp);
  const double dt = update->dt;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  constexpr int MAX_NAMED = 5;
  tagint bad[MAX_NAMED];
  int nbad = 0;
  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) state.set_theta(i, state.theta(i) + dt * omega[i][2]);
    const double sum = x[i][0] + x[i][1] + v[i][0] + v[i][1] + f[i][0] + f[i][1] + omega[i][2] +
        torque[i][2] + state.theta(i);
    // a runaway: moving its radius or turning a radian in one step, which
    // no contact can resolve; the sign of an instability before overflow
    const double step2 = dt * dt * (v[i][0] * v[i][0] + v[i][1] * v[i][1]);
    const bool runaway = (radius[i] > 0.0 && step2 > radius[i] * radius[i]) ||
        std::fabs(dt * omega[i][2]) > 1.0;
    if (!std::isfinite(sum) || runaway) {
      if (nbad < MAX_NAMED) bad[nbad] = atom->tag[i];
      nbad++;
    }
  }
  if (nbad) stop_if_not_finite(nbad, bad);
}

void FixBrittleRotation::stop_if_not_finite(int nbad, const tagint *bad)
{
  std::string ids;
  for (int k = 0; k < std::min(nbad, 5); k++) ids += " " + std::to_string(bad[k]);
  if (nbad > 5) ids += " ...";
  error->one(FLERR,
             "Bond brittle: unstable run at step {}: non-finite position, velocity, force or "
             "torque, or a disk moving its radius or turning 1 rad in one step, on {} atom(s), "
             "IDs{}: the time step is probably too large for the bond stiffness (see the "
             "critical time step printed at setup, or use brittle/timestep)",
             update->ntimestep, nbad, ids);
}

void FixBrittleRotation::setup_pre_force(int)
{
  send_theta_to_ghosts();
}

void FixBrittleRotation::pre_force(int)
{
  send_theta_to_ghosts();
}

void FixBrittleRotation::min_pre_force(int)
{
  send_theta_to_ghosts();
}

void FixBrittleRotation::send_theta_to_ghosts()
{
  state.bind(lmp);
  comm->forward_comm_fix(this);
}

int FixBrittleRotation::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = state.theta(list[k]);
  return n;
}

void FixBrittleRotation::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) state.set_theta(first + k, buf[k]);
}
