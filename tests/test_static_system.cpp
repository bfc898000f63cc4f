// The linear statics of the quasi-static solver (brittle_static_system.h)
// against exact answers: the patch test of a homogeneous strain, a pair of
// disks, the Woodbury updates against a fresh factorisation, compression-
// only contacts, and the removal of mechanisms.
#include "brittle_contact_law.h"
#include "brittle_static_system.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using namespace BrittleDEM;

namespace {
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double KN = 1.0e4, KT = 5.0e3;

struct Lattice {
  std::vector<double> xy;
  std::vector<StaticBond> bonds;
  int n() const { return (int) xy.size() / 2; }
};

// a hexagonal patch of nx by ny disks, d = length, bonds between neighbours
Lattice hex_patch(int nx, int ny, double kt = KT, double length = 1.0, double stiffness = 1.0)
{
  Lattice L;
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      L.xy.push_back(length * (i + 0.5 * (j % 2)));
      L.xy.push_back(length * j * SQRT3 / 2);
    }
  for (int a = 0; a < L.n(); a++)
    for (int b = a + 1; b < L.n(); b++) {
      const double rx = L.xy[2 * b] - L.xy[2 * a], ry = L.xy[2 * b + 1] - L.xy[2 * a + 1];
      const double l = std::hypot(rx, ry);
      if (l > 1.1 * length) continue;
      StaticBond s;
      s.a = a;
      s.b = b;
      const LinearRows rows = linear_rows(rx / l, ry / l, l);
      for (int q = 0; q < 6; q++) s.n[q] = rows.n[q], s.t[q] = rows.t[q];
      s.kn = KN * stiffness;
      s.kt = kt * stiffness;
      L.bonds.push_back(s);
    }
  return L;
}

double max_abs(const std::vector<double> &v)
{
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// the top row pulled by 1 in y, the bottom row held in y, one disk in x
std::vector<double> pulled(const Lattice &L, int nx, int ny, double pull = 1.0)
{
  std::vector<double> imposed(3 * L.n(), NaN);
  for (int i = 0; i < nx; i++) {
    imposed[3 * i + 1] = 0.0;
    imposed[3 * ((ny - 1) * nx + i) + 1] = pull;
  }
  imposed[0] = 0.0;
  return imposed;
}
}    // namespace

// a homogeneous strain E and rotation w imposed on the outer ring: every
// interior disk follows the affine field and turns by w (MODEL.md 2: the
// lattice is in equilibrium under a homogeneous strain)
TEST(StaticSystem, PatchTestGivesTheAffineField)
{
  const int nx = 9, ny = 9;
  Lattice L = hex_patch(nx, ny);
  const double E[2][2] = {{1.3e-3, 0.4e-3}, {0.4e-3, -0.7e-3}}, w = 2e-4;
  std::vector<double> imposed(3 * L.n(), NaN);
  auto affine = [&](int k, int c) {
    const double x = L.xy[2 * k], y = L.xy[2 * k + 1];
    return c == 0 ? E[0][0] * x + E[0][1] * y - w * y : E[1][0] * x + E[1][1] * y + w * x;
  };
  for (int k = 0; k < L.n(); k++) {
    const int i = k % nx, j = k / nx;
    if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) {
      for (int c = 0; c < 2; c++) imposed[3 * k + c] = affine(k, c);
      imposed[3 * k + 2] = w;
    }
  }
  StaticSystem sys(L.n(), L.bonds, imposed, L.xy);
  const std::vector<double> &u = sys.solve();
  double err = 0.0;
  for (int k = 0; k < L.n(); k++) {
    for (int c = 0; c < 2; c++) err = std::max(err, std::fabs(u[3 * k + c] - affine(k, c)));
    err = std::max(err, std::fabs(u[3 * k + 2] - w));
  }
  std::printf("patch test, %d disks (%s): largest error of u and theta %.2e (strain 1e-3)\n", L.n(),
              StaticFactor::name(), err);
  EXPECT_LT(err, 1e-13);
}

// two disks, one held, the other pulled by delta: the bond stretches by
// delta and the pull takes kn delta
TEST(StaticSystem, PulledPairCarriesKnTimesTheStretch)
{
  Lattice L = hex_patch(2, 1);
  std::vector<double> imposed = {0.0, 0.0, 0.0, 0.01, 0.0, 0.0};
  StaticSystem sys(L.n(), L.bonds, imposed, L.xy);
  sys.solve();
  const std::vector<double> f = sys.nodal_forces();
  EXPECT_NEAR(sys.normal(0), 0.01, 1e-15);
  EXPECT_NEAR(f[3], KN * 0.01, 1e-10);
  EXPECT_NEAR(f[0], -KN * 0.01, 1e-10);
}

// bonds broken one at a time (low-rank updates, with refactorisations
// forced by a small column limit) against a system built with them open
TEST(StaticSystem, UpdatesMatchAFreshFactorisation)
{
  const int nx = 12, ny = 14;
  const Lattice L = hex_patch(nx, ny);
  const std::vector<double> imposed = pulled(L, nx, ny);
  std::mt19937 gen(3);
  std::uniform_int_distribution<int> pick(0, (int) L.bonds.size() - 1);
  for (int limit : {400, 7}) {
    StaticSystem::Options opt;
    opt.max_columns = limit;
    StaticSystem grown(L.n(), L.bonds, imposed, L.xy, opt);
    std::vector<StaticBond> open = L.bonds;
    double worst = 0.0;
    for (int r = 0; r < 40; r++) {
      const int b = pick(gen);
      grown.break_bond(b, false);
      open[b].kind = StaticBond::OPEN;
      const std::vector<double> &u = grown.solve();
      StaticSystem fresh(L.n(), open, imposed, L.xy);
      const std::vector<double> &v = fresh.solve();
      double d = 0.0;
      for (size_t q = 0; q < u.size(); q++) d = std::max(d, std::fabs(u[q] - v[q]));
      worst = std::max(worst, d / max_abs(v));
    }
    std::printf("40 ruptures, column limit %d: %ld factorisations, largest difference from a fresh "
                "factorisation %.2e of max |u|\n",
                limit, grown.counters().factorizations, worst);
    EXPECT_LT(worst, 1e-11);
    if (limit == 7) {
      EXPECT_GT(grown.counters().factorizations, 3);
    }
  }
}

// a broken row in compression closes (the contact pushes with kn along the
// bond, no shear) and opens in tension
TEST(StaticSystem, ContactsCloseInCompressionAndOpenInTension)
{
  const int nx = 10, ny = 12;
  const Lattice L = hex_patch(nx, ny);
  for (double pull : {-1.0, 1.0}) {
    std::vector<StaticBond> cut = L.bonds, reference = L.bonds;
    int ncut = 0;
    for (size_t b = 0; b < cut.size(); b++) {
      const double ya = L.xy[2 * cut[b].a + 1], yb = L.xy[2 * cut[b].b + 1];
      if ((ya - 5.0) * (yb - 5.0) < 0.0) {
        cut[b].kind = StaticBond::CONTACT;
        if (pull < 0) reference[b].kt = 0.0;    // closed: kn only
        else reference[b].kind = StaticBond::OPEN;
        ncut++;
      }
    }
    StaticSystem with_contacts(L.n(), cut, pulled(L, nx, ny, pull), L.xy);
    StaticSystem expected(L.n(), reference, pulled(L, nx, ny, pull), L.xy);
    const std::vector<double> &u = with_contacts.solve(), &v = expected.solve();
    double d = 0.0;
    for (size_t q = 0; q < u.size(); q++) d = std::max(d, std::fabs(u[q] - v[q]));
    int closed = 0;
    for (int b = 0; b < with_contacts.nbonds(); b++) closed += with_contacts.contact_closed(b);
    std::printf("%s: %d of %d cut bonds closed, %ld contact iterations, difference %.2e\n",
                pull < 0 ? "compression" : "tension", closed, ncut,
                with_contacts.counters().contact_iterations, d / max_abs(v));
    EXPECT_EQ(closed, pull < 0 ? ncut : 0);
    EXPECT_LT(d / max_abs(v), 1e-11);
  }
}

// a disk left with one bond, a fragment and a half with nothing to stop it
// sliding are mechanisms: they are dropped or held at a gauge, and the
// forces are those of the rest
TEST(StaticSystem, MechanismsAreRemovedWithoutChangingForces)
{
  const int nx = 8, ny = 10;
  const Lattice L = hex_patch(nx, ny);
  std::vector<double> imposed = pulled(L, nx, ny);
  // cut through between rows 4 and 5: the upper half, held in y only, is
  // free to slide in x
  StaticSystem cut(L.n(), L.bonds, imposed, L.xy);
  cut.solve();
  for (int b = 0; b < cut.nbonds(); b++) {
    const double ya = L.xy[2 * L.bonds[b].a + 1], yb = L.xy[2 * L.bonds[b].b + 1];
    if ((ya - 3.9) * (yb - 3.9) < 0.0) cut.break_bond(b, false);
  }
  const std::vector<double> &u = cut.solve();
  const std::vector<double> f = cut.nodal_forces();
  std::printf("cut through: gauges at %zu unknowns, largest nodal force %.2e, top moved by %.3f\n",
              cut.gauges().size(), max_abs(f), u[3 * ((ny - 1) * nx) + 1]);
  EXPECT_EQ(cut.gauges().size(), 1u);
  EXPECT_LT(max_abs(f), 1e-9 * KN);

  // a disk of the bottom row, freed, then left hanging by one bond: dropped
  // with that bond; the rest carries the load as if the disk were gone
  const int corner = nx - 1;
  imposed[3 * corner + 1] = NaN;
  StaticSystem hang(L.n(), L.bonds, imposed, L.xy), gone(L.n(), L.bonds, imposed, L.xy);
  int kept = -1;
  for (int b = 0; b < hang.nbonds(); b++)
    if (L.bonds[b].a == corner || L.bonds[b].b == corner) {
      gone.break_bond(b, false);
      if (kept < 0) kept = b;
      else hang.break_bond(b, false);
    }
  const std::vector<double> fh = (hang.solve(), hang.nodal_forces());
  const std::vector<double> fg = (gone.solve(), gone.nodal_forces());
  double d = 0.0;
  for (size_t q = 0; q < fh.size(); q++) d = std::max(d, std::fabs(fh[q] - fg[q]));
  // the dropped disk follows its neighbour: the bond it hangs by is unstrained
  const double scale = max_abs(hang.solve());
  std::printf("hanging disk: dropped %d, forces differ by %.2e; its bond's dn %.2e, dt %.2e "
              "(of max |u| %.3f)\n",
              (int) hang.dropped_disk(corner), d / max_abs(fg), hang.normal(kept),
              hang.tangential(kept), scale);
  EXPECT_TRUE(hang.dropped_disk(corner));
  EXPECT_EQ(hang.normal_stiffness(kept), 0.0);
  EXPECT_LT(d / max_abs(fg), 1e-11);
  EXPECT_LT(std::fabs(hang.normal(kept)), 1e-14 * scale);
  EXPECT_LT(std::fabs(hang.tangential(kept)), 1e-14 * scale);
}

// the forces with compression-only contacts on the given bonds, by brute
// force: of all 2^n choices of closed contacts (kn-only bonds) and open
// ones, the one whose closed contacts push and open ones gap
std::vector<double> forces_by_enumeration(const Lattice &L, const std::vector<int> &contacts,
                                          const std::vector<double> &imposed, int &closed_set)
{
  const int n = (int) contacts.size();
  for (int set = 0; set < (1 << n); set++) {
    std::vector<StaticBond> bonds = L.bonds;
    for (int c = 0; c < n; c++) {
      if (set >> c & 1) bonds[contacts[c]].kt = 0.0;
      else bonds[contacts[c]].kind = StaticBond::OPEN;
    }
    std::unique_ptr<StaticSystem> made;
    try {
      made.reset(new StaticSystem(L.n(), bonds, imposed, L.xy));
    } catch (const StaticSingular &) {
      continue;    // a mechanism: not this set
    }
    StaticSystem &sys = *made;
    const double scale = max_abs(sys.solve());
    bool consistent = true;
    for (int c = 0; c < n; c++) {
      const double m = sys.normal(contacts[c]);
      consistent &= (set >> c & 1) ? m <= 1e-12 * scale : m >= -1e-12 * scale;
    }
    if (consistent) {
      closed_set = set;
      return sys.nodal_forces();
    }
  }
  closed_set = -1;
  return {};
}

// a disk hanging by one bond is dropped; squeezed, its broken bonds'
// contacts close onto it and it carries load again: the forces are those
// of the exact contact solution (by enumeration)
TEST(StaticSystem, AContactClosingOntoADroppedDiskRevivesIt)
{
  const int nx = 9, ny = 9, middle = 4 * nx + 4;
  const Lattice L = hex_patch(nx, ny);
  // squeezed along x between the side columns, sheared a little
  std::vector<double> imposed(3 * L.n(), NaN);
  for (int j = 0; j < ny; j++) {
    imposed[3 * (j * nx)] = 0.0;
    imposed[3 * (j * nx) + 1] = 0.0;
    imposed[3 * (j * nx + nx - 1)] = -1.0;
    imposed[3 * (j * nx + nx - 1) + 1] = 0.3;
  }
  std::vector<int> contacts;
  int kept = -1;
  for (int b = 0; b < (int) L.bonds.size(); b++)
    if (L.bonds[b].a == middle || L.bonds[b].b == middle) {
      if (kept < 0) kept = b;
      else contacts.push_back(b);
    }
  StaticSystem grown(L.n(), L.bonds, imposed, L.xy), hanging(L.n(), L.bonds, imposed, L.xy);
  grown.solve();
  for (int b : contacts) {
    grown.break_bond(b, true);
    hanging.break_bond(b, false);
  }
  const std::vector<double> fg = (grown.solve(), grown.nodal_forces());
  hanging.solve();
  int closed_set = 0;
  const std::vector<double> fe = forces_by_enumeration(L, contacts, imposed, closed_set);
  ASSERT_FALSE(fe.empty()) << "no consistent set of contacts";
  double d = 0.0, carried = 0.0;
  for (size_t q = 0; q < fg.size(); q++) d = std::max(d, std::fabs(fg[q] - fe[q]));
  int closed = 0, expected_closed = 0;
  for (int c = 0; c < (int) contacts.size(); c++) {
    closed += grown.contact_closed(contacts[c]);
    expected_closed += closed_set >> c & 1;
    carried = std::max(carried, std::fabs(grown.normal(contacts[c])) * KN);
  }
  std::printf("%zu bonds cut: open, the disk is dropped (%d); with contacts it is kept (%d), "
              "%d closed (exact: %d), pushing up to %.3g; forces differ from the exact "
              "solution by %.2e\n",
              contacts.size(), (int) hanging.dropped_disk(middle), (int) grown.dropped_disk(middle),
              closed, expected_closed, carried, d / max_abs(fe));
  ASSERT_EQ(contacts.size(), 5u);
  EXPECT_TRUE(hanging.dropped_disk(middle));
  EXPECT_FALSE(grown.dropped_disk(middle));
  EXPECT_GE(expected_closed, 2);
  EXPECT_EQ(closed, expected_closed);
  EXPECT_GT(carried, 1e-3 * max_abs(fe));
  EXPECT_LT(d / max_abs(fe), 1e-11);
}

// central forces (nu = 1/3): a triangle of disks left joined to the body
// at one disk turns freely about it, a mechanism held where the
// factorisation breaks down; squeezed, contacts close onto it and it is
// loaded: the hold is freed, and the forces are the exact ones
TEST(StaticSystem, AHeldMechanismIsFreedWhenContactsLoadIt)
{
  const int nx = 9, ny = 9, a = 4 * nx + 4, b = a + 1, c = 5 * nx + 4;    // c above, between a and b
  const Lattice L = hex_patch(nx, ny, 0.0);
  std::vector<double> imposed(3 * L.n(), NaN);
  for (int i = 0; i < nx; i++) {
    imposed[3 * i] = imposed[3 * i + 1] = 0.0;
    imposed[3 * ((ny - 1) * nx + i)] = 0.2;
    imposed[3 * ((ny - 1) * nx + i) + 1] = -1.0;
  }
  auto in = [&](int k, int x, int y) { return k == x || k == y; };
  std::vector<int> contacts;
  for (int q = 0; q < (int) L.bonds.size(); q++) {
    const StaticBond &s = L.bonds[q];
    const bool kept = (in(s.a, a, b) && in(s.b, a, b)) || (in(s.a, a, c) && in(s.b, a, c)) ||
        (in(s.a, b, c) && in(s.b, b, c));
    if (!kept && (s.a == b || s.b == b || s.a == c || s.b == c)) contacts.push_back(q);
  }
  StaticSystem open(L.n(), L.bonds, imposed, L.xy), grown(L.n(), L.bonds, imposed, L.xy);
  open.solve();
  grown.solve();
  for (int q : contacts) {
    open.break_bond(q, false);
    grown.break_bond(q, true);
  }
  open.solve();
  const std::vector<double> fg = (grown.solve(), grown.nodal_forces());
  int closed_set = 0;
  const std::vector<double> fe = forces_by_enumeration(L, contacts, imposed, closed_set);
  ASSERT_FALSE(fe.empty()) << "no consistent set of contacts";
  double d = 0.0;
  for (size_t q = 0; q < fg.size(); q++) d = std::max(d, std::fabs(fg[q] - fe[q]));
  int closed = 0;
  for (int q : contacts) closed += grown.contact_closed(q);
  std::printf("%zu bonds cut around a triangle: open, %ld mechanism holds; with contacts %d "
              "closed, forces differ from the exact solution by %.2e\n",
              contacts.size(), open.counters().mechanisms, closed, d / max_abs(fe));
  EXPECT_GT(open.counters().mechanisms, 0);
  EXPECT_GT(closed, 0);
  EXPECT_LT(d / max_abs(fe), 1e-10);
}

// ruptures in any order, with contacts, under shear and compression: the
// forces do not depend on the history (the system grown one rupture at a
// time against one built with the same bonds broken)
TEST(StaticSystem, ForcesDoNotDependOnTheOrderOfRuptures)
{
  const int nx = 10, ny = 10;
  const Lattice L = hex_patch(nx, ny);
  std::vector<double> imposed(3 * L.n(), NaN);
  for (int i = 0; i < nx; i++) {
    imposed[3 * i] = imposed[3 * i + 1] = 0.0;
    const int top = (ny - 1) * nx + i;
    imposed[3 * top] = 0.6;
    imposed[3 * top + 1] = -0.4;
  }
  std::mt19937 gen(11);
  std::uniform_int_distribution<int> pick(0, (int) L.bonds.size() - 1);
  double worst = 0.0;
  long revived_runs = 0;
  for (int trial = 0; trial < 6; trial++) {
    StaticSystem grown(L.n(), L.bonds, imposed, L.xy);
    std::vector<StaticBond> cut = L.bonds;
    for (int r = 0; r < 60; r++) {
      const int b = pick(gen);
      if (cut[b].kind != StaticBond::INTACT) continue;
      grown.break_bond(b, true);
      cut[b].kind = StaticBond::CONTACT;
      grown.solve();
    }
    StaticSystem fresh(L.n(), cut, imposed, L.xy);
    const std::vector<double> fg = grown.nodal_forces();
    const std::vector<double> ff = (fresh.solve(), fresh.nodal_forces());
    double d = 0.0;
    for (size_t q = 0; q < fg.size(); q++) d = std::max(d, std::fabs(fg[q] - ff[q]));
    worst = std::max(worst, d / max_abs(ff));
    for (int k = 0; k < L.n(); k++) revived_runs += grown.dropped_disk(k) != fresh.dropped_disk(k);
  }
  std::printf("6 histories of up to 60 ruptures with contacts: forces differ by %.2e at most; "
              "%ld disks dropped in one and not the other\n",
              worst, revived_runs);
  EXPECT_LT(worst, 1e-10);
}

// the same lattice in other units (disks of 1e-6 and 1e7, stiffness 1e9
// times): displacements scale with the length, rotations do not, and no
// pivot test mistakes a healthy lattice for a singular one
TEST(StaticSystem, TheUnitsDoNotMatter)
{
  const int nx = 12, ny = 12;
  std::vector<double> reference;
  for (double length : {1.0, 1e-6, 1e7}) {
    const Lattice L = hex_patch(nx, ny, KT, length, 1e9);
    std::vector<double> imposed = pulled(L, nx, ny, length);
    StaticSystem::Options opt;
    opt.max_columns = 9;    // refactorisations, and the update, along the way
    std::vector<double> u;
    try {
      StaticSystem sys(L.n(), L.bonds, imposed, L.xy, opt);
      std::mt19937 gen(5);
      std::uniform_int_distribution<int> pick(0, (int) L.bonds.size() - 1);
      for (int r = 0; r < 30; r++) {
        sys.break_bond(pick(gen), true);
        sys.solve();
      }
      u = sys.solve();
    } catch (const std::exception &e) {
      ADD_FAILURE() << "length " << length << ": " << e.what();
      continue;
    }
    for (size_t q = 0; q < u.size(); q++)
      if (q % 3 != 2) u[q] /= length;
    if (reference.empty()) {
      reference = u;
      continue;
    }
    double d = 0.0;
    for (size_t q = 0; q < u.size(); q++) d = std::max(d, std::fabs(u[q] - reference[q]));
    std::printf("disks of %g: displacements / d and rotations differ from d = 1 by %.2e\n", length,
                d / max_abs(reference));
    EXPECT_LT(d / max_abs(reference), 1e-9);
  }
}

// central forces (nu = 1/3, kt = 0): no rotation unknowns; two triangles
// sharing a corner are a hinge, which is reported with a disk of it
TEST(StaticSystem, CentralForcesAndAHinge)
{
  const int nx = 8, ny = 8;
  const Lattice L = hex_patch(nx, ny, 0.0);
  StaticSystem central(L.n(), L.bonds, pulled(L, nx, ny), L.xy);
  EXPECT_NO_THROW(central.solve());

  Lattice hinge;
  hinge.xy = {0, 0, 1, 0, 0.5, SQRT3 / 2, 1.5, SQRT3 / 2, 2, 0};
  const int pairs[][2] = {{0, 1}, {0, 2}, {1, 2}, {2, 3}, {3, 4}, {2, 4}};
  for (const auto &p : pairs) {
    StaticBond s;
    s.a = p[0];
    s.b = p[1];
    const double rx = hinge.xy[2 * s.b] - hinge.xy[2 * s.a], ry = hinge.xy[2 * s.b + 1] - hinge.xy[2 * s.a + 1];
    const double l = std::hypot(rx, ry);
    const LinearRows rows = linear_rows(rx / l, ry / l, l);
    for (int q = 0; q < 6; q++) s.n[q] = rows.n[q], s.t[q] = rows.t[q];
    s.kn = KN;
    hinge.bonds.push_back(s);
  }
  std::vector<double> imposed(15, NaN);
  imposed[0] = imposed[1] = 0.0;    // disk 0 (x, y) and 1 (y) hold the first triangle;
  imposed[4] = 0.1;                 // the second turns freely about disk 2
  int disk = -2;
  try {
    StaticSystem s(5, hinge.bonds, imposed, hinge.xy);
    s.solve();
  } catch (const StaticSingular &e) {
    disk = e.disk;
    std::printf("hinge: %s (disk %d)\n", e.what(), e.disk);
  }
  EXPECT_GE(disk, 0) << "the hinge was not reported";
}
