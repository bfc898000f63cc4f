/* ----------------------------------------------------------------------
   BRITTLE-DEM: bond style brittle (see bond_brittle.h)
------------------------------------------------------------------------- */

#include "bond_brittle.h"

#include "atom.h"
#include "brittle_contact_law.h"
#include "brittle_id_lookup.h"
#include "brittle_timestep.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "fix_brittle_continue.h"
#include "fix_brittle_dissipation.h"
#include "fix_brittle_state.h"
#include "fix_brittle_rotation.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace BrittleDEM;

BondBrittle::BondBrittle(LAMMPS *lmp) :
    Bond(lmp), youngs(nullptr), poisson(nullptr), thickness(nullptr), damping(nullptr),
    nslots(BrittleState::DEFAULT_SLOTS), any_damping(0), max_length(0.0), guard(0.5), overstep_error(1), restart_format(RESTART_FORMAT), accounting(0), dissipated(0.0), damper_power(0.0), booked_step(-1), sampling(0),
    sample_stride(0), sample_view_next(0), sample_steps{-1, -1}, tracking(0), change_weight(1.0), change_reference_build(-1), change_step(-1),
    slot_cache_build(-1), damper_memo{-1, 0.0, 0.0, 0.0, 0.0}
{
  writedata = 1;
  BrittleHost::no_reinit(this);
}

BondBrittle::~BondBrittle()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(youngs);
    memory->destroy(poisson);
    memory->destroy(thickness);
    memory->destroy(damping);
  }
}

BondBrittle *BondBrittle::of(LAMMPS *lmp)
{
  return lmp->force->bond ? dynamic_cast<BondBrittle *>(lmp->force->bond_match("brittle")) : nullptr;
}

/* ---------------------------------------------------------------------- */

// the bond's state and kinematics from its disks' (response(), inlined here)
inline BondBrittle::BondResponse BondBrittle::respond(int type, const DiskNow &di, const DiskNow &dj,
                                                      int owner, int s) const
{
  BondResponse b;
  b.l0 = state.l0(owner, s);
  b.k = contact_kinematics(dj.x - di.x, dj.y - di.y, b.l0, state.a0(owner, s), di.theta, dj.theta);
  b.c = bond_stiffness(type, b.l0);
  const int flags = state.flags(owner, s);
  b.broken = flags & BrittleState::BROKEN;
  b.face = b.broken && (flags & BrittleState::FACE);
  if (b.face) {
    b.f = face_kinematics(dj.x - di.x, dj.y - di.y, b.l0, state.a0(owner, s),
                          BrittleState::face_psi(flags), di.theta, dj.theta);
    b.open = b.f.g >= 0.0 || (flags & BrittleState::NO_CONTACT);
  } else {
    b.open = b.broken && (b.k.dn >= 0.0 || (flags & BrittleState::NO_CONTACT));
  }
  return b;
}

// the loads of one bond on its owned ends, and their energy and virial (apply_loads())
inline void BondBrittle::load(const ContactLoads &L, int i, int j, int nlocal, double ebond)
{
  // LAMMPS's per-atom arrays are contiguous: index them flat, without the row pointers
  double *f = atom->f[0], *torque = atom->torque[0];
  double **x = atom->x;
  if (i < nlocal) {
    f[3 * i] += L.fx;
    f[3 * i + 1] += L.fy;
    torque[3 * i + 2] += L.torque;
  }
  if (j < nlocal) {
    f[3 * j] -= L.fx;
    f[3 * j + 1] -= L.fy;
    torque[3 * j + 2] += L.torque;
  }
  if (evflag) tally(i, j, nlocal, ebond, L.fx, L.fy, x[i][0] - x[j][0], x[i][1] - x[j][1]);
}

void BondBrittle::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  state.bind(lmp);

  const double *rmass = atom->rmass;
  const tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  // the dampers' loads per owned disk, for their power at the full step
  // (fix BRITTLE/DISSIPATION); the setup's too: the run's first half kick uses them
  const bool count_dissipation = accounting && any_damping && update->whichflag == 1;
  if (count_dissipation) {
    if (damper_loads.size() < 3 * (size_t) nlocal) damper_loads.resize(3 * (size_t) atom->nmax);
    std::fill(damper_loads.begin(), damper_loads.begin() + 3 * (size_t) nlocal, 0.0);
  }
  const bool sample_now = sampling && sample_this_step();
  if (sample_now) {
    if (tracking) swap_sample_buffers();    // the last samples become the previous ones
    sample_steps[0] = update->ntimestep;
    sample_stride = std::max(atom->bond_per_atom, 1);
    if (sample_entries.size() < (size_t) nlocal * sample_stride)
      sample_entries.resize((size_t) atom->nmax * sample_stride);
    if (sample_count.size() < (size_t) nlocal) sample_count.resize(atom->nmax);
    std::fill(sample_count.begin(), sample_count.begin() + nlocal, 0);
    if (bond_samples.size() < (size_t) nbondlist) bond_samples.resize((size_t) nbondlist + nbondlist / 8);
  }
  // the bond list changes only when the neighbor lists are built
  if (slot_cache_build != neighbor->ncalls || slot_cache.size() < (size_t) nbondlist) {
    slot_cache.assign((size_t) nbondlist + nbondlist / 8, -1);
    slot_cache_build = neighbor->ncalls;
  }

  gather_disks();

  // skip: how far each bond has moved since the reference (the last check)
  const bool measure = sample_now && tracking && change_reference_build == neighbor->ncalls &&
      change_reference.size() >= 3 * (size_t) nbondlist;
  BondChange change;

  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    // one orientation for both copies of a bond: from the smaller tag
    int i = bondlist[n][0], j = bondlist[n][1];
    int s = slot_cache[n];
    if (s < 0 || state.partner(i, s) != tag[j]) s = slot_cache[n] = state_slot(i, j);
    if (tag[i] > tag[j]) std::swap(i, j);
    const int owner = bondlist[n][0];

    const DiskNow &di = gathered(i, nlocal), &dj = gathered(j, nlocal);
    const BondResponse b = respond(type, di, dj, owner, s);
    if (sample_now) keep_sample(n, i, j, nlocal, type, b);
    if (measure) {
      const double *r = &change_reference[3 * (size_t) n];
      if (!b.broken) change.d = std::max(change.d, std::fabs(b.k.dn - r[0]) + change_weight * std::fabs(b.k.dt - r[1]));
      double turn = b.k.angle - r[2];
      if (turn > BrittleDEM::PI) turn -= 2.0 * BrittleDEM::PI;
      else if (turn < -BrittleDEM::PI) turn += 2.0 * BrittleDEM::PI;
      change.angle = std::max(change.angle, std::fabs(turn));
    }
    if (b.open) continue;    // an open crack carries no load
    if (b.face) {
      apply_face_contact(b, type, i, j, nlocal, count_dissipation);
      continue;
    }
    const ContactKinematics &k = b.k;
    const ContactStiffness &c = b.c;
    const double l0 = b.l0;
    const bool broken = b.broken;

    double N = c.kn * k.dn;
    double T = broken ? 0.0 : c.kt * k.dt;
    double ebond = broken || !evflag ? 0.0 : contact_energy(k, c.kn, c.kt);

    ContactRates r{0.0, 0.0};
    if (damping[type] > 0.0) {
      r = contact_rates(k, l0, dj.vx - di.vx, dj.vy - di.vy, di.w, dj.w);
      // 2 Z sqrt(m* k) in each direction: sqrt(kt) = sqrt(kn) sqrt(kt/kn);
      // the same masses and kn give the same damper (a lattice of equal disks)
      DamperMemo &m = damper_memo;
      if (type != m.type || rmass[i] != m.mi || rmass[j] != m.mj || c.kn != m.kn)
        m = {type, rmass[i], rmass[j], c.kn, normal_damper(type, rmass[i], rmass[j], c.kn)};
      const double cn = m.cn;
      N += cn * r.dn_dot;
      if (!broken) T += cn * tangential_ratio[type] * r.dt_dot;
    }
    if (broken) {
      N = std::min(N, 0.0);    // a closed crack pushes, never pulls
      ebond = 0.5 * c.kn * k.dn * k.dn;
    }
    // the non-elastic part of the forces: the dampers' loads
    // (a closed crack that the clamp lets go loses its contact energy here)
    if (count_dissipation && damping[type] > 0.0)
      add_damper_loads(contact_loads(k, l0, N - c.kn * k.dn, broken ? 0.0 : T - c.kt * k.dt), i, j,
                       nlocal);

    load(contact_loads(k, l0, N, T), i, j, nlocal, ebond);
  }
  if (measure) {
    change_now = change;
    change_step = update->ntimestep;
  }
}

void BondBrittle::add_damper_loads(const ContactLoads &L, int i, int j, int nlocal)
{
  if (i < nlocal) {
    damper_loads[3 * i] += L.fx;
    damper_loads[3 * i + 1] += L.fy;
    damper_loads[3 * i + 2] += L.torque;
  }
  if (j < nlocal) {
    damper_loads[3 * j] -= L.fx;
    damper_loads[3 * j + 1] -= L.fy;
    damper_loads[3 * j + 2] += L.torque;
  }
}

/* ----------------------------------------------------------------------
   the dampers' work. Velocity Verlet kicks with the damping loads F_d(n)
   of step n over [t_n - dt/2, t_n + dt/2], taking -dt F_d(n) . v(n) of
   kinetic energy, v(n) the full-step velocity; booked as the trapezoid
   rule of that power, so the account at a full step holds half of the
   last step's kick, as the kinetic energy there does. (Booking F_d(n) .
   v(n-1/2) dt would leave an error of dt/2 times the dampers' power: first
   order in dt.)
------------------------------------------------------------------------- */

double BondBrittle::full_step_damper_power()
{
  double **v = atom->v, **omega = atom->omega;
  const int nlocal = atom->nlocal;
  double mine = 0.0, all = 0.0;
  if (damper_loads.size() >= 3 * (size_t) nlocal)
    for (int i = 0; i < nlocal; i++)
      mine -= damper_loads[3 * i] * v[i][0] + damper_loads[3 * i + 1] * v[i][1] +
          damper_loads[3 * i + 2] * omega[i][2];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// a run that continues the step of the last booking (the run before, or a
// restart file's) keeps that step's power, from the loads the kick used
void BondBrittle::start_dissipation()
{
  if (!accounting || !any_damping || update->whichflag != 1) return;
  if (booked_step == update->ntimestep) return;
  damper_power = full_step_damper_power();
  booked_step = update->ntimestep;
}

void BondBrittle::book_dissipation()
{
  if (!accounting || !any_damping || booked_step == update->ntimestep) return;
  const double p = full_step_damper_power();
  if (booked_step == update->ntimestep - 1) dissipated += 0.5 * update->dt * (damper_power + p);
  else dissipated += update->dt * p;    // no power booked at the step before
  damper_power = p;
  booked_step = update->ntimestep;
}

void BondBrittle::refresh_damper_power()
{
  if (!accounting || !any_damping || booked_step != update->ntimestep) return;
  damper_power = full_step_damper_power();
}


BondBrittle::BondResponse BondBrittle::response(int type, int i, int j, int owner, int s) const
{
  return respond(type, disk_now(i), disk_now(j), owner, s);
}

BondBrittle::DiskNow BondBrittle::disk_now(int q) const
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  return {x[q][0], x[q][1], v[q][0], v[q][1], omega[q][2], state.theta(q)};
}

// one copy per disk of what its bonds read: one cache line a disk instead
// of one in each of five arrays and its state row. Every owned disk now; a
// ghost when a bond first reads it (gathered()), since only those within a
// bond of the sub-domain are read (a wide ghost cutoff, e.g. pairs track's,
// brings many more)
void BondBrittle::gather_disks()
{
  const int nlocal = atom->nlocal;
  if (disks_now.size() < (size_t) atom->nmax) {
    disks_now.resize(atom->nmax);
    ghost_gathered.resize(atom->nmax, 0);
  }
  for (int q = 0; q < nlocal; q++) disks_now[q] = disk_now(q);
  if (++gather_epoch == 0) {    // wrapped: no ghost may look gathered
    std::fill(ghost_gathered.begin(), ghost_gathered.end(), 0u);
    gather_epoch = 1;
  }
}

/* ----------------------------------------------------------------------
   a closed crack face (brittle_face_contact.h): pushes along its normal
   with kn and the normal damper, never pulls, carries no shear
------------------------------------------------------------------------- */

void BondBrittle::apply_face_contact(const BondResponse &b, int type, int i, int j, int nlocal, bool count)
{
  const FaceKinematics &fk = b.f;
  double G = b.c.kn * fk.g;
  double rate = 0.0;
  if (damping[type] > 0.0) {
    double **v = atom->v, **omega = atom->omega;
    const double *rmass = atom->rmass;
    rate = face_gap_rate(fk, v[j][0] - v[i][0], v[j][1] - v[i][1], omega[i][2], omega[j][2]);
    G += normal_damper(type, rmass[i], rmass[j], b.c.kn) * rate;
  }
  G = std::min(G, 0.0);
  apply_loads(face_loads(fk, G), i, j, nlocal, 0.5 * b.c.kn * fk.g * fk.g);
  if (count && damping[type] > 0.0) add_damper_loads(face_loads(fk, G - b.c.kn * fk.g), i, j, nlocal);
}

/* ----------------------------------------------------------------------
   the samples of the criterion (fix brittle/break): each bond once, as its
   first atom sees it; seen_in() turns it round for the second
------------------------------------------------------------------------- */

void BondBrittle::request_samples(int every)
{
  sampling = 1;
  every = std::max(every, 1);
  if (std::find(sample_every.begin(), sample_every.end(), every) == sample_every.end())
    sample_every.push_back(every);
}

void BondBrittle::swap_sample_buffers()
{
  std::swap(previous_samples.stride, sample_stride);
  previous_samples.bonds.swap(bond_samples);
  previous_samples.entries.swap(sample_entries);
  previous_samples.count.swap(sample_count);
  std::swap(sample_steps[0], sample_steps[1]);
}

void BondBrittle::set_change_reference()
{
  change_reference_build = -1;
  if (sample_steps[0] != update->ntimestep) return;    // no samples of this step
  const int nbondlist = neighbor->nbondlist;
  int **bondlist = neighbor->bondlist;
  change_reference.resize(3 * (size_t) nbondlist);
  for (int n = 0; n < nbondlist; n++) {
    if (bondlist[n][2] <= 0) continue;
    const SampledBond &b = bond_samples[n];
    change_reference[3 * (size_t) n] = b.dn;
    change_reference[3 * (size_t) n + 1] = b.dt;
    change_reference[3 * (size_t) n + 2] = b.angle;
  }
  change_reference_build = neighbor->ncalls;
}

bool BondBrittle::changes_now(BondChange &out) const
{
  if (change_step != update->ntimestep || change_reference_build != neighbor->ncalls) return false;
  out = change_now;
  return true;
}

// every force computation but the time steps of a run (setup, run 0,
// minimization, a command's own), and the steps of the intervals asked for
bool BondBrittle::sample_this_step() const
{
  if (update->setupflag || update->whichflag != 1) return true;
  for (const int every : sample_every)
    if (update->ntimestep % every == 0) return true;
  return false;
}

namespace {
// a bond's record from its response (the elastic forces, the same seen
// from either end; a broken bond carries at most its compressive contact force)
template <class Record, class Response>
void fill_record(Record &d, int type, const Response &r, double h)
{
  d.ex = r.k.ex;
  d.ey = r.k.ey;
  d.angle = r.k.angle;
  d.N = r.open ? 0.0
      : r.face ? r.c.kn * r.f.g * (r.f.nx * r.k.ex + r.f.ny * r.k.ey)    // its part along e
               : r.c.kn * r.k.dn;
  d.T = r.broken ? 0.0 : r.c.kt * r.k.dt;
  d.dn = r.k.dn;
  d.dt = r.k.dt;
  d.h = h;
  d.type = type;
  d.broken = r.broken;
}
}    // namespace

BondBrittle::DiskBond BondBrittle::seen_from(int partner, int type, const BondResponse &r,
                                              bool k_first) const
{
  SampledBond b;
  fill_record(b, type, r, bond_thickness(type, r.l0));
  b.first = b.second = partner;
  return seen_in(b, k_first);
}

void BondBrittle::keep_sample(int n, int i, int j, int nlocal, int type, const BondResponse &r)
{
  SampledBond &b = bond_samples[n];
  fill_record(b, type, r, bond_thickness(type, r.l0));
  b.first = i;
  b.second = j;
  const size_t stride = sample_stride;
  if (i < nlocal && sample_count[i] < sample_stride)
    sample_entries[i * stride + sample_count[i]++] = 2 * n;
  if (j < nlocal && sample_count[j] < sample_stride)
    sample_entries[j * stride + sample_count[j]++] = 2 * n + 1;
}

int BondBrittle::sampled_bonds(int k, const DiskBond *&out) const
{
  std::vector<DiskBond> &view = sample_view[sample_view_next];
  sample_view_next = (sample_view_next + 1) % 4;
  if (view.size() < (size_t) sample_stride) view.resize(sample_stride);
  out = view.data();
  return sampled_bonds(k, view.data());
}

int BondBrittle::disk_bonds(int k, DiskBond *out, int maxbonds)
{
  state.bind(lmp);
  const tagint *tag = atom->tag;
  int n = 0;
  for (int m = 0; m < atom->num_bond[k] && n < maxbonds; m++) {
    const int type = atom->bond_type[k][m];
    if (type <= 0) continue;
    const tagint p = atom->bond_atom[k][m];
    const int s = state.find(k, p);
    if (s < 0) continue;    // not computed yet: no reference state
    const int idx = atom->map(p);
    if (idx < 0) BrittleHost::one(error, FLERR, "Bond brittle: bond atom {} of atom {} is missing", p, tag[k]);
    const int b = domain->closest_image(k, idx);
    const bool k_first = tag[k] < tag[b];
    const BondResponse r = k_first ? response(type, k, b, k, s) : response(type, b, k, k, s);
    out[n++] = seen_from(b, type, r, k_first);
  }
  return n;
}

bool BondBrittle::cut_face(int k, int b, double nx, double ny)
{
  state.bind(lmp);
  const tagint *tag = atom->tag;
  const int s = state.find(k, tag[b]);
  if (s < 0) return false;
  // psi against the bond's a0 (from the smaller tag); face_angle() turns
  // the normal to point along the bond, so its sign does not matter
  const double psi =
      face_angle(nx, ny, state.a0(k, s), 0.5 * (state.theta(k) + state.theta(b)));
  const int keep = state.flags(k, s) & (BrittleState::NO_CONTACT | BrittleState::DROPPED);
  state.set_flags(k, s, keep | BrittleState::BROKEN | BrittleState::face_flags(psi));
  return true;
}

bool BondBrittle::flag_bond(int k, tagint partner, int flags)
{
  state.bind(lmp);
  const int s = state.find(k, partner);
  if (s < 0) return false;
  state.set_flags(k, s, state.flags(k, s) | flags);
  return true;
}

/* ----------------------------------------------------------------------
   state slot of the bond i-j on its storing atom i (owned); a bond seen
   for the first time takes its reference state from the present
   geometry, on every owned copy
------------------------------------------------------------------------- */

int BondBrittle::state_slot(int i, int j)
{
  const tagint *tag = atom->tag;
  const int s = state.find(i, tag[j]);
  if (s >= 0) return s;

  int a = i, b = j;
  if (tag[a] > tag[b]) std::swap(a, b);
  double **x = atom->x;
  const double rx = x[b][0] - x[a][0], ry = x[b][1] - x[a][1];
  const double l0 = std::sqrt(rx * rx + ry * ry);
  const double a0 = std::atan2(ry, rx) - 0.5 * (state.theta(a) + state.theta(b));
  if (l0 <= 0.0)
    BrittleHost::one(error, FLERR, "Bond brittle: atoms {} and {} coincide, no reference state", tag[a], tag[b]);

  const int si = state.add(i, tag[j], l0, a0);
  if (si < 0)
    BrittleHost::one(error, FLERR, "Bond brittle: atom {} has more than {} bonds", tag[i], state.nslots);
  if (j < atom->nlocal && state.find(j, tag[i]) < 0) state.add(j, tag[i], l0, a0);
  return si;
}

/* ----------------------------------------------------------------------
   free the slots of intact bonds an atom no longer has (delete_bonds);
   broken ones stay, flagged dropped, so the rupture is still counted;
   a dropped one whose partner was deleted names GONE_PARTNER instead
------------------------------------------------------------------------- */

void BondBrittle::collect_stale_slots()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++)
    for (int s = 0; s < state.nslots; s++) {
      const tagint p = state.partner(i, s);
      if (p == 0) continue;
      if (state.flags(i, s) & BrittleState::DROPPED) continue;    // removed on purpose
      bool found = false;
      for (int m = 0; m < atom->num_bond[i] && !found; m++) found = atom->bond_atom[i][m] == p;
      if (found) continue;
      // a broken bond removed by delete_bonds stays a rupture, as a dropped one
      if (state.flags(i, s) & BrittleState::BROKEN)
        state.set_flags(i, s, state.flags(i, s) | BrittleState::DROPPED);
      else
        state.clear_slot(i, s);
    }
  // a dropped rupture whose other atom was deleted: counted once, on this end
  std::vector<tagint> asked;
  std::vector<std::pair<int, int>> where;
  for (int i = 0; i < nlocal; i++)
    for (int s = 0; s < state.nslots; s++)
      if (state.partner(i, s) > 0 && (state.flags(i, s) & BrittleState::DROPPED)) {
        asked.push_back(state.partner(i, s));
        where.emplace_back(i, s);
      }
  const std::vector<tagint> exists = lookup_owned_atoms(lmp, asked, atom->tag, atom->tag);
  for (size_t q = 0; q < asked.size(); q++)
    if (!exists[q]) state.set_partner(where[q].first, where[q].second, BrittleState::GONE_PARTNER);
}

/* ----------------------------------------------------------------------
   energy and virial; forces are not central, so the virial is tallied
   per component (symmetrised: the Cauchy stress)
------------------------------------------------------------------------- */

// the loads of one bond on its owned ends, and their energy and virial
void BondBrittle::apply_loads(const ContactLoads &L, int i, int j, int nlocal, double ebond)
{
  load(L, i, j, nlocal, ebond);
}

void BondBrittle::tally(int i, int j, int nlocal, double ebond, double fx, double fy, double delx,
                        double dely)
{
  const double w = 0.5 * ((i < nlocal) + (j < nlocal));    // newton_bond is off
  if (eflag_either) {
    if (eflag_global) energy += w * ebond;
    if (eflag_atom) {
      if (i < nlocal) eatom[i] += 0.5 * ebond;
      if (j < nlocal) eatom[j] += 0.5 * ebond;
    }
  }
  if (vflag_either) {
    const double vxy = 0.5 * (delx * fy + dely * fx);
    const double vv[6] = {delx * fx, dely * fy, 0.0, vxy, 0.0, 0.0};
    if (vflag_global)
      for (int c = 0; c < 6; c++) virial[c] += w * vv[c];
    if (vflag_atom)
      for (int c = 0; c < 6; c++) {
        if (i < nlocal) vatom[i][c] += 0.5 * vv[c];
        if (j < nlocal) vatom[j][c] += 0.5 * vv[c];
      }
  }
}

/* ---------------------------------------------------------------------- */

void BondBrittle::allocate()
{
  allocated = 1;
  const int n = atom->nbondtypes;
  memory->create(youngs, n + 1, "bond:youngs");
  memory->create(poisson, n + 1, "bond:poisson");
  memory->create(thickness, n + 1, "bond:thickness");
  memory->create(damping, n + 1, "bond:damping");
  memory->create(setflag, n + 1, "bond:setflag");
  for (int t = 1; t <= n; t++) setflag[t] = 0;
  unit_stiffness.assign(n + 1, {0.0, 0.0});
  tangential_ratio.assign(n + 1, 0.0);
}

// the per-type constants that follow from E and nu
void BondBrittle::derive_type_constants(int t)
{
  unit_stiffness[t] = hex_lattice_stiffness(youngs[t], poisson[t], 1.0);
  tangential_ratio[t] = std::sqrt(unit_stiffness[t].kt / unit_stiffness[t].kn);
}

/* ----------------------------------------------------------------------
   bond_style brittle [slots N] [guard F] [critical error|warn]
------------------------------------------------------------------------- */

void BondBrittle::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (iarg + 2 > narg) BrittleHost::all(error, FLERR, "Bond style brittle: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "slots") == 0) {
      const bigint n = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (n < 1 || n > BrittleState::MAX_SLOTS)
        BrittleHost::all(error, FLERR, "Bond style brittle: slots = {} must be in [1, {}]", arg[iarg + 1],
                   BrittleState::MAX_SLOTS);
      nslots = (int) n;
    } else if (strcmp(arg[iarg], "guard") == 0) {
      guard = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(guard >= 0.0 && guard <= 1.0))
        BrittleHost::all(error, FLERR, "Bond style brittle: guard = {} must be in [0, 1] (a fraction of the "
                          "critical time step; 0 turns the warning off)", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "critical") == 0) {
      if (strcmp(arg[iarg + 1], "error") == 0) overstep_error = 1;
      else if (strcmp(arg[iarg + 1], "warn") == 0) overstep_error = 0;
      else
        BrittleHost::all(error, FLERR, "Bond style brittle: critical must be error or warn, got {}",
                   arg[iarg + 1]);
    } else
      BrittleHost::all(error, FLERR, "Bond style brittle: unknown keyword {}", arg[iarg]);
    iarg += 2;
  }
  // the state may have to receive a data file section: create it now,
  // fix property/atom is allowed before read_data makes the box
  nslots = BrittleState::ensure(lmp, nslots);
}

/* ----------------------------------------------------------------------
   bond_coeff N E nu [h value] [damp value]
------------------------------------------------------------------------- */

void BondBrittle::coeff(int narg, char **arg)
{
  if (narg < 3)
    BrittleHost::all(error, FLERR, "Bond coeff brittle: expected 'bond_coeff N E nu [h H] [damp Z]'");
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const double E = utils::numeric(FLERR, arg[1], false, lmp);
  const double nu = utils::numeric(FLERR, arg[2], false, lmp);
  double h = 0.0, zeta = 0.0;
  if (!(E > 0.0) || !std::isfinite(E))
    BrittleHost::all(error, FLERR, "Bond coeff brittle: E = {} must be finite and > 0", arg[1]);
  if (!poisson_ratio_representable(nu))
    BrittleHost::all(error, FLERR, 
               "Bond coeff brittle: nu = {} is outside (-1, 1/3], the range a hexagonal "
               "disk lattice can represent in plane stress (kt = kn (1 - 3 nu)/(1 + nu) "
               "must be >= 0 and finite)",
               nu);

  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 2 > narg) BrittleHost::all(error, FLERR, "Bond coeff brittle: keyword {} needs a value", arg[iarg]);
    if (strcmp(arg[iarg], "h") == 0) {
      h = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(h > 0.0) || !std::isfinite(h))
        BrittleHost::all(error, FLERR, "Bond coeff brittle: thickness h = {} must be finite and > 0", arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "damp") == 0) {
      zeta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(zeta >= 0.0) || !std::isfinite(zeta))
        BrittleHost::all(error, FLERR, "Bond coeff brittle: damp = {} must be finite and >= 0 (fraction of "
                          "critical)", arg[iarg + 1]);
    } else
      BrittleHost::all(error, FLERR, "Bond coeff brittle: unknown keyword {}", arg[iarg]);
    iarg += 2;
  }

  // kn = E h / (sqrt3 (1 - nu)) must be a number too (h defaults to l0)
  const ContactStiffness k = hex_lattice_stiffness(E, nu, h > 0.0 ? h : 1.0);
  if (!std::isfinite(k.kn) || !std::isfinite(k.kt))
    BrittleHost::all(error, FLERR, "Bond coeff brittle: E = {} and nu = {} give a contact stiffness kn = {} "
                      "that is not finite", arg[1], arg[2], k.kn);
  for (int t = ilo; t <= ihi; t++) {
    youngs[t] = E;
    poisson[t] = nu;
    thickness[t] = h;
    derive_type_constants(t);
    damping[t] = zeta;
    setflag[t] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void BondBrittle::init_style()
{
  if (domain->dimension != 2)
    BrittleHost::all(error, FLERR, "Bond style brittle is a 2D model: it requires 'dimension 2'");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    BrittleHost::all(error, FLERR, 
               "Bond style brittle requires atom attributes radius, rmass, omega and torque: "
               "use atom_style hybrid sphere bond");
  if (force->newton_bond)
    BrittleHost::all(error, FLERR, 
               "Bond style brittle requires newton_bond off, so each atom holds all its bonds: "
               "use 'newton on off' or 'newton off' before the box is created");

  any_damping = 0;
  for (int t = 1; t <= atom->nbondtypes; t++)
    if (damping[t] > 0.0) any_damping = 1;
  if (any_damping && !comm->ghost_velocity)
    BrittleHost::all(error, FLERR, "Bond style brittle with damp > 0 requires ghost velocities: "
                      "use 'comm_modify vel yes'");

  restore_state();
  // the state is keyed by atom IDs: follow a reset_atom_ids first
  int ifix = modify->find_fix(FixBrittleRotation::FIX_ID);
  if (ifix >= 0) dynamic_cast<FixBrittleRotation *>(modify->fix[ifix])->rekey_state();
  check_state_rows();
  if (ifix < 0) {
    BrittleHost::add_fix(modify, fmt::format("{} all BRITTLE/ROTATION", FixBrittleRotation::FIX_ID));
    ifix = modify->find_fix(FixBrittleRotation::FIX_ID);
  }
  if (modify->find_fix(FixBrittleDissipation::FIX_ID) < 0)
    BrittleHost::add_fix(modify, fmt::format("{} all BRITTLE/DISSIPATION", FixBrittleDissipation::FIX_ID));
  // after the user's fixes (and the rotation fix), so its setup runs last
  if (modify->find_fix(FixBrittleContinue::FIX_ID) < 0)
    BrittleHost::add_fix(modify, fmt::format("{} all BRITTLE/CONTINUE", FixBrittleContinue::FIX_ID));
  // the forces a data file carried go to it, at the first init after read_data
  FixBrittleState *store = FixBrittleState::of(lmp);
  auto *cont = dynamic_cast<FixBrittleContinue *>(modify->fix[modify->find_fix(FixBrittleContinue::FIX_ID)]);
  if (store && cont) store->hand_over_forces(cont);
  state.bind(lmp);
  collect_stale_slots();
  dynamic_cast<FixBrittleRotation *>(modify->fix[ifix])->record_ids();

  double rmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) rmax = std::max(rmax, atom->radius[i]);
  MPI_Allreduce(&rmax, &max_length, 1, MPI_DOUBLE, MPI_MAX, world);
  max_length *= 2.0;
}

double BondBrittle::equilibrium_distance(int)
{
  return max_length;
}

/* ---------------------------------------------------------------------- */

void BondBrittle::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int n = atom->nbondtypes + 1;
  fwrite(&youngs[1], sizeof(double), n - 1, fp);
  fwrite(&poisson[1], sizeof(double), n - 1, fp);
  fwrite(&thickness[1], sizeof(double), n - 1, fp);
  fwrite(&damping[1], sizeof(double), n - 1, fp);
  fwrite(&dissipated, sizeof(double), 1, fp);
  const double power[2] = {damper_power, (double) booked_step};    // the trapezoid's last point
  fwrite(power, sizeof(double), 2, fp);
}

void BondBrittle::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int n = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &youngs[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &poisson[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &thickness[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &damping[1], sizeof(double), n, fp, nullptr, error);
    utils::sfread(FLERR, &dissipated, sizeof(double), 1, fp, nullptr, error);
  }
  double power[2] = {0.0, -1.0};
  if (restart_format == RESTART_FORMAT && comm->me == 0)
    utils::sfread(FLERR, power, sizeof(double), 2, fp, nullptr, error);
  MPI_Bcast(power, 2, MPI_DOUBLE, 0, world);
  damper_power = power[0];
  booked_step = (bigint) power[1];
  MPI_Bcast(&dissipated, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&youngs[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&poisson[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&thickness[1], n, MPI_DOUBLE, 0, world);
  MPI_Bcast(&damping[1], n, MPI_DOUBLE, 0, world);
  for (int t = 1; t <= n; t++) {
    setflag[t] = 1;
    derive_type_constants(t);
  }
}

// the slot count must match the stored per-atom state when it is re-created;
// the time-step policy is kept too (settings() is not called again). The
// first int is a (negative) format number: files of the first format hold
// the slot count alone, which is positive
void BondBrittle::write_restart_settings(FILE *fp)
{
  const int have[3] = {RESTART_FORMAT, BrittleState::slots_of(lmp), overstep_error};
  fwrite(have, sizeof(int), 3, fp);
  fwrite(&guard, sizeof(double), 1, fp);
}

void BondBrittle::read_restart_settings(FILE *fp)
{
  int have[3] = {0, 0, overstep_error};
  if (comm->me == 0) {
    utils::sfread(FLERR, have, sizeof(int), 1, fp, nullptr, error);
    if (have[0] == RESTART_FORMAT || have[0] == -2) {
      utils::sfread(FLERR, have + 1, sizeof(int), 2, fp, nullptr, error);
      utils::sfread(FLERR, &guard, sizeof(double), 1, fp, nullptr, error);
    } else if (have[0] > 0) {
      have[1] = have[0];    // the first format: the slot count, default policy
    }
  }
  MPI_Bcast(have, 3, MPI_INT, 0, world);
  MPI_Bcast(&guard, 1, MPI_DOUBLE, 0, world);
  restart_format = have[0] > 0 ? -1 : have[0];
  if (have[0] != RESTART_FORMAT && have[0] != -2 && have[0] <= 0)
    BrittleHost::all(error, FLERR, "Bond brittle: the restart file holds settings of format {}, which this "
                      "version does not know (it writes {}): a newer BRITTLE-DEM wrote it",
               -have[0], -RESTART_FORMAT);
  nslots = have[1];
  overstep_error = have[2];
}

void BondBrittle::write_data(FILE *fp)
{
  for (int t = 1; t <= atom->nbondtypes; t++) {
    fmt::print(fp, "{} {:.17g} {:.17g}", t, youngs[t], poisson[t]);
    if (thickness[t] > 0.0) fmt::print(fp, " h {:.17g}", thickness[t]);
    if (damping[t] > 0.0) fmt::print(fp, " damp {:.17g}", damping[t]);
    fmt::print(fp, "\n");
  }
}

/* ----------------------------------------------------------------------
   energy of one bond and its central force, for compute bond/local
------------------------------------------------------------------------- */

double BondBrittle::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  state.bind(lmp);
  const tagint *tag = atom->tag;
  // the state is on an owned end of the bond
  int owner = i;
  int s = i < atom->nlocal ? state.find(i, tag[j]) : -1;
  if (s < 0 && j < atom->nlocal) {
    owner = j;
    s = state.find(j, tag[i]);
  }
  if (s < 0) return 0.0;
  if (tag[i] > tag[j]) std::swap(i, j);
  const BondResponse b = response(type, i, j, owner, s);
  if (b.open) return 0.0;
  if (b.face) {    // not central: the part of the force along the line of centres
    fforce = -b.c.kn * b.f.g * (b.f.nx * b.k.ex + b.f.ny * b.k.ey) / b.k.l;
    return 0.5 * b.c.kn * b.f.g * b.f.g;
  }
  fforce = -b.c.kn * b.k.dn / b.k.l;
  return b.broken ? 0.5 * b.c.kn * b.k.dn * b.k.dn : contact_energy(b.k, b.c.kn, b.c.kt);
}

/* ----------------------------------------------------------------------
   both owned copies of a bond decide alike: they see the same positions
   (ghosts are current at pre_neighbor), and a partner missing on one side
   is beyond the ghost cutoff, so far on the other side too
------------------------------------------------------------------------- */

void BondBrittle::drop_open_cracks()
{
  if (!state.bind(lmp)) return;
  double **x = atom->x;
  int *num_bond = atom->num_bond;
  int **bond_type = atom->bond_type;
  tagint **bond_atom = atom->bond_atom;
  double dropped = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_bond[i]; m++) {
      const int s = state.find(i, bond_atom[i][m]);
      if (s < 0 || !(state.flags(i, s) & BrittleState::BROKEN)) continue;
      const int idx = atom->map(bond_atom[i][m]);
      bool far = idx < 0;
      if (!far) {
        const int j = domain->closest_image(i, idx);
        const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
        far = std::sqrt(dx * dx + dy * dy) > (1.0 + DROP_GAP) * state.l0(i, s);
      }
      if (!far) continue;
      state.set_flags(i, s, state.flags(i, s) | BrittleState::DROPPED);
      const int last = --num_bond[i];
      bond_type[i][m] = bond_type[i][last];
      bond_atom[i][m] = bond_atom[i][last];
      m--;
      dropped += 0.5;    // newton_bond off: each bond has two owned copies
    }
  double all = 0.0;
  MPI_Allreduce(&dropped, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  atom->nbonds -= (bigint) std::lround(all);
}

/* ----------------------------------------------------------------------
   critical time step (brittle_timestep.h): a bound from every owned
   disk's own block of the stiffness; broken bonds keep their normal
   contact stiffness, since a closed crack pushes with kn. Bonds of other
   styles (bond_style hybrid) are not included: they are counted, so the
   report can say so.
------------------------------------------------------------------------- */

// the present direction of bond m of atom k, by minimum image (before the
// first run there are no ghost atoms); false if the partner is not here
bool BondBrittle::present_direction(int k, int m, double &ex, double &ey, double &l) const
{
  const int idx = atom->map(atom->bond_atom[k][m]);
  if (idx < 0) return false;
  double dx = atom->x[idx][0] - atom->x[k][0], dy = atom->x[idx][1] - atom->x[k][1], dz = 0.0;
  domain->minimum_image(dx, dy, dz);
  l = std::sqrt(dx * dx + dy * dy);
  if (!(l > 0.0)) return false;
  ex = dx / l;
  ey = dy / l;
  return true;
}

BondBrittle::TimestepEstimate BondBrittle::critical_timestep()
{
  state.bind(lmp);
  struct {
    double dt;
    int rank;
  } mine = {INFINITY, comm->me}, top;
  double found[3] = {INFINITY, 0.0, 0.0};    // dt, rotation mode, disk
  double others = 0.0;                       // bonds of other styles, counted once per copy
  const double *rmass = atom->rmass;
  for (int k = 0; k < atom->nlocal; k++) {
    DiskFrequencies w;
    for (int m = 0; m < atom->num_bond[k]; m++) {
      const int type = atom->bond_type[k][m];
      if (type <= 0) continue;
      if (!setflag[type]) {    // a bond of another style under bond_style hybrid
        others += 0.5;
        continue;
      }
      const int s = state.find(k, atom->bond_atom[k][m]);
      double ex = 1.0, ey = 0.0, l = 2.0 * atom->radius[k];
      const bool known = present_direction(k, m, ex, ey, l);
      const double l0 = s >= 0 ? state.l0(k, s) : l;
      const ContactStiffness c = bond_stiffness(type, l0);
      const bool broken = s >= 0 && (state.flags(k, s) & BrittleState::BROKEN);
      if (broken && (state.flags(k, s) & BrittleState::NO_CONTACT)) continue;
      const double kt = broken ? 0.0 : c.kt;
      // the dampers of compute(), with the partner's mass if it is here
      double cn = 0.0, ct = 0.0;
      if (damping[type] > 0.0) {
        const int j = atom->map(atom->bond_atom[k][m]);
        cn = normal_damper(type, rmass[k], j >= 0 ? rmass[j] : rmass[k], c.kn);
        ct = broken ? 0.0 : cn * tangential_ratio[type];
      }
      if (known) w.add_bond(c.kn, kt, l0, ex, ey, cn, ct);
      else w.add_bond_any_direction(c.kn, kt, l0, cn, ct);    // partner on another rank
    }
    const DiskFrequencies::Bound b = w.bound(rmass[k], atom->radius[k]);
    if (b.dt() < mine.dt) {
      mine.dt = b.dt();
      found[0] = b.dt();
      found[1] = b.rotation;
      found[2] = (double) atom->tag[k];
    }
  }
  MPI_Allreduce(&mine, &top, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double recv[3];
  if (comm->me == top.rank) std::memcpy(recv, found, sizeof(found));
  MPI_Bcast(recv, 3, MPI_DOUBLE, top.rank, world);
  double all_others = 0.0;
  MPI_Allreduce(&others, &all_others, 1, MPI_DOUBLE, MPI_SUM, world);
  return {recv[0], recv[1] != 0.0, (tagint) recv[2], (bigint) std::llround(all_others)};
}

// At the setup of a run: print the bound; above it stop (unless critical
// warn), above guard times it warn.
void BondBrittle::report_timestep()
{
  if (update->nsteps == 0) return;    // nothing to guard in a run 0
  const TimestepEstimate t = critical_timestep();
  if (t.other_bonds > 0 && comm->me == 0)
    BrittleHost::warning(error, FLERR, 
                   "Bond brittle: the critical time step covers bond style brittle only; {} "
                   "bonds of other styles (bond_style hybrid) are not in it",
                   t.other_bonds);
  if (!std::isfinite(t.dt)) return;    // no stiffness at all
  const double ratio = update->dt / t.dt;
  const char *mode = t.rotation ? "rotation" : "translation";
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "Bond brittle: critical time step {:.6g} ({} mode of disk {}); timestep "
                   "{:.6g} is {:.3f} of it, guard {}\n",
                   t.dt, mode, t.atom, update->dt, ratio, guard);
  if (ratio > 1.0 && overstep_error)
    BrittleHost::all(error, FLERR, 
               "Bond brittle: timestep {:.6g} is {:.4g} times the critical time step {:.6g} "
               "({} mode of disk {}): the run would be unstable. Use a smaller timestep "
               "(brittle/timestep 0.5 sets half the critical one), or 'bond_style brittle "
               "critical warn' to run anyway",
               update->dt, ratio, t.dt, mode, t.atom);
  if (ratio > 1.0 && comm->me == 0)
    BrittleHost::warning(error, FLERR, 
                   "Bond brittle: timestep {:.6g} is {:.4g} times the critical time step {:.6g} "
                   "({} mode of disk {}): the run will be unstable (critical warn)",
                   update->dt, ratio, t.dt, mode, t.atom);
  else if (guard > 0.0 && ratio > guard && comm->me == 0)
    BrittleHost::warning(error, FLERR, 
                   "Bond brittle: timestep {:.6g} exceeds {} of the critical time step {:.6g} "
                   "({} mode of disk {}): the run may become unstable",
                   update->dt, guard, t.dt, mode, t.atom);
}

void BondBrittle::restore_state()
{
  nslots = BrittleState::ensure(lmp, std::max(nslots, atom->bond_per_atom));
}

// (a run would create fix brittle/continue at init, after the user's fixes;
// here no run follows)
void BondBrittle::restore_for_writing()
{
  restore_state();
  if (modify->find_fix(FixBrittleContinue::FIX_ID) < 0)
    BrittleHost::add_fix(modify, fmt::format("{} all BRITTLE/CONTINUE", FixBrittleContinue::FIX_ID));
}

// Both atoms of a bond keep a copy of its state. A data file of the first
// format whose state rows were longer than the 255 characters that
// read_data reads (6 slots with 5-digit atom IDs) has lost their ends: the
// copies then differ.
// Checked for the bonds whose two atoms are on the same rank.
void BondBrittle::check_state_rows()
{
  if (!state.bind(lmp)) return;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  tagint bad[2] = {0, 0};
  for (int i = 0; i < nlocal && !bad[0]; i++)
    for (int s = 0; s < state.nslots; s++) {
      const tagint p = state.partner(i, s);
      if (p <= tag[i]) continue;    // empty, or seen from the other end
      const int j = atom->map(p);
      if (j < 0 || j >= nlocal) continue;
      const int r = state.find(j, tag[i]);
      if (r >= 0 && state.same_slot(i, s, j, r)) continue;
      bad[0] = tag[i];
      bad[1] = p;
      break;
    }
  tagint any[2];
  MPI_Allreduce(bad, any, 2, MPI_LMP_TAGINT, MPI_MAX, world);
  if (any[0])
    BrittleHost::all(error, FLERR, 
               "Bond brittle: the two atoms of bond {}-{} hold different states. The known "
               "cause is a data file of the first format (section {}, one row per atom) "
               "whose row was longer than the 255 characters that read_data reads, and was "
               "cut short: continue from a restart file instead (write_restart keeps the "
               "whole state); data files written now hold the state in section {}, at any "
               "size",
               any[0], any[1], BrittleState::FIX_ID, FixBrittleState::SECTION);
}

void *BondBrittle::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "E") == 0) return (void *) youngs;
  if (strcmp(str, "nu") == 0) return (void *) poisson;
  return nullptr;
}
