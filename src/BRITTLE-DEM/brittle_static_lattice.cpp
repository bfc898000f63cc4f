/* ----------------------------------------------------------------------
   BRITTLE-DEM: the gathered lattice of brittle/quasistatic
   (see brittle_static_lattice.h)
------------------------------------------------------------------------- */

#include "brittle_static_lattice.h"

#include "bond_brittle.h"
#include "brittle_disk_pairs.h"
#include "brittle_tip_rule.h"
#include "brittle_pair_criterion.h"
#include "brittle_state.h"
#include "fix_brittle_break.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace BrittleDEM;

namespace {
constexpr double TIE = 1e-12;         // rule all: load factors this close break together
constexpr double ROUNDOFF = 1e-10;    // K_tt against the first solve's largest: zero

BondSample sample(const BondBrittle::DiskBond &b)
{
  return {b.ex, b.ey, b.N, b.T, b.dn, b.dt};
}
}    // namespace

BrittleStaticLattice::BrittleStaticLattice(std::vector<Disk> disks, std::vector<Link> links,
                                           std::vector<double> imposed, BondBrittle *bond_,
                                           FixBrittleBreak *fix_,
                                           StaticSystem::Options options) :
    disk(std::move(disks)), link(std::move(links)), bond(bond_), fix(fix_)
{
  const int n = (int) disk.size(), nb = (int) link.size();
  std::vector<StaticBond> rows(nb);
  std::vector<double> xy(2 * n);
  for (int k = 0; k < n; k++) {
    xy[2 * k] = disk[k].x;
    xy[2 * k + 1] = disk[k].y;
  }
  for (int b = 0; b < nb; b++) {
    Link &l = link[b];
    l.angle = std::atan2(l.ey, l.ex);
    l.k = l.type > 0 ? bond->bond_stiffness(l.type, l.l0) : ContactStiffness{0.0, 0.0};
    StaticBond &s = rows[b];
    s.a = l.a;
    s.b = l.b;
    const bool broken = l.flags & BrittleState::BROKEN;
    const bool face = broken && (l.flags & BrittleState::FACE);
    for (int q = 0; q < 6; q++) {
      s.n[q] = face ? l.face_row[q] : l.line.n[q];
      s.t[q] = l.line.t[q];
    }
    s.kn = l.k.kn;
    s.kt = l.k.kt;
    if (!broken) s.kind = StaticBond::INTACT;
    else if (l.type <= 0 || (l.flags & (BrittleState::NO_CONTACT | BrittleState::DROPPED)))
      s.kind = StaticBond::OPEN;
    else
      s.kind = StaticBond::CONTACT;
  }
  in_group.assign(n, 0);
  for (int k = 0; k < n; k++) in_group[k] = (disk[k].mask & fix->groupbit) != 0;
  held = imposed;
  if (fix->pair_set() == PairSet::TRACK) {
    std::vector<int> ends(2 * nb);
    for (int b = 0; b < nb; b++) ends[2 * b] = link[b].a, ends[2 * b + 1] = link[b].b;
    tracker.reset(new CrackTracker(xy, ends));
  }
  sys.reset(new StaticSystem(n, std::move(rows), std::move(imposed), std::move(xy), options));
}

double BrittleStaticLattice::line_dn(int b) const
{
  const Link &l = link[b];
  double v = 0.0;
  for (int q = 0; q < 6; q++) v += l.line.n[q] * displacement[3 * (q < 3 ? l.a : l.b) + q % 3];
  return v;
}

double BrittleStaticLattice::line_dt(int b) const
{
  const Link &l = link[b];
  double v = 0.0;
  for (int q = 0; q < 6; q++) v += l.line.t[q] * displacement[3 * (q < 3 ? l.a : l.b) + q % 3];
  return v;
}

void BrittleStaticLattice::break_bond(int b)
{
  if (tracker) {
    const auto a = advancing.find(b);
    if (a != advancing.end()) tracker->store(b, a->second);
  }
  link[b].flags |= BrittleState::BROKEN | (fix->keeps_contact() ? 0 : BrittleState::NO_CONTACT);
  sys->break_bond(b, fix->keeps_contact());
}

void BrittleStaticLattice::keep_tip_lines(const BrittleTipLines &lines)
{
  if (!tracker || lines.empty()) return;
  for (size_t b = 0; b < link.size(); b++) {
    const BrittleTipLines::Line *v = lines.find(disk[link[b].a].tag, disk[link[b].b].tag);
    if (!v) continue;
    double mx, my;
    midpoint((int) b, mx, my);
    tracker->store((int) b, {mx + (*v)[0], my + (*v)[1], (*v)[2], (*v)[3]});
  }
}

bool BrittleStaticLattice::advance_line(int b, BrittleTipLines::Line &line) const
{
  const auto a = advancing.find(b);
  if (a == advancing.end()) return false;
  double mx, my;
  midpoint(b, mx, my);
  line = {a->second.px - mx, a->second.py - my, a->second.tx, a->second.ty};
  return true;
}

void BrittleStaticLattice::midpoint(int b, double &mx, double &my) const
{
  const Link &l = link[b];
  mx = 0.5 * (disk[l.a].x + disk[l.b].x);
  my = 0.5 * (disk[l.a].y + disk[l.b].y);
}

double BrittleStaticLattice::released_unit(int b) const
{
  const double kn = sys->normal_stiffness(b), kt = sys->tangential_stiffness(b);
  const double dn = line_dn(b), dt = line_dt(b);
  return rupture_release(kn * dn, kt * dt, dn, dt);
}

double BrittleStaticLattice::reaction(int bits, int c) const
{
  double sum = 0.0;
  for (size_t k = 0; k < disk.size(); k++)
    if (disk[k].mask & bits) sum += forces[3 * k + c];
  return sum;
}

/* ----------------------------------------------------------------------
   every pair of every disk in the fix's group, as fix brittle/break sees
   it: the bonds as the bond style presents them (seen_from), the pair
   selection and stress of the shared headers
------------------------------------------------------------------------- */

void BrittleStaticLattice::solve()
{
  displacement = sys->solve();
  forces = sys->nodal_forces();
}

/* ----------------------------------------------------------------------
   pairs track: every crack tip that can advance (brittle_tip_rule.h)
   reaches K_IC at K_eq; the ideal line of its advance is kept for the
   exit edge, should it break
------------------------------------------------------------------------- */

void BrittleStaticLattice::track_tips(std::vector<Critical> &found, double &top)
{
  advancing.clear();
  const auto &tri = tracker->triangles();
  auto material = [&](int t) {
    int type = 0;
    for (int e : tri[t].e) type = std::max(type, link[e].type);
    return TipMaterial{bond->youngs_modulus(type), bond->poisson_ratio(type), 2.0 * disk[tri[t].v[0]].radius};
  };
  for (const TipAdvance &a : evaluate_tips(*tracker, displacement, fix->tip_domain(), material)) {
    const int exit = a.advance.exit;
    if (exit < 0 || a.kink.K_eq <= 0.0) continue;
    advancing[exit] = a.advance.line;
    const double kic = fix->material_toughness(link[exit].type);
    found.push_back({kic / a.kink.K_eq, a.kink.K_eq, exit, link[exit].a, link[exit].b});
    top = std::max(top, a.kink.K_eq);
  }
}

/* ----------------------------------------------------------------------
   pairs track: the tips of the present cracks, and the disks within r_in
   of one: they lie in its singular field, which the tip's K governs, so
   their pairs do not also nucleate a crack there
------------------------------------------------------------------------- */

void BrittleStaticLattice::find_tips()
{
  std::vector<char> broken(link.size());
  for (size_t b = 0; b < link.size(); b++)
    broken[b] = link[b].type <= 0 || (link[b].flags & BrittleState::BROKEN);
  tracker->update(broken);
  const int n = (int) disk.size();
  const double r_in = fix->tip_domain().r_in;
  const auto &tri = tracker->triangles();
  near_tip.assign(n, 0);
  for (int t = 0; t < (int) tri.size(); t++) {
    if (tracker->broken_edges(t) != 1) continue;
    const CrackTracker::Line l = tracker->line_at(t);
    const double r = r_in * 2.0 * disk[tri[t].v[0]].radius;
    for (int k = 0; k < n; k++)
      if (std::hypot(disk[k].x - l.px, disk[k].y - l.py) < r) near_tip[k] = 1;
  }
}

std::vector<BrittleStaticLattice::Critical> BrittleStaticLattice::next_ruptures()
{
  solve();
  const int n = (int) disk.size();
  ratio_unit.assign(n, 0.0);
  std::vector<Critical> found;
  double top = 0.0;
  std::vector<BondBrittle::DiskBond> mine;
  std::vector<int> which;
  const bool track = tracker != nullptr;
  const PairSet set = track ? PairSet::INTACT : fix->pair_set();
  if (track) find_tips();
  for (int k = 0; k < n; k++) {
    if (!in_group[k] || sys->dropped_disk(k)) continue;
    if (track && near_tip[k]) continue;
    mine.clear();
    which.clear();
    int nmine = 0;
    const int *around = sys->bonds_of(k, nmine);
    for (int q = 0; q < nmine; q++) {
      const int b = around[q];
      const Link &l = link[b];
      if (l.type <= 0) continue;    // dropped from the topology: not a bond of the disk
      BondBrittle::BondResponse r;
      r.l0 = l.l0;
      r.k.l = l.l0;
      r.k.ex = l.ex;
      r.k.ey = l.ey;
      r.k.angle = l.angle;
      r.k.dn = line_dn(b);
      r.k.dt = line_dt(b);
      r.c = l.k;
      r.broken = l.flags & BrittleState::BROKEN;
      r.face = r.broken && (l.flags & BrittleState::FACE);
      r.f.nx = l.face_nx;
      r.f.ny = l.face_ny;
      r.f.lever = l.face_lever;
      r.f.g = r.face ? sys->normal(b) : 0.0;
      r.open = r.broken && !sys->contact_closed(b);
      const bool k_first = l.a == k;
      mine.push_back(bond->seen_from(k_first ? l.b : l.a, l.type, r, k_first));
      which.push_back(b);
    }
    const double d = 2.0 * disk[k].radius;
    auto tag_of = [&](int q) { return disk[mine[q].partner].tag; };
    // the pair constants, reused while the bond type and thickness hold
    PairConstants pc{};
    int cached_type = -1;
    double cached_h = -1.0;
    auto sample_of = [&](int q) { return sample(mine[q]); };
    auto constants_of = [&](int c) -> const PairConstants & {
      const BondBrittle::DiskBond &bc = mine[c];
      if (bc.type != cached_type || bc.h != cached_h) {
        pc = pair_constants(d, bc.h, bond->youngs_modulus(bc.type), bond->poisson_ratio(bc.type));
        cached_type = bc.type;
        cached_h = bc.h;
      }
      return pc;
    };
    for_each_pair_stress(mine.data(), (int) mine.size(), set, tag_of, sample_of,
                         constants_of, [&](int i, int j, int c, int o, const PairStress &p) {
                           // pairs track: a pair of a triangle a crack has
                           // entered belongs to the tip rule
                           if (track) {
                             const int t = tracker->triangle_of(k, mine[i].partner, mine[j].partner);
                             if (t >= 0 && tracker->broken_edges(t) > 0) return;
                           }
                           const double K1 = p.K_tt;
                           const double kic = fix->toughness(mine[c].type);
                           ratio_unit[k] = std::max(ratio_unit[k], K1 / kic);
                           if (K1 > 0.0) found.push_back({kic / K1, K1, which[c], k, mine[o].partner});
                           top = std::max(top, K1);
                  });
  }
  if (track) track_tips(found, top);
  // a K_tt this far below the first solve's largest is round-off: a body
  // cut through, or unloaded, has no pair in tension
  if (k_scale == 0.0) k_scale = top;
  found.erase(std::remove_if(found.begin(), found.end(),
                             [&](const Critical &c) { return c.K1 <= ROUNDOFF * k_scale; }),
              found.end());
  if (found.empty()) return found;

  // the smallest load factor; ties to the smaller bond IDs, then disk
  auto before = [&](const Critical &p, const Critical &q) {
    if (p.lambda != q.lambda) return p.lambda < q.lambda;
    const auto kp = std::make_pair(disk[link[p.bond].a].tag, disk[link[p.bond].b].tag);
    const auto kq = std::make_pair(disk[link[q.bond].a].tag, disk[link[q.bond].b].tag);
    if (kp != kq) return kp < kq;
    return disk[p.disk].tag < disk[q.disk].tag;
  };
  double lowest = found.front().lambda;
  for (const Critical &c : found) lowest = std::min(lowest, c.lambda);
  // rule all: every bond whose pair reaches K_IC at that load, once each;
  // rule worst: the first of them
  std::vector<Critical> now;
  for (const Critical &c : found)
    if (c.lambda <= lowest * (1.0 + TIE)) now.push_back(c);
  std::sort(now.begin(), now.end(), before);
  if (fix->breaks_worst_only()) {
    // only exact ties compete with the lowest
    now.erase(std::remove_if(now.begin(), now.end(),
                             [&](const Critical &c) { return c.lambda != lowest; }),
              now.end());
    now.resize(1);
    return now;
  }
  std::vector<char> taken(link.size(), 0);
  std::vector<Critical> once;
  for (const Critical &c : now)
    if (!taken[c.bond]) {
      taken[c.bond] = 1;
      once.push_back(c);
    }
  now.swap(once);
  return now;
}
