/* ----------------------------------------------------------------------
   BRITTLE-DEM: forces in restart files (see fix_brittle_continue.h)
------------------------------------------------------------------------- */

#include "fix_brittle_continue.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixBrittleContinue::FixBrittleContinue(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), saved(nullptr), pending(false), applied(false), rearmed(false),
    from_data(false), restored_digest_known(false), saved_step(-1), data_digest(0),
    restored_digest(0), run_end_step(-1), run_end_digest(0)
{
  if (narg != 3) BrittleHost::all(error, FLERR, "Illegal fix {} command: it takes no arguments", style);
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  BrittleHost::set_maxexchange(this, NVALUES);
  grow_arrays(atom->nmax);
  atom->add_callback(BrittleHost::GROW);
  atom->add_callback(BrittleHost::RESTART);
}

FixBrittleContinue::~FixBrittleContinue()
{
  atom->delete_callback(id, BrittleHost::GROW);
  atom->delete_callback(id, BrittleHost::RESTART);
  memory->destroy(saved);
}

int FixBrittleContinue::setmask()
{
  return 0;
}

bool FixBrittleContinue::continues_restart(LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(FIX_ID);
  if (ifix < 0) return false;
  auto *fix = dynamic_cast<FixBrittleContinue *>(lmp->modify->fix[ifix]);
  if (!fix || !fix->pending || lmp->update->whichflag != 1) return false;
  // a data file keeps no step (reset_timestep may set any): the state decides
  if (fix->from_data) return fix->digest() == fix->data_digest;
  if (fix->saved_step != lmp->update->ntimestep) return false;
  // the state the file's forces belong to (files of the first format: trusted)
  if (fix->restored_digest_known && !fix->rearmed && fix->digest() != fix->restored_digest)
    return false;
  // after a run of no steps (run 0) the forces stay the restart file's, if
  // no command has moved anything since
  return !fix->rearmed || fix->digest() == fix->run_end_digest;
}

// last in the setup: the integrators' first half kick uses the forces and
// torques that the straight run used
void FixBrittleContinue::setup(int)
{
  applied = continues_restart(lmp);
  pending = rearmed = false;
  if (!applied) {
    from_data = false;
    return;
  }
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int c = 0; c < 3; c++) f[i][c] = saved[i][c];
    if (torque)
      for (int c = 0; c < 3; c++) torque[i][c] = saved[i][3 + c];
  }
  if (comm->me == 0 && from_data)
    utils::logmesg(lmp, "Bond brittle: the run continues the data file with its forces\n");
  else if (comm->me == 0)
    utils::logmesg(lmp, "Bond brittle: the run continues the restart file's step {} with its "
                        "forces\n", saved_step);
}

// the forces in atom->f after a run belong to its last step; write_restart
// between runs may keep them only if no command has moved anything since.
// A run of no steps that put the restart file's forces back keeps them for
// the next run.
void FixBrittleContinue::post_run()
{
  run_end_step = update->ntimestep;
  run_end_digest = digest();
  // the forces of the last step, per atom: atom->f does not move with the
  // atoms when write_restart or write_data exchange them
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int c = 0; c < 3; c++) saved[i][c] = f[i][c];
    for (int c = 0; c < 3; c++) saved[i][3 + c] = torque ? torque[i][c] : 0.0;
  }
  // (saved_step: for a data file's forces the step at which they were armed)
  if (applied && update->ntimestep == saved_step) pending = rearmed = true;
  applied = false;
}

bool FixBrittleContinue::forces_current() const
{
  if (run_end_step == update->ntimestep && digest() == run_end_digest) return true;
  // a restart or data file's, before any run (write_data or write_restart
  // after read_restart or read_data)
  if (!pending) return false;
  if (from_data) return digest() == data_digest;
  return restored_digest_known && saved_step == update->ntimestep && digest() == restored_digest;
}

void FixBrittleContinue::set_forces(int i, const double *six)
{
  for (int c = 0; c < NVALUES; c++) saved[i][c] = six[c];
}

void FixBrittleContinue::arm_from_data(uint64_t state_digest)
{
  pending = from_data = true;
  rearmed = false;
  data_digest = state_digest;
  saved_step = update->ntimestep;
}

// a digest of what the forces depend on, independent of the atoms' order
// and of their distribution over ranks; positions as domain->pbc() leaves
// them (orthogonal boxes), since write_restart and write_data wrap them
uint64_t FixBrittleContinue::digest() const
{
  uint64_t mine = 0, all = 0;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int i = 0; i < atom->nlocal; i++) {
    uint64_t h = 1469598103934665603ULL ^ (uint64_t) atom->tag[i];
    auto mix = [&h](const double *p, int n) {
      for (int k = 0; k < n; k++) {
        uint64_t bits;
        std::memcpy(&bits, &p[k], sizeof(bits));
        h = (h ^ bits) * 1099511628211ULL;
      }
    };
    double xi[3] = {x[i][0], x[i][1], x[i][2]};
    for (int d = 0; d < 3 && !domain->triclinic; d++) {
      if (!periodic[d]) continue;
      if (xi[d] < domain->boxlo[d]) xi[d] += domain->prd[d];
      if (xi[d] >= domain->boxhi[d]) xi[d] = std::max(xi[d] - domain->prd[d], domain->boxlo[d]);
    }
    mix(xi, 3);
    mix(v[i], 3);
    if (omega) mix(omega[i], 3);
    mine += h;
  }
  MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_SUM, world);
  return all;
}

// (on every rank; only rank 0 holds the file) whether the forces saved
// per atom are those of this step, and the digest of the state they belong
// to. The second format starts with a marker: the first held the flag (0
// or 1) and the step only
void FixBrittleContinue::write_restart(FILE *fp)
{
  // during a run (restart N) the forces are the step's
  const bool valid = update->whichflag != 0 || forces_current();
  const uint64_t state = digest();
  if (comm->me != 0) return;
  double list[4] = {RESTART_FORMAT, valid ? 1.0 : 0.0, (double) update->ntimestep, 0.0};
  std::memcpy(&list[3], &state, sizeof(state));
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 4, fp);
}

// (on every rank, when the fix is created after read_restart)
void FixBrittleContinue::restart(char *buf)
{
  double first;
  std::memcpy(&first, buf, sizeof(first));
  if (first != RESTART_FORMAT) {    // the first format: no digest
    double list[2];
    std::memcpy(list, buf, sizeof(list));
    pending = list[0] != 0.0;
    saved_step = (bigint) list[1];
    restored_digest_known = false;
    return;
  }
  double list[4];
  std::memcpy(list, buf, sizeof(list));
  pending = list[1] != 0.0;
  saved_step = (bigint) list[2];
  std::memcpy(&restored_digest, &list[3], sizeof(restored_digest));
  restored_digest_known = true;
}

int FixBrittleContinue::pack_restart(int i, double *buf)
{
  buf[0] = NVALUES + 1;
  if (update->whichflag != 0) {    // during a run (restart N): this step's
    for (int c = 0; c < 3; c++) buf[1 + c] = atom->f[i][c];
    for (int c = 0; c < 3; c++) buf[4 + c] = atom->torque ? atom->torque[i][c] : 0.0;
  } else {    // between runs: those of the last run's end, which moved with the atom
    for (int c = 0; c < NVALUES; c++) buf[1 + c] = saved[i][c];
  }
  return NVALUES + 1;
}

void FixBrittleContinue::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int c = 0; c < NVALUES; c++) saved[nlocal][c] = extra[nlocal][m++];
}

void FixBrittleContinue::grow_arrays(int nmax)
{
  memory->grow(saved, nmax, NVALUES, "brittle/continue:saved");
}

void FixBrittleContinue::copy_arrays(int i, int j, int)
{
  for (int c = 0; c < NVALUES; c++) saved[j][c] = saved[i][c];
}

void FixBrittleContinue::set_arrays(int i)
{
  for (int c = 0; c < NVALUES; c++) saved[i][c] = 0.0;
}

int FixBrittleContinue::pack_exchange(int i, double *buf)
{
  for (int c = 0; c < NVALUES; c++) buf[c] = saved[i][c];
  return NVALUES;
}

int FixBrittleContinue::unpack_exchange(int nlocal, double *buf)
{
  for (int c = 0; c < NVALUES; c++) saved[nlocal][c] = buf[c];
  return NVALUES;
}

double FixBrittleContinue::memory_usage()
{
  return (double) atom->nmax * NVALUES * sizeof(double);
}
