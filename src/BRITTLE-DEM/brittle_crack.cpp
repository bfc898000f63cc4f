/* ----------------------------------------------------------------------
   BRITTLE-DEM: brittle/crack x1 y1 x2 y2 [contact yes|no|face]
   (distance units of the box). Bonds need their reference state: issue
   it after a "run 0".
------------------------------------------------------------------------- */

#include "brittle_crack.h"

#include "atom.h"
#include "brittle_tip_lines.h"
#include "bond_brittle.h"
#include "brittle_state.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "force.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

namespace {
constexpr int MAX_IMAGES = 100;    // periodic box lengths a segment may span

// do the open segments p1-p2 and q1-q2 cross?
bool segments_cross(const double *p1, const double *p2, const double *q1, const double *q2)
{
  auto side = [](const double *a, const double *b, const double *c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  const double d1 = side(q1, q2, p1), d2 = side(q1, q2, p2);
  const double d3 = side(p1, p2, q1), d4 = side(p1, p2, q2);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// does any periodic image of the bond p -> p + r cross q1-q2? The two
// owned copies of a bond across a periodic boundary see different images
// of it, but the same set of images, so they decide alike. at: the start
// of the first image that crosses.
bool image_crosses(const double *p, const double *r, const double *q1, const double *q2,
                   const Domain *domain, double *at)
{
  const int *periodic = domain->periodicity;
  const double prd[2] = {domain->xprd, domain->yprd};
  int lo[2] = {0, 0}, hi[2] = {0, 0};
  for (int d = 0; d < 2; d++) {
    if (!periodic[d]) continue;
    // the shifts that bring the bond's extent over the segment's
    const double bmin = std::min(p[d], p[d] + r[d]), bmax = std::max(p[d], p[d] + r[d]);
    lo[d] = (int) std::floor((std::min(q1[d], q2[d]) - bmax) / prd[d]);
    hi[d] = (int) std::ceil((std::max(q1[d], q2[d]) - bmin) / prd[d]);
  }
  for (int a = lo[0]; a <= hi[0]; a++)
    for (int b = lo[1]; b <= hi[1]; b++) {
      const double p1[2] = {p[0] + a * prd[0], p[1] + b * prd[1]};
      const double p2[2] = {p1[0] + r[0], p1[1] + r[1]};
      if (!segments_cross(p1, p2, q1, q2)) continue;
      at[0] = p1[0];
      at[1] = p1[1];
      return true;
    }
  return false;
}

// The bond a cut crosses nearest each end of the segment, for pairs track:
// the crack's tip there is the end itself (brittle_tip_lines.h). Per end:
// the crossing's place along the segment (0 at q1, 1 at q2), the bond's
// atom IDs and its midpoint (the crossing image's).
struct EndBond {
  double s = -1.0, a = 0.0, b = 0.0, mx = 0.0, my = 0.0, length = 0.0;
  static constexpr int SIZE = 6;
  bool nearer(const EndBond &o, bool toward_q2) const
  {
    if (o.s < 0.0) return true;
    if (s != o.s) return toward_q2 ? s > o.s : s < o.s;
    return a != o.a ? a < o.a : b < o.b;
  }
};

// An end of the segment that lies in the lattice (within a bond length of
// the midpoint of the bond cut nearest it, so in that bond's triangle
// beyond the cut) is a crack tip: its line is kept with the bond for pairs
// track, the same on every rank.
void keep_tip_lines(LAMMPS *lmp, BondBrittle *bond, const EndBond *own, const double *q1, const double *q2)
{
  const Comm *comm = lmp->comm;
  const int n = EndBond::SIZE;
  std::vector<double> send(2 * n), all(2 * n * (size_t) comm->nprocs);
  for (int end = 0; end < 2; end++) {
    const EndBond &e = own[end];
    const double v[EndBond::SIZE] = {e.s, e.a, e.b, e.mx, e.my, e.length};
    std::copy(v, v + n, send.begin() + end * n);
  }
  MPI_Allgather(send.data(), 2 * n, MPI_DOUBLE, all.data(), 2 * n, MPI_DOUBLE, lmp->world);
  const double len = std::hypot(q2[0] - q1[0], q2[1] - q1[1]);
  for (int end = 0; end < 2; end++) {
    EndBond best;
    for (int p = 0; p < comm->nprocs; p++) {
      const double *v = &all[(size_t) (2 * p + end) * n];
      EndBond e;
      e.s = v[0], e.a = v[1], e.b = v[2], e.mx = v[3], e.my = v[4], e.length = v[5];
      if (e.s >= 0.0 && e.nearer(best, end == 1)) best = e;
    }
    if (best.s < 0.0) continue;
    const double *q = end ? q2 : q1, *other = end ? q1 : q2;
    if (std::hypot(q[0] - best.mx, q[1] - best.my) >= best.length) continue;    // beyond the lattice
    const tagint a = (tagint) best.a, b = (tagint) best.b;
    bond->precrack_tips().keep(a, b, {q[0] - best.mx, q[1] - best.my, (q[0] - other[0]) / len,
                                      (q[1] - other[1]) / len});
    if (comm->me == 0)
      utils::logmesg(lmp, "brittle/crack: crack tip at ({} {}), beyond bond {}-{}: its line kept for "
                          "fix brittle/break pairs track\n", q[0], q[1], a, b);
  }
}

}    // namespace

void BrittleCrack::command(int narg, char **arg)
{
  if (narg != 4 && narg != 6)
    BrittleHost::all(error, FLERR, "Illegal brittle/crack command: expected 'brittle/crack x1 y1 x2 y2 "
                      "[contact yes|no|face]'");
  auto *bond = BondBrittle::of(lmp);
  if (!bond) BrittleHost::all(error, FLERR, "Brittle/crack requires bond_style brittle");
  if (!domain->box_exist) BrittleHost::all(error, FLERR, "Brittle/crack before the simulation box is defined");
  const double q1[2] = {utils::numeric(FLERR, arg[0], false, lmp),
                        utils::numeric(FLERR, arg[1], false, lmp)};
  const double q2[2] = {utils::numeric(FLERR, arg[2], false, lmp),
                        utils::numeric(FLERR, arg[3], false, lmp)};
  int flags = BrittleState::BROKEN;
  bool face = false;
  if (narg == 6) {
    if (strcmp(arg[4], "contact") != 0)
      BrittleHost::all(error, FLERR, "Brittle/crack: unknown keyword {}", arg[4]);
    if (strcmp(arg[5], "no") == 0) flags |= BrittleState::NO_CONTACT;
    else if (strcmp(arg[5], "face") == 0) face = true;
    else if (strcmp(arg[5], "yes") != 0)
      BrittleHost::all(error, FLERR, "Brittle/crack: contact must be yes, no or face, got {}", arg[5]);
  }
  for (double v : {q1[0], q1[1], q2[0], q2[1]})
    if (!std::isfinite(v)) BrittleHost::all(error, FLERR, "Brittle/crack: segment coordinate {} is not finite", v);
  // periodic images of a bond are tried over the segment's extent: keep it sane
  const double prd[2] = {domain->xprd, domain->yprd};
  for (int d = 0; d < 2; d++)
    if (domain->periodicity[d] && std::fabs(q2[d] - q1[d]) > MAX_IMAGES * prd[d])
      BrittleHost::all(error, FLERR, "Brittle/crack: the segment spans {:.3g} periodic box lengths along {}, "
                        "more than {}", std::fabs(q2[d] - q1[d]) / prd[d], d ? 'y' : 'x', MAX_IMAGES);
  // the unit normal of the segment, for contact face
  const double len = std::hypot(q2[0] - q1[0], q2[1] - q1[1]);
  if (len <= 0.0) BrittleHost::all(error, FLERR, "Brittle/crack: the segment has zero length");
  const double nx = -(q2[1] - q1[1]) / len, ny = (q2[0] - q1[0]) / len;

  // every owned end flags its own copy of the bond's state
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  double **x = atom->x;
  std::vector<BondBrittle::DiskBond> bonds(std::max(atom->bond_per_atom, 1));
  double counts[2] = {0.0, 0.0};    // bonds cut (once each), bonds without a reference state
  EndBond ends[2];                  // this rank's bonds nearest q1 and q2
  for (int k = 0; k < nlocal; k++) {
    const int n = bond->disk_bonds(k, bonds.data(), (int) bonds.size());
    int nbonds = 0;
    for (int m = 0; m < atom->num_bond[k]; m++) nbonds += atom->bond_type[k][m] > 0;
    counts[1] += nbonds - n;
    for (int q = 0; q < n; q++) {
      const int b = bonds[q].partner;
      const double r[2] = {x[b][0] - x[k][0], x[b][1] - x[k][1]};
      double p1[2];
      if (!image_crosses(x[k], r, q1, q2, domain, p1)) continue;
      if (face) bond->cut_face(k, b, nx, ny);
      else bond->flag_bond(k, tag[b], flags);
      if (tag[k] < tag[b]) counts[0] += 1.0;
      // where along the segment it crosses: q1 + s (q2 - q1) = p1 + t r
      const double cross = (q2[0] - q1[0]) * r[1] - (q2[1] - q1[1]) * r[0];
      EndBond e;
      e.s = ((p1[0] - q1[0]) * r[1] - (p1[1] - q1[1]) * r[0]) / cross;
      e.a = (double) std::min(tag[k], tag[b]);
      e.b = (double) std::max(tag[k], tag[b]);
      e.mx = p1[0] + 0.5 * r[0];
      e.my = p1[1] + 0.5 * r[1];
      e.length = std::hypot(r[0], r[1]);
      for (int end = 0; end < 2; end++)
        if (e.nearer(ends[end], end == 1)) ends[end] = e;
    }
  }
  keep_tip_lines(lmp, bond, ends, q1, q2);
  double all[2];
  MPI_Allreduce(counts, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (all[1] > 0.0)
    BrittleHost::all(error, FLERR, "Brittle/crack: {} bonds have no reference state yet: issue 'run 0' first",
               (bigint) all[1]);
  if (comm->me == 0)
    utils::logmesg(lmp, "brittle/crack: {} bonds cut by ({} {})-({} {})\n", (bigint) all[0], q1[0],
                   q1[1], q2[0], q2[1]);
}
