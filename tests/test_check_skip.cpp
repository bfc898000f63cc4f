// The bound of fix brittle/break skip (brittle_check_skip.h) against the
// criterion itself: for disks of random, non-homogeneous bond displacements
// (some bonds broken, pairs tip, half of them with bonds of other
// stiffnesses), no change of the bonds' dn and dt smaller
// than the budget brings any pair's ratio to 1, however it is directed, and
// the bond angles may turn by half the margin without changing the pairs.
// The budget is not vacuous: the adversarial change that reaches 1 first is
// at most a few budgets away.
#include "brittle_check_skip.h"
#include "brittle_contact_law.h"
#include "brittle_disk_pairs.h"
#include "brittle_pair_criterion.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

using namespace BrittleDEM;

namespace {
constexpr double E = 3.0e10, NU = 0.2, D = 1.0e-3, H = 1.0e-3;

struct TBond {
  double ex, ey, angle, N, T, dn, dt;
  bool broken;
  double stiffer;    // this bond's kn and kt over the lattice's (bonds of other types)
};

struct Disk {
  std::vector<TBond> bonds;
  double kic;
};

ContactStiffness stiffness() { return hex_lattice_stiffness(E, NU, H); }

// the bonds' forces and directions from their dn, dt and angles
void refresh(Disk &disk)
{
  const ContactStiffness c = stiffness();
  for (TBond &b : disk.bonds) {
    b.ex = std::cos(b.angle);
    b.ey = std::sin(b.angle);
    const double kn = b.stiffer * c.kn, kt = b.stiffer * c.kt;
    b.N = b.broken ? std::min(kn * b.dn, 0.0) : kn * b.dn;
    b.T = b.broken ? 0.0 : kt * b.dt;
  }
}

// every pair's ratio (pairs tip), and the disk's budget as fix brittle/break builds it
template <class Visit> void pairs_of(const Disk &disk, Visit visit)
{
  const PairConstants c = pair_constants(D, H, E, NU);
  const std::vector<TBond> &b = disk.bonds;
  for_each_pair_stress(
      b.data(), (int) b.size(), PairSet::TIP, [](int q) { return q + 1; },
      [&](int q) { return BondSample{b[q].ex, b[q].ey, b[q].N, b[q].T, b[q].dn, b[q].dt}; },
      [&](int) -> const PairConstants & { return c; },
      [&](int i, int j, int, int, const PairStress &p) { visit(i, j, p, c); });
}

// the largest ratio of the disk's pairs; upper: of their larger principal stress instead
double largest_ratio(const Disk &disk, bool upper = false)
{
  double top = -1e300;
  pairs_of(disk, [&](int, int, const PairStress &p, const PairConstants &c) {
    top = std::max(top, upper ? std::max(p.s_I, p.s_II) * c.k_factor / disk.kic : p.K_tt / disk.kic);
  });
  return top;
}

double weight()
{
  const ContactStiffness s = stiffness();
  return change_weight_of(pair_constants(1.0, 1.0, E, NU), s.kn / H, s.kt / H);
}

// upper: the budget of the larger principal stresses alone (every pair as if A <= 0)
double budget(const Disk &disk, bool upper = false)
{
  const ContactStiffness s = stiffness();
  const double c = weight();
  DiskBound bound;
  pairs_of(disk, [&](int i, int j, const PairStress &stress, const PairConstants &k) {
    PairStress p = stress;
    if (upper) p.A = std::min(p.A, 0.0);
    const double scale = k.k_factor / disk.kic;
    if (disk.bonds[i].broken || disk.bonds[j].broken) bound.add_tip(p, scale);
    else {
      double lo = 1e300, hi = 0.0;    // the disk's range, as fix brittle/break takes it
      for (const TBond &b : disk.bonds) {
        lo = std::min(lo, b.stiffer);
        hi = std::max(hi, b.stiffer);
      }
      bound.add_intact(p, scale, pair_growth(k, lo * s.kn, hi * s.kn, lo * s.kt, hi * s.kt, c));
    }
  });
  return bound.budget();
}

// a disk of 6 bonds at lattice angle phi, random displacements about a
// random homogeneous strain, nbroken bonds broken, K_IC set so that its
// largest ratio is top
Disk random_disk(std::mt19937 &rng, double phi, int nbroken, double top, bool mixed = false)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Disk disk;
  const double exx = 1e-4 * u(rng), eyy = 1e-4 * u(rng), exy = 1e-4 * u(rng);
  for (int q = 0; q < 6; q++) {
    const double a = wrap_angle(phi + q * PI / 3.0 + 0.01 * u(rng));
    const double ex = std::cos(a), ey = std::sin(a);
    const double gx = exx * ex + exy * ey, gy = exy * ex + eyy * ey;
    disk.bonds.push_back({ex, ey, a, 0.0, 0.0, D * (ex * gx + ey * gy) + 3e-5 * D * u(rng),
                          D * (-ey * gx + ex * gy) + 3e-5 * D * u(rng), false,
                          mixed ? std::exp(0.7 * u(rng)) : 1.0});
  }
  std::vector<int> order = {0, 1, 2, 3, 4, 5};
  std::shuffle(order.begin(), order.end(), rng);
  for (int q = 0; q < nbroken; q++) disk.bonds[order[q]].broken = true;
  disk.kic = 1.0;
  refresh(disk);
  const double r = largest_ratio(disk);
  disk.kic = r > 0.0 ? r / top : 1.0;
  return disk;
}

// the disk with each bond's dn and dt moved by s times dir (dir: dn, dt per bond)
Disk moved(const Disk &disk, const std::vector<double> &dir, double s)
{
  Disk m = disk;
  for (size_t q = 0; q < m.bonds.size(); q++) {
    m.bonds[q].dn += s * dir[2 * q];
    m.bonds[q].dt += s * dir[2 * q + 1];
  }
  refresh(m);
  return m;
}

// D of a change dir (intact bonds), as bond brittle measures it
double measure(const Disk &disk, const std::vector<double> &dir)
{
  const double c = weight();
  double d = 0.0;
  for (size_t q = 0; q < disk.bonds.size(); q++)
    if (!disk.bonds[q].broken) d = std::max(d, std::fabs(dir[2 * q]) + c * std::fabs(dir[2 * q + 1]));
  return d;
}

// every pair's ratio and A, in the order pairs_of visits them
struct Values {
  double ratio, A, upper;
};
std::vector<Values> pair_values(const Disk &disk)
{
  std::vector<Values> out;
  pairs_of(disk, [&](int, int, const PairStress &p, const PairConstants &c) {
    out.push_back({p.K_tt / disk.kic, p.A, std::max(p.s_I, p.s_II) * c.k_factor / disk.kic});
  });
  return out;
}

// the changes that raise one pair's ratio, or lower its A, fastest to first
// order within the measure's ball (each intact bond: +-1 on dn, or +-1/c on
// dt, whichever moves the value more): for every pair
std::vector<std::vector<double>> fastest_changes(const Disk &disk)
{
  const double c = weight(), step = 1e-9 * D;
  const std::vector<Values> base = pair_values(disk);
  std::vector<std::vector<Values>> grad(12);
  for (int q = 0; q < 12; q++) {
    std::vector<double> dir(12, 0.0);
    dir[q] = 1.0;
    const std::vector<Values> v = pair_values(moved(disk, dir, step));
    for (size_t k = 0; k < base.size(); k++)
      grad[q].push_back({(v[k].ratio - base[k].ratio) / step, (v[k].A - base[k].A) / step,
                         (v[k].upper - base[k].upper) / step});
  }
  // which: 0 the ratio up, 1 A down (where the smaller branch holds), 2 the larger principal stress up
  auto slope = [](const Values &g, int which) { return which == 0 ? g.ratio : which == 1 ? -g.A : g.upper; };
  std::vector<std::vector<double>> out;
  for (size_t k = 0; k < base.size(); k++)
    for (int which = 0; which < 3; which++) {
      if (which == 1 && !(base[k].A > 0.0)) continue;
      std::vector<double> dir(12, 0.0);
      for (int b = 0; b < 6; b++) {
        if (disk.bonds[b].broken) continue;
        const double gn = slope(grad[2 * b][k], which), gt = slope(grad[2 * b + 1][k], which);
        if (std::fabs(gn) >= std::fabs(gt) / c) dir[2 * b] = gn >= 0.0 ? 1.0 : -1.0;
        else dir[2 * b + 1] = (gt >= 0.0 ? 1.0 : -1.0) / c;
      }
      out.push_back(dir);
    }
  return out;
}

// the first scale of dir at which some ratio reaches 1 (bisection after a
// doubling search); infinite if none below 1e6 budgets
double first_failure(const Disk &disk, const std::vector<double> &dir, bool upper = false)
{
  double lo = 0.0, hi = 1e-12;
  while (largest_ratio(moved(disk, dir, hi), upper) < 1.0) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1.0) return INFINITY;
  }
  for (int it = 0; it < 60; it++) {
    const double mid = 0.5 * (lo + hi);
    (largest_ratio(moved(disk, dir, mid), upper) < 1.0 ? lo : hi) = mid;
  }
  return lo;
}
}    // namespace

// however the bonds change within the budget, no pair reaches K_IC; the
// closest a change comes is reported (in budgets: >= 1 is the bound holding)
TEST(CheckSkip, NoChangeWithinTheBudgetReachesKIC)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double closest = INFINITY, adversarial = 0.0, closest_upper = INFINITY;
  int disks = 0;
  for (double phi : {0.0, PI / 12.0, PI / 6.0, 0.3})
    for (int nbroken : {0, 1, 2})
      for (double top : {0.3, 0.9, 0.999})
        for (int r = 0; r < 20; r++) {
          const Disk disk = random_disk(rng, phi, nbroken, top, r % 2 == 1);    // odd: bonds of other stiffness
          const double b = budget(disk), b_upper = budget(disk, true);
          ASSERT_GT(b, 0.0);
          disks++;
          // random directions, and each bond alone along +-dn, +-dt
          std::vector<std::vector<double>> dirs;
          for (int k = 0; k < 20; k++) {
            std::vector<double> dir(12);
            for (double &v : dir) v = u(rng);
            dirs.push_back(dir);
          }
          for (int q = 0; q < 12; q++)
            for (double sign : {-1.0, 1.0}) {
              std::vector<double> dir(12, 0.0);
              dir[q] = sign;
              dirs.push_back(dir);
            }
          for (const std::vector<double> &dir : fastest_changes(disk)) dirs.push_back(dir);
          // the whole lattice stretched further along the disk's own strain
          std::vector<double> along(12);
          for (int q = 0; q < 6; q++) {
            along[2 * q] = disk.bonds[q].dn;
            along[2 * q + 1] = disk.bonds[q].dt;
          }
          dirs.push_back(along);
          double worst_here = INFINITY;
          for (const std::vector<double> &dir : dirs) {
            const double m = measure(disk, dir);
            if (m == 0.0) continue;    // only broken bonds move: no pair changes
            const double s = first_failure(disk, dir);
            worst_here = std::min(worst_here, s * m / b);
            if (b_upper > 0.0) closest_upper = std::min(closest_upper, first_failure(disk, dir, true) * m / b_upper);
            // just inside the budget: below 1 in every direction
            EXPECT_LT(largest_ratio(moved(disk, dir, 0.999999 * b / m)), 1.0);
          }
          closest = std::min(closest, worst_here);
          adversarial = std::max(adversarial, worst_here);
        }
  std::printf("%d disks: the first change that reaches K_IC is %.6f budgets away at the closest; "
              "for the worst disk, the closest of its directions is %.3f budgets away; the larger "
              "principal stresses alone reach it %.6f budgets away at the closest\n",
              disks, closest, adversarial, closest_upper);
  EXPECT_GE(closest, 1.0);
  EXPECT_GE(closest_upper, 1.0);
  // |dS/2| + |dS/2 - ds_n| + |ds_t|, each term at its own worst change: a few
  // tens of per cent above what one change can do
  EXPECT_LT(closest_upper, 2.5);
  // not vacuous: the triangle inequalities of the bound cost a factor of a
  // few; orders of magnitude would mean a wrong coefficient
  EXPECT_LT(closest, 10.0);
  EXPECT_LT(adversarial, 100.0);
}

// a pair whose s_I is the smaller principal stress (A > 0) keeps it while
// A cannot reach 0; beyond that its larger one counts
TEST(CheckSkip, SmallerPrincipalStressCountsOnlyWhileItsBranchHolds)
{
  const ContactStiffness s = stiffness();
  const PairConstants c = pair_constants(D, H, E, NU);
  // two bonds 60 degrees apart, pulled along their common line (tension
  // along t, so s_tt > s_nn: A > 0)
  const double a0 = 0.0, a1 = PI / 3.0, strain = 1e-4;
  const double tx = std::cos(a1) - std::cos(a0), ty = std::sin(a1) - std::sin(a0), tl = std::hypot(tx, ty);
  auto bond = [&](double a, double eps_tt) {
    const double ex = std::cos(a), ey = std::sin(a), et = (ex * tx + ey * ty) / tl;
    const double dn = D * eps_tt * et * et, dt = D * eps_tt * et * (-ey * tx + ex * ty) / tl;
    return BondSample{ex, ey, s.kn * dn, s.kt * dt, dn, dt};
  };
  const PairStress p = pair_stress(bond(a0, strain), bond(a1, strain), c);
  ASSERT_GT(p.A, 0.0);
  const double scale = c.k_factor / (1.5 * p.s_II * c.k_factor);    // the larger principal stress at 2/3 of K_IC
  DiskBound b;
  const PairGrowth g = pair_growth(c, s.kn, s.kn, s.kt, s.kt, weight());
  b.add_intact(p, scale, g);
  const double upper_only = (1.0 - SKIP_ROOM - std::max(p.s_I, p.s_II) * scale) / (scale * g.principal);
  std::printf("budget %.4g against %.4g from the larger principal stress alone\n", b.budget(), upper_only);
  EXPECT_GE(b.budget(), upper_only);
}

// bonds turned by less than half the margin keep the disk's pairs
TEST(CheckSkip, TurnsWithinHalfTheMarginKeepThePairs)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int changed_outside = 0, cases = 0;
  for (int r = 0; r < 400; r++) {
    Disk disk = random_disk(rng, u(rng), r % 3, 0.5);
    // some disks far from the lattice: bonds scattered, a gap near a limit
    for (TBond &b : disk.bonds) b.angle = wrap_angle(b.angle + (r % 4 == 0 ? 0.25 : 0.0) * u(rng));
    refresh(disk);
    const double margin = adjacency_margin(disk.bonds.data(), 6);
    auto pairs = [](const Disk &d) {
      std::vector<std::pair<int, int>> out;
      for_each_pair(d.bonds.data(), 6, PairSet::TIP, [](int q) { return q + 1; },
                    [&](int i, int j, int, int) { out.emplace_back(i, j); });
      std::sort(out.begin(), out.end());
      return out;
    };
    const auto before = pairs(disk);
    for (double f : {0.49, 2.0}) {
      Disk turned = disk;
      for (TBond &b : turned.bonds) b.angle = wrap_angle(b.angle + f * margin * (u(rng) > 0 ? 1.0 : -1.0));
      refresh(turned);
      if (f < 0.5) EXPECT_EQ(pairs(turned), before);
      else changed_outside += pairs(turned) != before;
    }
    cases++;
  }
  std::printf("%d disks; turns of twice the margin changed the pairs of %d\n", cases, changed_outside);
  EXPECT_GT(changed_outside, 0);    // the margin is where the pairs change
}

// the bound's coefficients are the exact derivatives of the pair's S, s_n, s_t
TEST(CheckSkip, PairDerivativesAreThoseOfPairStress)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const ContactStiffness s = stiffness();
  const PairConstants c = pair_constants(D, H, E, NU);
  const PairDerivatives want = pair_derivatives(c, s.kn, s.kt);
  double worst = 0.0;
  for (int r = 0; r < 50; r++) {
    const double a = u(rng) * PI;
    double x[4];
    for (double &v : x) v = 1e-4 * D * u(rng);
    auto at = [&](const double *y) {
      const double ai = a, aj = a + PI / 3.0;
      const BondSample bi{std::cos(ai), std::sin(ai), s.kn * y[0], s.kt * y[1], y[0], y[1]};
      const BondSample bj{std::cos(aj), std::sin(aj), s.kn * y[2], s.kt * y[3], y[2], y[3]};
      return pair_stress(bi, bj, c);
    };
    const PairStress p0 = at(x);
    for (int q = 0; q < 4; q++) {
      double y[4] = {x[0], x[1], x[2], x[3]};
      const double step = 1e-7 * D;
      y[q] += step;
      const PairStress p1 = at(y);
      const double dS = ((p1.s_I + p1.s_II) - (p0.s_I + p0.s_II)) / step;
      const double dn = (p1.s_n - p0.s_n) / step, dt = (p1.s_t - p0.s_t) / step;
      const double scale = std::fabs(want.S[0]);
      worst = std::max({worst, std::fabs(dS - want.S[q]) / scale, std::fabs(dn - want.s_n[q]) / scale,
                        std::fabs(dt - want.s_t[q]) / scale});
    }
  }
  std::printf("largest difference of the derivatives from finite differences: %.2e of dS/d(dn)\n", worst);
  EXPECT_LT(worst, 1e-6);
}
