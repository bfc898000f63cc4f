/* ----------------------------------------------------------------------
   BRITTLE-DEM: pairs track in a run (see brittle_tip_track.h)
------------------------------------------------------------------------- */

#include "brittle_tip_track.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_state.h"
#include "comm.h"
#include "domain.h"
#include "fix.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace BrittleDEM;

namespace {
// a pre-crack's line is fitted to the last 64 triangles it crossed
// (brittle_crack_tracker.cpp), whose centroids are d / sqrt(3) apart
constexpr double FIT_REACH = 64.0 / 1.7320508075688772 + 1.0;
}    // namespace

BrittleTipTrack::BrittleTipTrack(LAMMPS *lmp, const TipDomainSize &domain) : Pointers(lmp), size(domain) {}

double BrittleTipTrack::ghost_cutoff(double d) const
{
  // the integral reads triangles with centroids within r_out + d of the
  // ideal point, which lies within a triangle of the owned disk
  return d * (std::max(size.r_out + 2.0, FIT_REACH) + 1.0);
}

void BrittleTipTrack::fill_owned(const BrittleState &state, double **reference)
{
  const int nlocal = atom->nlocal, nmax = atom->nmax;
  ref.resize(2 * (size_t) nmax);
  disp.resize(3 * (size_t) nmax);
  slots.resize(3 * (size_t) nslots * nmax);
  double **x = atom->x;
  for (int i = 0; i < nlocal; i++) {
    double xu[3];
    domain->unmap(x[i], atom->image[i], xu);
    for (int c = 0; c < 2; c++) {
      ref[2 * i + c] = reference[i][c];
      disp[3 * i + c] = xu[c] - reference[i][c];
    }
    for (int s = 0; s < nslots; s++) {
      double *v = &slots[3 * ((size_t) nslots * i + s)];
      const tagint p = state.partner(i, s);
      int type = 0;
      for (int m = 0; m < atom->num_bond[i] && p > 0; m++)
        if (atom->bond_atom[i][m] == p) type = atom->bond_type[i][m];
      v[0] = (double) p;
      v[1] = (double) state.flags(i, s);
      v[2] = (double) type;
    }
  }
}

int BrittleTipTrack::pack_forward(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double dx = 0.0, dy = 0.0;
  if (pbc_flag) {
    dx = pbc[0] * domain->xprd;
    dy = pbc[1] * domain->yprd;
    if (domain->triclinic) {
      dx += pbc[5] * domain->xy + pbc[4] * domain->xz;
      dy += pbc[3] * domain->yz;
    }
  }
  int m = 0;
  for (int q = 0; q < n; q++) {
    const int j = list[q];
    buf[m++] = ref[2 * j] + dx;
    buf[m++] = ref[2 * j + 1] + dy;
    buf[m++] = disp[3 * j];
    buf[m++] = disp[3 * j + 1];
    for (int c = 0; c < 3 * nslots; c++) buf[m++] = slots[3 * (size_t) nslots * j + c];
  }
  return m;
}

void BrittleTipTrack::unpack_forward(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < 2; c++) ref[2 * i + c] = buf[m++];
    for (int c = 0; c < 2; c++) disp[3 * i + c] = buf[m++];
    for (int c = 0; c < 3 * nslots; c++) slots[3 * (size_t) nslots * i + c] = buf[m++];
  }
}

/* ----------------------------------------------------------------------
   the tracker over the owned and ghost disks at their reference
   positions, with every bond both of whose ends are here
------------------------------------------------------------------------- */

void BrittleTipTrack::build()
{
  const int nall = atom->nlocal + atom->nghost;
  const double *radius = atom->radius;
  double **x = atom->x;
  std::vector<double> xy(ref.begin(), ref.begin() + 2 * (size_t) nall);
  links.clear();
  link_of.clear();
  std::map<std::pair<int, int>, int> index;
  std::vector<int> ends;
  for (int i = 0; i < nall; i++)
    for (int s = 0; s < nslots; s++) {
      const double *v = &slots[3 * ((size_t) nslots * i + s)];
      const tagint p = (tagint) v[0];
      if (p <= 0) continue;
      int j = atom->map(p);
      if (j < 0) continue;
      j = domain->closest_image(i, j);
      // a partner beyond the ghosts leaves only a far image: no bond here
      const double reach = 2.0 * (radius[i] + radius[j]);
      if (std::hypot(x[i][0] - x[j][0], x[i][1] - x[j][1]) > reach) continue;
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      const auto found = index.find(key);
      if (found != index.end()) {
        Link &l = links[found->second];
        if (l.j == i && l.sj < 0) l.sj = s;
        continue;
      }
      index[key] = (int) links.size();
      links.push_back({i, s, j, -1, (int) v[2]});
      ends.push_back(i);
      ends.push_back(j);
    }
  const tagint *tag = atom->tag;
  for (int b = 0; b < (int) links.size(); b++) {
    const tagint ta = tag[links[b].i], tb = tag[links[b].j];
    link_of.insert({BrittleTipLines::key(ta, tb), b});
  }
  tracker.reset(new CrackTracker(xy, ends));
  for (const auto &l : lines.all()) {
    const auto range = link_of.equal_range(l.first);
    for (auto it = range.first; it != range.second; ++it) store_line(it->second);
  }
  built_at = neighbor->ncalls;
  built_nall = nall;
}

bool BrittleTipTrack::broken(int s_index, int atom_index) const
{
  if (s_index < 0) return false;
  const double *v = &slots[3 * ((size_t) nslots * atom_index + s_index)];
  return ((int) v[1] & BrittleState::BROKEN) != 0;
}

void BrittleTipTrack::prepare(Fix *fix, const BrittleState &state, double **reference)
{
  nslots = state.nslots;
  fill_owned(state, reference);
  comm->forward_comm_fix(fix);
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  bool fresh = false;
  if (!tracker || built_at != neighbor->ncalls || built_nall != nall) {
    build();
    fresh = true;
  }

  // broken: either copy's flag, or turned off (type 0), as the static solver's
  std::vector<char> br(links.size(), 0);
  for (size_t b = 0; b < links.size(); b++) {
    const Link &l = links[b];
    br[b] = l.type <= 0 || broken(l.si, l.i) || broken(l.sj, l.j);
  }
  if (!fresh && br == last_broken) return;    // the tips are where they were
  last_broken = br;
  cache.clear();
  touched.assign(nall, 0);
  for (size_t b = 0; b < links.size(); b++)
    if (br[b]) touched[links[b].i] = touched[links[b].j] = 1;
  tracker->update(br);

  near.assign(nlocal, 0);
  const auto &tri = tracker->triangles();
  for (int t = 0; t < (int) tri.size(); t++) {
    if (tracker->broken_edges(t) != 1) continue;
    const CrackTracker::Line l = tracker->line_at(t);
    const double r = size.r_in * 2.0 * atom->radius[tri[t].v[0]];
    for (int k = 0; k < nlocal; k++)
      if (std::hypot(ref[2 * k] - l.px, ref[2 * k + 1] - l.py) < r) near[k] = 1;
  }
}

bool BrittleTipTrack::entered(int k, int i, int j) const
{
  // the pair's bonds k-i and k-j are intact: only i-j can be broken
  if (!touched[i] || !touched[j]) return false;
  const int t = tracker->triangle_of(k, i, j);
  return t >= 0 && tracker->broken_edges(t) > 0;
}

std::vector<BrittleTipTrack::Advance> BrittleTipTrack::tips() const
{
  const BondBrittle *bond = BondBrittle::of(lmp);
  const tagint *tag = atom->tag;
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const auto &tri = tracker->triangles();
  auto material = [&](int t) {
    int type = 0;
    for (int e : tri[t].e) type = std::max(type, links[e].type);
    return TipMaterial{bond->youngs_modulus(type), bond->poisson_ratio(type), 2.0 * atom->radius[tri[t].v[0]]};
  };
  // a tip belongs to the rank that owns its smallest-ID disk
  auto mine = [&](int t) {
    int lowest = tri[t].v[0];
    for (int v : tri[t].v)
      if (tag[v] < tag[lowest]) lowest = v;
    return lowest < nlocal;
  };
  std::vector<Advance> out;
  for (const TipAdvance &a : evaluate_tips(*tracker, disp, size, material, mine, &cache)) {
    const int exit = a.advance.exit;
    if (exit < 0 || a.kink.K_eq <= 0.0) continue;
    const Link &l = links[exit];
    const CrackTracker::Triangle &t = tri[a.triangle];
    int opposite = t.v[0];
    for (int v : t.v)
      if (v != l.i && v != l.j) opposite = v;
    const double mx = 0.5 * (ref[2 * l.i] + ref[2 * l.j]), my = 0.5 * (ref[2 * l.i + 1] + ref[2 * l.j + 1]);
    const CrackTracker::Line &n = a.advance.line;
    out.push_back({std::min(tag[l.i], tag[l.j]), std::max(tag[l.i], tag[l.j]), tag[opposite], a.kink.K_eq,
                   l.type, 0.5 * (x[l.i][0] + x[l.j][0]), 0.5 * (x[l.i][1] + x[l.j][1]),
                   {n.px - mx, n.py - my, n.tx, n.ty}});
  }
  return out;
}

void BrittleTipTrack::store_line(int link)
{
  const Link &l = links[link];
  const tagint ta = atom->tag[l.i], tb = atom->tag[l.j];
  const BrittleTipLines::Line *found = lines.find(ta, tb);
  if (!found) return;
  const BrittleTipLines::Line &v = *found;
  const double mx = 0.5 * (ref[2 * l.i] + ref[2 * l.j]), my = 0.5 * (ref[2 * l.i + 1] + ref[2 * l.j + 1]);
  tracker->store(link, {mx + v[0], my + v[1], v[2], v[3]});
}

void BrittleTipTrack::keep_line(tagint a, tagint b, const double line[4])
{
  lines.keep(a, b, {line[0], line[1], line[2], line[3]});
  if (!tracker) return;
  cache.clear();
  const auto range = link_of.equal_range(BrittleTipLines::key(a, b));
  for (auto it = range.first; it != range.second; ++it) store_line(it->second);
}

void BrittleTipTrack::add_missing_lines(const BrittleTipLines &from)
{
  const int before = lines.size();
  lines.add_missing(from);
  if (lines.size() != before) tracker.reset();    // the next prepare stores them
}

void BrittleTipTrack::restore_lines(const double *v, int nlines)
{
  lines.unpack(v, nlines);
  tracker.reset();
}
