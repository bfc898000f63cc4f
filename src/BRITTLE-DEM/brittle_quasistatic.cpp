/* ----------------------------------------------------------------------
   BRITTLE-DEM: brittle/quasistatic (see brittle_quasistatic.h)

   The lattice is gathered on rank 0, which solves and chooses the
   ruptures; every event's ruptures are broadcast and applied on every
   rank by fix brittle/break (its flags, rupture file and counters), so the
   answer does not depend on the number of ranks.
------------------------------------------------------------------------- */

#include "brittle_quasistatic.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_face_contact.h"
#include "brittle_state.h"
#include "brittle_static_lattice.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "fix_brittle_break.h"
#include "group.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "output.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <mpi.h>
#include <thread>

using namespace LAMMPS_NS;
using namespace BrittleDEM;

namespace {
const double FREE = std::numeric_limits<double>::quiet_NaN();
constexpr double UNLOADED = 1e-8;       // |dn|, |dt| of an unloaded bond, in units of l0
constexpr double SEPARATED = 1e-10;     // the measured load at unit load against its first value
constexpr int PACK = 14;                // doubles per rupture in a broadcast
constexpr int TIP_AT = 9;               // where a rupture's tip flag and ideal line start in it
constexpr int HEAD = 10;                // doubles per atom before its bonds, in the gather

double numeric_or_null(const char *file, int line, const char *text, LAMMPS *lmp)
{
  return strcmp(text, "NULL") == 0 ? FREE : utils::numeric(file, line, text, false, lmp);
}

// a broadcast from rank 0 that the other ranks wait for asleep: rank 0 may
// be factorising for a minute, and a busy-polling rank would take the core
// its BLAS threads need
void bcast_from_busy_root(void *buf, int count, MPI_Datatype type, MPI_Comm world)
{
  MPI_Request request;
  MPI_Ibcast(buf, count, type, 0, world, &request);
  int done = 0;
  MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  while (!done) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  }
}

// a string from rank 0 to every rank
std::string broadcast(const std::string &text, MPI_Comm world)
{
  int n = (int) text.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  std::string out(n, ' ');
  int me;
  MPI_Comm_rank(world, &me);
  if (me == 0) out = text;
  MPI_Bcast(&out[0], n, MPI_CHAR, 0, world);
  return out;
}
}    // namespace

/* ----------------------------------------------------------------------
   brittle/quasistatic fix-ID keyword args ...
------------------------------------------------------------------------- */

void BrittleQuasistatic::parse(int narg, char **arg)
{
  if (narg < 1)
    BrittleHost::all(error, FLERR, "Illegal brittle/quasistatic command: expected 'brittle/quasistatic "
                      "fix-ID displace group dx dy dtheta ... [keyword value ...]'");
  const int ifix = modify->find_fix(arg[0]);
  if (ifix < 0) BrittleHost::all(error, FLERR, "Brittle/quasistatic: no fix with ID {}", arg[0]);
  fix = dynamic_cast<FixBrittleBreak *>(modify->fix[ifix]);
  if (!fix) BrittleHost::all(error, FLERR, "Brittle/quasistatic: fix {} is not a fix brittle/break", arg[0]);

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    auto need = [&](int n) {
      if (iarg + n >= narg)
        BrittleHost::all(error, FLERR, "Brittle/quasistatic: keyword {} needs {} value(s)", key, n);
    };
    auto group_of = [&](const char *name) {
      const int g = group->find(name);
      if (g < 0) BrittleHost::all(error, FLERR, "Brittle/quasistatic: group {} does not exist", name);
      return g;
    };
    if (key == "displace") {
      need(4);
      Displace d;
      d.group = group_of(arg[iarg + 1]);
      for (int c = 0; c < 3; c++) {
        const char *text = arg[iarg + 2 + c];
        if (strncmp(text, "v_", 2) == 0) {
          d.var[c] = text + 2;
          const int ivar = BrittleHost::find_variable(input->variable, d.var[c]);
          if (ivar < 0) BrittleHost::all(error, FLERR, "Brittle/quasistatic: variable {} does not exist", d.var[c]);
          if (!input->variable->atomstyle(ivar))
            BrittleHost::all(error, FLERR, "Brittle/quasistatic: variable {} is not atom-style", d.var[c]);
          d.value[c] = 0.0;
          continue;
        }
        d.value[c] = numeric_or_null(FLERR, text, lmp);
        if (std::isinf(d.value[c]))
          BrittleHost::all(error, FLERR, "Brittle/quasistatic: displace value {} is not finite", text);
      }
      if (std::isnan(d.value[0]) && std::isnan(d.value[1]) && std::isnan(d.value[2]))
        BrittleHost::all(error, FLERR, "Brittle/quasistatic: displace {} holds nothing (all NULL)", arg[iarg + 1]);
      displace.push_back(d);
      iarg += 5;
    } else if (key == "measure") {
      need(2);
      measure_group = group_of(arg[iarg + 1]);
      if (strcmp(arg[iarg + 2], "x") == 0) measure_component = 0;
      else if (strcmp(arg[iarg + 2], "y") == 0) measure_component = 1;
      else BrittleHost::all(error, FLERR, "Brittle/quasistatic: measure component must be x or y, got {}", arg[iarg + 2]);
      iarg += 3;
    } else if (key == "stop") {
      need(1);
      const std::string what = arg[iarg + 1];
      if (what == "ruptures") {
        need(2);
        stop_ruptures = utils::bnumeric(FLERR, arg[iarg + 2], false, lmp);
        if (stop_ruptures < 1)
          BrittleHost::all(error, FLERR, "Brittle/quasistatic: stop ruptures {} must be >= 1", arg[iarg + 2]);
        iarg += 3;
      } else if (what == "drop") {
        need(2);
        stop_drop = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(stop_drop > 0.0 && stop_drop < 1.0))
          BrittleHost::all(error, FLERR, "Brittle/quasistatic: stop drop {} must be in (0, 1), a fraction of the peak",
                     arg[iarg + 2]);
        iarg += 3;
      } else if (what == "reach") {
        need(4);
        for (int c = 0; c < 3; c++) {
          stop_reach[c] = utils::numeric(FLERR, arg[iarg + 2 + c], false, lmp);
          if (!std::isfinite(stop_reach[c]))
            BrittleHost::all(error, FLERR, "Brittle/quasistatic: stop reach value {} is not finite", arg[iarg + 2 + c]);
        }
        if (!(stop_reach[2] > 0.0))
          BrittleHost::all(error, FLERR, "Brittle/quasistatic: stop reach distance {} must be > 0", arg[iarg + 4]);
        iarg += 5;
      } else
        BrittleHost::all(error, FLERR, "Brittle/quasistatic: stop must be ruptures, drop or reach, got {}", what);
    } else if (key == "series") {
      need(1);
      series_file = arg[iarg + 1];
      if (series_file == "none") series_file.clear();
      iarg += 2;
    } else if (key == "dump") {
      need(1);
      dump_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (dump_every < 0) BrittleHost::all(error, FLERR, "Brittle/quasistatic: dump {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "print") {
      need(1);
      print_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (print_every < 0) BrittleHost::all(error, FLERR, "Brittle/quasistatic: print {} must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "leave") {
      need(1);
      if (strcmp(arg[iarg + 1], "loaded") == 0) leave_loaded = true;
      else if (strcmp(arg[iarg + 1], "reference") == 0) leave_loaded = false;
      else BrittleHost::all(error, FLERR, "Brittle/quasistatic: leave must be loaded or reference, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "prefix") {
      need(1);
      prefix = arg[iarg + 1];
      iarg += 2;
    } else if (key == "columns") {
      need(1);
      max_columns = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (max_columns < 1) BrittleHost::all(error, FLERR, "Brittle/quasistatic: columns {} must be >= 1", arg[iarg + 1]);
      iarg += 2;
    } else
      BrittleHost::all(error, FLERR, "Brittle/quasistatic: unknown keyword {}", key);
  }
  if (displace.empty())
    BrittleHost::all(error, FLERR, "Brittle/quasistatic: no displace keyword: nothing loads the lattice");
  for (const Displace &d : displace)
    if (group->count(d.group) == 0)
      BrittleHost::all(error, FLERR, "Brittle/quasistatic: group {} of displace has no atoms", group->names[d.group]);
  // the measured load: by default the first displaced group's first nonzero component
  if (measure_group < 0)
    for (const Displace &d : displace) {
      for (int c = 0; c < 2 && measure_group < 0; c++)
        if (!d.var[c].empty() || (!std::isnan(d.value[c]) && d.value[c] != 0.0)) {
          measure_group = d.group;
          measure_component = c;
        }
      if (measure_group >= 0) break;
    }
  if (measure_group < 0)
    BrittleHost::all(error, FLERR, "Brittle/quasistatic: no displace keyword moves a group in x or y: use measure");
}

/* ----------------------------------------------------------------------
   the imposed displacements of the owned atoms; two displace keywords
   may hold one atom's component only at the same value
------------------------------------------------------------------------- */

std::vector<double> BrittleQuasistatic::imposed_here()
{
  const int nlocal = atom->nlocal;
  std::vector<double> held(3 * (size_t) nlocal, FREE), values(nlocal);
  std::string conflict;
  for (const Displace &d : displace)
    for (int c = 0; c < 3; c++) {
      if (d.var[c].empty() && std::isnan(d.value[c])) continue;
      if (!d.var[c].empty()) {
        const int ivar = BrittleHost::find_variable(input->variable, d.var[c]);
        input->variable->compute_atom(ivar, d.group, values.data(), 1, 0);
      }
      for (int i = 0; i < nlocal; i++) {
        if (!(atom->mask[i] & group->bitmask[d.group])) continue;
        const double v = d.var[c].empty() ? d.value[c] : values[i];
        if (!std::isfinite(v))
          BrittleHost::one(error, FLERR, "Brittle/quasistatic: variable {} is {} at atom {}", d.var[c], v,
                     atom->tag[i]);
        double &slot = held[3 * i + c];
        if (!std::isnan(slot) && slot != v && conflict.empty())
          conflict = fmt::format("atom {} is held at {} = {} and {} (group {})", atom->tag[i],
                                 c == 0 ? "dx" : c == 1 ? "dy" : "dtheta", slot, v,
                                 group->names[d.group]);
        slot = v;
      }
    }
  int bad = !conflict.empty(), any = 0;
  MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
  if (any) {
    if (bad) BrittleHost::one(error, FLERR, "Brittle/quasistatic: conflicting constraints: {}", conflict);
    MPI_Barrier(world);
    BrittleHost::all(error, FLERR, "Brittle/quasistatic: conflicting constraints");
  }
  return held;
}

/* ----------------------------------------------------------------------
   every owned disk and its bonds (once each, from the smaller ID) on
   rank 0, in atom-ID order, with the imposed displacements
------------------------------------------------------------------------- */

std::unique_ptr<BrittleStaticLattice> BrittleQuasistatic::gather()
{
  const std::vector<double> held = imposed_here();
  BrittleState state;
  state.bind(lmp);
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  std::vector<double> mine;
  double missing = 0.0;
  for (int i = 0; i < nlocal; i++) {
    const size_t head = mine.size();
    mine.insert(mine.end(), {(double) tag[i], x[i][0], x[i][1], atom->radius[i], state.theta(i),
                             (double) atom->mask[i], held[3 * i], held[3 * i + 1], held[3 * i + 2],
                             0.0});
    int nlink = 0;
    for (int m = 0; m < atom->num_bond[i]; m++)
      if (atom->bond_type[i][m] > 0 && state.find(i, atom->bond_atom[i][m]) < 0) missing += 1.0;
    for (int s = 0; s < state.nslots; s++) {
      const tagint p = state.partner(i, s);
      if (p <= tag[i]) continue;
      int type = 0;
      for (int m = 0; m < atom->num_bond[i]; m++)
        if (atom->bond_atom[i][m] == p) type = atom->bond_type[i][m];
      if (type < 0) type = 0;    // turned off by delete_bonds: as dropped
      mine.insert(mine.end(), {(double) p, (double) state.flags(i, s), state.l0(i, s),
                               state.a0(i, s), (double) type});
      nlink++;
    }
    mine[head + HEAD - 1] = nlink;
  }
  double all_missing = 0.0;
  MPI_Allreduce(&missing, &all_missing, 1, MPI_DOUBLE, MPI_SUM, world);
  if (all_missing > 0.0)
    BrittleHost::all(error, FLERR, "Brittle/quasistatic: {} bonds have no reference state yet: issue 'run 0' first",
               (bigint) all_missing);

  const int nsend = (int) mine.size();
  std::vector<int> sizes(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&nsend, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 1; p < comm->nprocs; p++) offsets[p] = offsets[p - 1] + sizes[p - 1];
    all.resize((size_t) offsets.back() + sizes.back());
  }
  MPI_Gatherv(mine.data(), nsend, MPI_DOUBLE, all.data(), sizes.data(), offsets.data(), MPI_DOUBLE, 0,
              world);
  if (comm->me != 0) return nullptr;

  // disks in ID order
  struct Raw {
    size_t at;
    tagint tag;
  };
  std::vector<Raw> raw;
  for (size_t q = 0; q < all.size(); q += HEAD + 5 * (size_t) all[q + HEAD - 1])
    raw.push_back({q, (tagint) all[q]});
  std::sort(raw.begin(), raw.end(), [](const Raw &a, const Raw &b) { return a.tag < b.tag; });
  const int n = (int) raw.size();
  std::vector<BrittleStaticLattice::Disk> disks(n);
  std::vector<tagint> tags(n);
  for (int k = 0; k < n; k++) {
    const double *v = &all[raw[k].at];
    disks[k] = {raw[k].tag, v[1], v[2], v[3], v[4], (int) v[5]};
    tags[k] = raw[k].tag;
  }
  auto index_of = [&](tagint t) {
    const auto it = std::lower_bound(tags.begin(), tags.end(), t);
    return it != tags.end() && *it == t ? (int) (it - tags.begin()) : -1;
  };
  std::vector<BrittleStaticLattice::Link> links;
  std::string loaded;
  for (int a = 0; a < n; a++) {
    const double *v = &all[raw[a].at];
    for (int s = 0; s < (int) v[HEAD - 1]; s++) {
      const double *w = v + HEAD + 5 * s;
      const int b = index_of((tagint) w[0]);
      // a rupture dropped from the topology whose other atom was deleted: nothing to gather
      if (b < 0 && ((int) w[1] & BrittleState::DROPPED)) continue;
      if (b < 0)
        BrittleHost::one(error, FLERR, "Brittle/quasistatic: atom {} is bonded to atom {}, which does not exist",
                   disks[a].tag, (tagint) w[0]);
      BrittleStaticLattice::Link l;
      l.a = a;
      l.b = b;
      l.flags = (int) w[1];
      l.l0 = w[2];
      l.type = (int) w[4];
      double dx = disks[b].x - disks[a].x, dy = disks[b].y - disks[a].y, dz = 0.0;
      domain->minimum_image(dx, dy, dz);
      const double len = std::hypot(dx, dy);
      l.ex = dx / len;
      l.ey = dy / len;
      l.line = linear_rows(l.ex, l.ey, l.l0);
      const ContactKinematics k =
          contact_kinematics(dx, dy, l.l0, w[3], disks[a].theta, disks[b].theta);
      const FaceKinematics f = face_kinematics(dx, dy, l.l0, w[3], BrittleState::face_psi(l.flags),
                                               disks[a].theta, disks[b].theta);
      face_linear_row(f, l.face_row);
      l.face_nx = f.nx;
      l.face_ny = f.ny;
      l.face_lever = f.lever;
      // the solver starts from an unloaded lattice
      const bool broken = l.flags & BrittleState::BROKEN;
      if (loaded.empty() && ((!broken && (std::fabs(k.dn) > UNLOADED * l.l0 ||
                                          std::fabs(k.dt) > UNLOADED * l.l0)) ||
                             (broken && k.dn < -UNLOADED * l.l0)))
        loaded = fmt::format("bond {}-{} has dn = {:.3g}, dt = {:.3g} (l0 = {:.6g})", disks[a].tag,
                             disks[b].tag, k.dn, k.dt, l.l0);
      links.push_back(l);
    }
  }
  if (!loaded.empty())
    BrittleHost::one(error, FLERR, 
               "Brittle/quasistatic starts from an unloaded lattice, but {}: issue it before the "
               "lattice is loaded (e.g. right after the pre-crack), or leave the last one with "
               "'leave reference'",
               loaded);

  // the imposed displacements, per unit load factor
  std::vector<double> imposed(3 * (size_t) n);
  for (int k = 0; k < n; k++)
    for (int c = 0; c < 3; c++) imposed[3 * k + c] = all[raw[k].at + 6 + c];
  StaticSystem::Options options;
  options.max_columns = max_columns;
  try {
    std::unique_ptr<BrittleStaticLattice> lattice(
        new BrittleStaticLattice(std::move(disks), std::move(links), std::move(imposed), bond, fix,
                                 options));
    lattice->keep_tip_lines(fix->tip_lines());
    return lattice;
  } catch (const StaticSingular &e) {
    BrittleHost::one(error, FLERR, 
               "Brittle/quasistatic: {} near atom {}: a part of the lattice can move without "
               "deforming it. Hold it with displace, or check the bonds there",
               e.what(), e.disk >= 0 ? tags[e.disk] : 0);
  }
  return nullptr;
}

void BrittleQuasistatic::set_variable(const std::string &name, double value)
{
  BrittleHost::set_internal_variable(input, name, value);
}

/* ----------------------------------------------------------------------
   the measured load: the force the group's imposed displacement applies
   along the component, positive where it pushes the way the group moves
   (the mean imposed value's sign); every disk of the group must have that
   component imposed
------------------------------------------------------------------------- */

BrittleQuasistatic::Measure BrittleQuasistatic::measure_of(const BrittleStaticLattice *lattice)
{
  Measure m{group->bitmask[measure_group], measure_component, 1.0, 0.0};
  int unheld = 0;
  if (lattice) {
    double sum = 0.0;
    int count = 0;
    for (size_t k = 0; k < lattice->disks().size(); k++) {
      if (!(lattice->disks()[k].mask & m.bits)) continue;
      const double v = lattice->imposed()[3 * k + m.component];
      if (std::isnan(v)) unheld++;
      else sum += v, count++;
    }
    m.displacement = count ? sum / count : 0.0;
    m.sense = m.displacement < 0.0 ? -1.0 : 1.0;
  }
  MPI_Bcast(&unheld, 1, MPI_INT, 0, world);
  if (unheld)
    BrittleHost::all(error, FLERR, "Brittle/quasistatic: measure {} {}: {} disks of the group do not have that "
                      "component displaced", group->names[measure_group], "xy"[measure_component],
               unheld);
  return m;
}

FILE *BrittleQuasistatic::open_series(const Measure &m)
{
  if (comm->me != 0 || series_file.empty()) return nullptr;
  FILE *series = fopen(series_file.c_str(), "w");
  if (!series) BrittleHost::one(error, FLERR, "Brittle/quasistatic: cannot open series file {}", series_file);
  fmt::print(series, "# brittle/quasistatic, one line per event: step ruptures lambda load "
                     "displacement fraction\n"
                     "# load: the force the displacement of group {} applies along {}, "
                     "displacement: its mean imposed {} times lambda, fraction: load / peak\n",
             group->names[measure_group], "xy"[m.component], "xy"[m.component]);
  return series;
}

BrittleQuasistatic::Status BrittleQuasistatic::next_event(BrittleStaticLattice &lattice,
                                                          const Measure &m, FILE *series, Tally &t,
                                                          std::vector<double> &packed, double &lambda,
                                                          std::string &reason)
{
  const std::vector<BrittleStaticLattice::Critical> next = lattice.next_ruptures();
  const double unit_load = m.sense * lattice.reaction(m.bits, m.component);
  if (t.events == 0) t.first_unit_load = unit_load;
  if (next.empty()) {
    reason = "no pair is in tension (the body has separated, or nothing loads it)";
    return STOP;
  }
  if (t.events > 0 && std::fabs(unit_load) <= SEPARATED * std::fabs(t.first_unit_load)) {
    reason = "the body has separated (the measured group carries no load)";
    return STOP;
  }
  lambda = next.front().lambda;
  const double load = lambda * unit_load;
  if (t.events == 0) t.first = load, t.lambda_first = lambda;
  if (load > t.peak) t.peak = load, t.lambda_peak = lambda;
  t.last = load;
  t.lambda_last = lambda;
  const std::vector<double> &u = lattice.u();
  bool reached = false;
  for (const auto &c : next) {
    const auto &l = lattice.links()[c.bond];
    const auto &da = lattice.disks()[l.a], &db = lattice.disks()[l.b];
    const double xm = 0.5 * (da.x + db.x + lambda * (u[3 * l.a] + u[3 * l.b]));
    const double ym = 0.5 * (da.y + db.y + lambda * (u[3 * l.a + 1] + u[3 * l.b + 1]));
    const double K = lambda * c.K1;
    packed.insert(packed.end(),
                  {(double) da.tag, (double) db.tag, K / fix->toughness(l.type), K, xm, ym,
                   (double) lattice.disks()[c.disk].tag, (double) lattice.disks()[c.other].tag,
                   lambda * lambda * lattice.released_unit(c.bond)});
    // a tip's advance: its ideal line, for the fix to keep
    BrittleTipLines::Line line{0.0, 0.0, 0.0, 0.0};
    const bool tip = lattice.advance_line(c.bond, line);
    packed.insert(packed.end(), {tip ? 1.0 : 0.0, line[0], line[1], line[2], line[3]});
    reached |= stop_reach[2] > 0.0 &&
        std::hypot(0.5 * (da.x + db.x) - stop_reach[0], 0.5 * (da.y + db.y) - stop_reach[1]) >
            stop_reach[2];
  }
  for (const auto &c : next) lattice.break_bond(c.bond);
  t.ruptures += (bigint) next.size();
  if (series)
    fmt::print(series, "{} {} {:.12g} {:.12g} {:.12g} {:.12g}\n", update->ntimestep + 1, t.ruptures,
               lambda, load, lambda * m.displacement, t.peak > 0.0 ? load / t.peak : 0.0);
  if (stop_ruptures > 0 && t.ruptures >= stop_ruptures) {
    reason = "stop ruptures";
    return LAST;
  }
  if (stop_drop > 0.0 && load < stop_drop * t.peak) {
    reason = fmt::format("stop drop (the load fell below {} of its peak)", stop_drop);
    return LAST;
  }
  if (reached) {
    reason = "stop reach (a rupture beyond the given distance)";
    return LAST;
  }
  return GO_ON;
}

/* ---------------------------------------------------------------------- */

void BrittleQuasistatic::command(int narg, char **arg)
{
  if (!domain->box_exist) BrittleHost::all(error, FLERR, "Brittle/quasistatic before the simulation box is defined");
  bond = BondBrittle::of(lmp);
  if (!bond) BrittleHost::all(error, FLERR, "Brittle/quasistatic requires bond_style brittle");
  parse(narg, arg);
  lmp->init();    // the bond style's state, the fix's settings and file, the dumps
  const double start = MPI_Wtime();

  std::unique_ptr<BrittleStaticLattice> lattice = gather();

  // every rank keeps its owned atoms' present configuration, and the disks'
  // atom-ID order of rank 0 (the order of the broadcast displacements)
  BrittleState state;
  state.bind(lmp);
  const int nlocal = atom->nlocal;
  std::vector<double> x0(3 * (size_t) nlocal);
  for (int i = 0; i < nlocal; i++) {
    x0[3 * i] = atom->x[i][0];
    x0[3 * i + 1] = atom->x[i][1];
    x0[3 * i + 2] = state.theta(i);
  }
  if (lattice && !lattice->system().gauges().empty()) {
    const int d = lattice->system().gauges().front();
    BrittleHost::warning(error, FLERR, 
                   "Brittle/quasistatic: the imposed displacements leave {} rigid motion(s) of the "
                   "lattice free; each is held at one disk (e.g. the {} of atom {}), which moves "
                   "the lattice rigidly and changes no force",
                   lattice->system().gauges().size(), d % 3 == 0 ? "x" : d % 3 == 1 ? "y" : "rotation",
                   lattice->disks()[d / 3].tag);
  }
  std::vector<tagint> tags;
  int ndisks = lattice ? (int) lattice->disks().size() : 0;
  bcast_from_busy_root(&ndisks, 1, MPI_INT, world);
  tags.resize(ndisks);
  if (lattice)
    for (int k = 0; k < ndisks; k++) tags[k] = lattice->disks()[k].tag;
  MPI_Bcast(tags.data(), ndisks, MPI_LMP_TAGINT, 0, world);
  std::vector<int> index_of(nlocal);
  for (int i = 0; i < nlocal; i++)
    index_of[i] = (int) (std::lower_bound(tags.begin(), tags.end(), atom->tag[i]) - tags.begin());

  // place every owned disk at lambda times the broadcast unit-load field
  std::vector<double> field(3 * (size_t) ndisks);
  auto place = [&](double lambda, bool ratios) {
    if (lattice) std::copy(lattice->u().begin(), lattice->u().end(), field.begin());
    MPI_Bcast(field.data(), 3 * ndisks, MPI_DOUBLE, 0, world);
    MPI_Bcast(&lambda, 1, MPI_DOUBLE, 0, world);
    std::vector<double> ratio(ndisks, 0.0);
    if (ratios) {
      if (lattice) ratio = lattice->ratios();
      MPI_Bcast(ratio.data(), ndisks, MPI_DOUBLE, 0, world);
    }
    state.bind(lmp);
    for (int i = 0; i < nlocal; i++) {
      const int k = index_of[i];
      atom->x[i][0] = x0[3 * i] + lambda * field[3 * k];
      atom->x[i][1] = x0[3 * i + 1] + lambda * field[3 * k + 1];
      state.set_theta(i, x0[3 * i + 2] + lambda * field[3 * k + 2]);
      if (ratios) fix->set_ratio(i, lambda * ratio[k]);
    }
  };

  const Measure m = measure_of(lattice.get());
  FILE *series = open_series(m);
  Tally t;
  std::string reason = "stop ruptures";
  // rank 0's part of a step; an error there stops every rank with its message
  auto on_root = [&](const std::function<int()> &work) {
    int status = GO_ON;
    std::string message;
    if (comm->me == 0) {
      try {
        status = work();
      } catch (const StaticSingular &e) {
        status = FAILED;
        message = fmt::format("{} near atom {}: a part of the lattice can move without deforming "
                              "it", e.what(), e.disk >= 0 ? lattice->disks()[e.disk].tag : 0);
      } catch (const std::exception &e) {
        status = FAILED;
        message = e.what();
      }
    }
    bcast_from_busy_root(&status, 1, MPI_INT, world);
    if (status == FAILED) {
      const std::string text = broadcast(message, world);
      BrittleHost::all(error, FLERR, "Brittle/quasistatic: at event {}: {}", t.events + 1, text);
    }
    return status;
  };
  // an event's dump frame shows the lattice after its ruptures, at its
  // critical load: the solve that finds the next event (or, at the end, one
  // more) gives it, so it is written then, before the next ruptures
  bool frame_due = false;
  double lambda = 0.0;
  int status = GO_ON;
  while (true) {
    std::vector<double> packed;
    const double lambda_before = lambda;
    status = on_root([&] { return next_event(*lattice, m, series, t, packed, lambda, reason); });
    if (frame_due || (status == STOP && dump_every > 0 && t.events > 0 && t.events % dump_every)) {
      place(lambda_before, true);
      output->write_dump(update->ntimestep);
      frame_due = false;
    }
    if (status == STOP) break;
    // every rank: the event's ruptures through the fix (flags, records, counters)
    int npacked = (int) packed.size();
    MPI_Bcast(&npacked, 1, MPI_INT, 0, world);
    packed.resize(npacked);
    MPI_Bcast(packed.data(), npacked, MPI_DOUBLE, 0, world);
    MPI_Bcast(&lambda, 1, MPI_DOUBLE, 0, world);
    if (t.events == 0 && npacked >= PACK) t.first_x = packed[4], t.first_y = packed[5];
    std::vector<FixBrittleBreak::Rupture> breaks;
    for (int q = 0; q < npacked; q += PACK) {
      const double *v = &packed[q];
      breaks.push_back({(tagint) v[0], (tagint) v[1], v[2], v[3], v[4], v[5], (tagint) v[6],
                        (tagint) v[7], v[8], false, {0.0, 0.0, 0.0, 0.0}, 0.0});
    }
    t.events++;
    update->ntimestep++;
    fix->break_bonds(breaks);
    for (int q = 0; q < npacked; q += PACK)
      if (packed[q + TIP_AT] != 0.0)
        fix->keep_tip_line((tagint) packed[q], (tagint) packed[q + 1], &packed[q + TIP_AT + 1]);
    frame_due = dump_every > 0 && (t.events % dump_every == 0 || status == LAST);
    if (comm->me == 0 && print_every > 0 && (t.events % print_every == 0 || t.events == 1))
      utils::logmesg(lmp,
                     "brittle/quasistatic: event {}: {} ruptures, lambda {:.8g}, load {:.8g} "
                     "(peak {:.8g}), {:.1f} s\n",
                     t.events, t.ruptures, lambda, t.last, t.peak, MPI_Wtime() - start);
    if (status == LAST) break;
  }
  if (series) fclose(series);
  // a stop condition ended it: solve once more after the last ruptures
  if (status == LAST && (frame_due || leave_loaded)) {
    on_root([&] {
      if (frame_due) lattice->next_ruptures();    // the ratios too
      else lattice->solve();
      return GO_ON;
    });
    if (frame_due) {
      place(lambda, true);
      output->write_dump(update->ntimestep);
    }
  }

  // the configuration left in the atoms: after the last ruptures, at their load
  double results[9] = {t.peak, t.lambda_peak, t.first, t.lambda_first, t.last, t.lambda_last,
                        (double) t.ruptures, t.first_x, t.first_y};
  MPI_Bcast(results, 9, MPI_DOUBLE, 0, world);
  const bigint ruptures = (bigint) results[6], events = t.events;
  if (leave_loaded && events > 0) {
    place(results[5], false);
    for (int i = 0; i < nlocal; i++) {
      atom->v[i][0] = atom->v[i][1] = atom->v[i][2] = 0.0;
      atom->omega[i][0] = atom->omega[i][1] = atom->omega[i][2] = 0.0;
    }
  } else {
    for (int i = 0; i < nlocal; i++) {
      atom->x[i][0] = x0[3 * i];
      atom->x[i][1] = x0[3 * i + 1];
      state.set_theta(i, x0[3 * i + 2]);
    }
  }
  fix->recount();

  set_variable(prefix + "_peak", results[0]);
  set_variable(prefix + "_lambda_peak", results[1]);
  set_variable(prefix + "_first", results[2]);
  set_variable(prefix + "_lambda_first", results[3]);
  set_variable(prefix + "_last", results[4]);
  set_variable(prefix + "_lambda_last", results[5]);
  set_variable(prefix + "_ruptures", (double) ruptures);
  set_variable(prefix + "_events", (double) events);
  set_variable(prefix + "_first_x", results[7]);
  set_variable(prefix + "_first_y", results[8]);
  const std::string why = broadcast(reason, world);
  if (comm->me == 0) {
    const auto &n = lattice->system().counters();
    utils::logmesg(lmp,
                   "brittle/quasistatic: {} events, {} ruptures; stopped: {}. Peak load {:.10g} "
                   "at lambda {:.10g}; first rupture at load {:.10g} (lambda {:.10g}). {} "
                   "factorisations ({}), {} column solves, {} solves, {} contact iterations, {} "
                   "load-free mechanisms held; "
                   "{:.2f} s (factorising {:.2f}, columns {:.2f}, solves {:.2f}, topology {:.2f})\n",
                   events, ruptures, why, results[0], results[1], results[2], results[3],
                   n.factorizations, StaticFactor::name(), n.column_solves, n.solves,
                   n.contact_iterations, n.mechanisms, MPI_Wtime() - start, n.seconds_factor,
                   n.seconds_columns,
                   n.seconds_solve, n.seconds_topology);
  }
}
