/* ----------------------------------------------------------------------
   BRITTLE-DEM: fix brittle/boundary (see fix_brittle_boundary.h)
------------------------------------------------------------------------- */

#include "fix_brittle_boundary.h"

#include "fix_brittle_continue.h"
#include "fix_brittle_state.h"

#include "atom.h"
#include "comm.h"
#include "brittle_host.h"
#include "error.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group brittle/boundary vx vy   (each a velocity or NULL)
------------------------------------------------------------------------- */

FixBrittleBoundary::FixBrittleBoundary(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), power(0.0), restored(false), work_done(0.0)
{
  if (narg != 5)
    BrittleHost::all(error, FLERR, "Illegal fix brittle/boundary command: expected "
                      "'fix ID group brittle/boundary vx vy' (a velocity or NULL each)");
  for (int c = 0; c < 2; c++) {
    held[c] = strcmp(arg[3 + c], "NULL") != 0;
    velocity[c] = held[c] ? parse_velocity(arg[3 + c], c, "") : 0.0;
    reaction[c] = 0.0;
  }
  if (!held[0] && !held[1])
    BrittleHost::all(error, FLERR, "Fix brittle/boundary: vx and vy are both NULL, nothing is held");
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  restart_global = 1;
  dynamic_group_allow = 0;
}

// a held component's velocity; command names the fix_modify form in errors
double FixBrittleBoundary::parse_velocity(const char *word, int c, const char *command)
{
  const double v = utils::numeric(FLERR, word, false, lmp);
  if (!std::isfinite(v))
    BrittleHost::all(error, FLERR, "Fix brittle/boundary{}: v{} = {} is not finite", command, c ? 'y' : 'x', word);
  return v;
}

int FixBrittleBoundary::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

// the held components take their velocity before the setup of a run, so
// ghost atoms and the setup's damping forces see it, and no other command
// has to set it
void FixBrittleBoundary::init()
{
  // a data file's account of this fix ID, at the first run after read_data
  // (before the velocities are set, whose kick it does not hold)
  std::array<double, 4> account;
  if (FixBrittleState *store = FixBrittleState::of(lmp))
    if (store->take_boundary(id, account)) restore_account(account);
  set_velocities();
}

// setting a held velocity changes the group's kinetic energy: an impulse of
// the boundary, so its work (zero when the velocities are already the held
// ones, as after a restart, or in a run that goes on)
void FixBrittleBoundary::set_velocities()
{
  double **v = atom->v;
  const int *mask = atom->mask;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  double kick = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      const double m = rmass ? rmass[i] : mass[type[i]];
      for (int c = 0; c < 2; c++)
        if (held[c]) {
          kick += 0.5 * m * (velocity[c] * velocity[c] - v[i][c] * v[i][c]);
          v[i][c] = velocity[c];
        }
    }
  MPI_Allreduce(&kick, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  work_done += all;
}

// a held component that moves the group by more than a disk radius in
// one step is beyond anything the contacts can resolve: the run would stop
// later as "unstable", blaming the time step
void FixBrittleBoundary::setup(int)
{
  double rmin = INFINITY, all;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->radius_flag) rmin = std::min(rmin, atom->radius[i]);
  MPI_Allreduce(&rmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  for (int c = 0; c < 2; c++)
    if (held[c] && std::isfinite(all) && std::fabs(velocity[c]) * update->dt > all)
      BrittleHost::all(error, FLERR, 
                 "Fix {} brittle/boundary: v{} = {} moves the group {:.3g} disk radii per time "
                 "step ({}); at most 1 is possible (|v| dt <= r = {})",
                 id, c ? 'y' : 'x', velocity[c], std::fabs(velocity[c]) * update->dt / all,
                 update->dt, all);
  // continuing a restart (or data) file with its forces (fix brittle/continue):
  // the reaction and power are the checkpointed step's, as in the straight run
  hold(false, !(restored && FixBrittleContinue::continues_restart(lmp)));
  restored = false;
}

void FixBrittleBoundary::min_setup(int)
{
  hold(false);
}

void FixBrittleBoundary::post_force(int)
{
  hold(true);
}

void FixBrittleBoundary::min_post_force(int)
{
  hold(false);
}

// remove the force on the held components; the work is the trapezoid
// rule of the power over the step. book: take the reaction and power from
// these forces
void FixBrittleBoundary::hold(bool count_work, bool book)
{
  double **f = atom->f;
  const int *mask = atom->mask;
  double mine[3] = {0.0, 0.0, 0.0}, all[3];
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int c = 0; c < 2; c++)
        if (held[c]) {
          mine[c] += f[i][c];
          mine[2] -= f[i][c] * velocity[c];
          f[i][c] = 0.0;
        }
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (!book) return;
  reaction[0] = all[0];
  reaction[1] = all[1];
  if (count_work) work_done += 0.5 * update->dt * (power + all[2]);
  power = all[2];
}

// fix_modify ID velocity vx vy: the held components' new velocities, set
// at the next run's init (their kick counted there); a held component stays
// held and a free one free, so the reaction keeps its meaning. The power of
// the last force computation is the reaction's at the new velocity, so the
// trapezoid rule of the next step counts only the motion that step makes.
int FixBrittleBoundary::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "velocity") != 0) return 0;
  if (narg < 3)
    BrittleHost::all(error, FLERR, "Fix_modify {} velocity: expected 'velocity vx vy' (a velocity or NULL each)", id);
  double v[2];
  for (int c = 0; c < 2; c++) {
    const bool is_null = strcmp(arg[1 + c], "NULL") == 0;
    if (is_null == (bool) held[c])
      BrittleHost::all(error, FLERR,
                       "Fix_modify {} velocity: v{} = {}, but fix {} {} v{} (a held component stays held, a free one free)",
                       id, c ? 'y' : 'x', arg[1 + c], id, held[c] ? "holds" : "leaves free", c ? 'y' : 'x');
    v[c] = is_null ? 0.0 : parse_velocity(arg[1 + c], c, " fix_modify velocity");
  }
  power = 0.0;
  for (int c = 0; c < 2; c++) {
    velocity[c] = v[c];
    if (held[c]) power -= reaction[c] * velocity[c];
  }
  return 3;
}

double FixBrittleBoundary::compute_vector(int n)
{
  return n < 2 ? reaction[n] : work_done;
}

// (called on every rank; only rank 0 holds the file)
void FixBrittleBoundary::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[5] = {RESTART_FORMAT, work_done, power, reaction[0], reaction[1]};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 5, fp);
}

void FixBrittleBoundary::restore_account(const std::array<double, 4> &a)
{
  work_done = a[0];
  power = a[1];
  reaction[0] = a[2];
  reaction[1] = a[3];
  restored = true;
}

// the first format held work and power only; the second starts with a
// marker no work takes
void FixBrittleBoundary::restart(char *buf)
{
  double list[5];
  std::memcpy(list, buf, 2 * sizeof(double));
  if (list[0] != RESTART_FORMAT) {
    work_done = list[0];
    power = list[1];
    return;
  }
  std::memcpy(list, buf, sizeof(list));
  work_done = list[1];
  power = list[2];
  reaction[0] = list[3];
  reaction[1] = list[4];
  restored = true;
}
