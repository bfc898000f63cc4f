/* ----------------------------------------------------------------------
   BRITTLE-DEM: rotation angles of the disks (see fix_brittle_rotation.h)
------------------------------------------------------------------------- */

#include "fix_brittle_rotation.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_contact_law.h"
#include "brittle_id_lookup.h"
#include "comm.h"
#include "brittle_host.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

FixBrittleRotation::FixBrittleRotation(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), bond(nullptr), width(0), seen_tag(nullptr), seen_partners(nullptr)
{
  if (narg != 3) BrittleHost::all(error, FLERR, "Illegal fix {} command: it takes no arguments", style);
  if (!atom->omega_flag) BrittleHost::all(error, FLERR, "Fix {} requires atom attribute omega", style);
  comm_forward = 1;
  create_attribute = 1;
  allocate_ids(atom->nmax);
  atom->add_callback(BrittleHost::GROW);
}

FixBrittleRotation::~FixBrittleRotation()
{
  atom->delete_callback(id, BrittleHost::GROW);
  memory->destroy(seen_tag);
  memory->destroy(seen_partners);
}

// the remembered IDs, unknown (0) until record_ids()
void FixBrittleRotation::allocate_ids(int nmax)
{
  memory->destroy(seen_tag);
  memory->destroy(seen_partners);
  width = std::max(atom->bond_per_atom, 1);
  memory->create(seen_tag, nmax, "brittle/rotation:seen_tag");
  memory->create(seen_partners, nmax, width, "brittle/rotation:seen_partners");
  for (int i = 0; i < nmax; i++) seen_tag[i] = 0;
  BrittleHost::set_maxexchange(this, 1 + width);
}

/* ----------------------------------------------------------------------
   reset_atom_ids rewrites atom IDs and every bond_atom entry in place,
   after an init (at which record_ids ran) and an exchange (which carried
   the records along). An atom whose ID differs from its record therefore
   shows a renumbering, and its m-th bond partner's new ID is bond_atom[m]
   where the record holds the old one. A slot whose partner is no longer
   bonded (a broken bond dropped from the topology) learns the partner's
   new ID from the rank that owns it; a partner that was deleted leaves
   GONE_PARTNER, which no atom ID matches.
------------------------------------------------------------------------- */

bigint FixBrittleRotation::rekey_state()
{
  const tagint *tag = atom->tag;
  bigint changed = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) changed += seen_tag[i] != 0 && seen_tag[i] != tag[i];
  MPI_Allreduce(&changed, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0 || !state.bind(lmp)) return all;
  std::vector<Rename> renames, unbonded;
  for (int i = 0; i < atom->nlocal; i++) {
    if (seen_tag[i] == 0) continue;
    const int n = std::min(atom->num_bond[i], width);
    for (int s = 0; s < state.nslots; s++) {
      const tagint old = state.partner(i, s);
      if (old <= 0) continue;
      tagint to = 0;
      for (int m = 0; m < n && !to; m++)
        if (seen_partners[i][m] == old) to = atom->bond_atom[i][m];
      (to ? renames : unbonded).push_back({i, s, to});
    }
  }
  std::vector<tagint> asked;
  for (const Rename &r : unbonded) asked.push_back(state.partner(r.i, r.s));
  const std::vector<tagint> now_id = lookup_owned_atoms(lmp, asked, seen_tag, atom->tag);
  for (size_t q = 0; q < unbonded.size(); q++) unbonded[q].to = now_id[q];
  renames.insert(renames.end(), unbonded.begin(), unbonded.end());
  // every slot's new partner first (above), then all at once: a new ID may
  // be another slot's old one. a0 is the direction from the bond's smaller
  // ID: turn it by pi where the new IDs order the two ends the other way
  for (const Rename &r : renames) {
    const tagint was = seen_tag[r.i], now = tag[r.i], old = state.partner(r.i, r.s);
    if (r.to > 0 && (was < old) != (now < r.to))
      state.set_a0(r.i, r.s, state.a0(r.i, r.s) + BrittleDEM::PI);
    state.set_partner(r.i, r.s, r.to > 0 ? r.to : BrittleState::GONE_PARTNER);
  }
  if (comm->me == 0)
    utils::logmesg(lmp, "Bond brittle: atom IDs were reset ({} atoms renumbered): the lattice "
                        "state follows them\n", all);
  return all;
}

void FixBrittleRotation::record_ids()
{
  if (atom->bond_per_atom > width) allocate_ids(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) {
    seen_tag[i] = atom->tag[i];
    for (int m = 0; m < width; m++)
      seen_partners[i][m] = m < atom->num_bond[i] ? atom->bond_atom[i][m] : 0;
  }
}

void FixBrittleRotation::grow_arrays(int nmax)
{
  memory->grow(seen_tag, nmax, "brittle/rotation:seen_tag");
  memory->grow(seen_partners, nmax, width, "brittle/rotation:seen_partners");
}

void FixBrittleRotation::copy_arrays(int i, int j, int)
{
  seen_tag[j] = seen_tag[i];
  for (int m = 0; m < width; m++) seen_partners[j][m] = seen_partners[i][m];
}

void FixBrittleRotation::set_arrays(int i)
{
  seen_tag[i] = 0;
}

int FixBrittleRotation::pack_exchange(int i, double *buf)
{
  buf[0] = ubuf(seen_tag[i]).d;
  for (int m = 0; m < width; m++) buf[1 + m] = ubuf(seen_partners[i][m]).d;
  return 1 + width;
}

int FixBrittleRotation::unpack_exchange(int nlocal, double *buf)
{
  seen_tag[nlocal] = (tagint) ubuf(buf[0]).i;
  for (int m = 0; m < width; m++) seen_partners[nlocal][m] = (tagint) ubuf(buf[1 + m]).i;
  return 1 + width;
}

double FixBrittleRotation::memory_usage()
{
  return (double) atom->nmax * (1 + width) * sizeof(tagint);
}

int FixBrittleRotation::setmask()
{
  return POST_INTEGRATE | PRE_FORCE | MIN_PRE_FORCE | PRE_NEIGHBOR | MIN_PRE_NEIGHBOR;
}

void FixBrittleRotation::init()
{
  if (!state.bind(lmp)) BrittleHost::all(error, FLERR, "Fix {} needs the per-atom state of bond brittle", style);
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
  integrators.warn(lmp);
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
  BrittleHost::one(error, FLERR, 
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
