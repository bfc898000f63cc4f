// Which pairs of a disk the criterion evaluates, what they read and which
// bond breaks (brittle_disk_pairs.h), for the three pair sets of fix
// brittle/break's keyword pairs, on a disk of a lattice in a homogeneous
// strain with one broken bond.
#include "brittle_contact_law.h"
#include "brittle_disk_pairs.h"
#include "brittle_pair_criterion.h"

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

using namespace BrittleDEM;

namespace {
struct Bond {
  double ex, ey, angle;
  double N, T, dn, dt;
  bool broken;
};

const double E = 1.0e4 * SQRT3 * (1.0 - 1.0 / 7.0), NU = 1.0 / 7.0, D = 1.0, H = 1.0;

// the 6 bonds of a disk of the lattice at angle phi in the homogeneous
// strain (exx, eyy, exy); bond `cut` broken (no force: an open crack face)
std::vector<Bond> disk(double phi, double exx, double eyy, double exy, int cut)
{
  const ContactStiffness c = hex_lattice_stiffness(E, NU, H);
  std::vector<Bond> b;
  for (int q = 0; q < 6; q++) {
    const double a = phi + q * PI / 3.0, ex = std::cos(a), ey = std::sin(a);
    const double gx = exx * ex + exy * ey, gy = exy * ex + eyy * ey;
    const double dn = D * (ex * gx + ey * gy), dt = D * (-ey * gx + ex * gy);
    const bool broken = q == cut;
    b.push_back({ex, ey, std::atan2(ey, ex), broken ? 0.0 : c.kn * dn, broken ? 0.0 : c.kt * dt,
                 dn, dt, broken});
  }
  return b;
}

struct Seen {
  int i, j, c, o;
  PairStress p;
};

std::vector<Seen> evaluate(const std::vector<Bond> &b, PairSet set)
{
  std::vector<Seen> out;
  const PairConstants pc = pair_constants(D, H, E, NU);
  auto sample = [&](int q) {
    return BondSample{b[q].ex, b[q].ey, b[q].N, b[q].T, b[q].dn, b[q].dt};
  };
  for_each_pair_stress(
      b.data(), (int) b.size(), set, [](int q) { return q; }, sample,
      [&](int) -> const PairConstants & { return pc; },
      [&](int i, int j, int c, int o, const PairStress &p) { out.push_back({i, j, c, o, p}); });
  return out;
}

// the continuum principal stress within 45 degrees of n (plane stress)
double continuum_s_I(double exx, double eyy, double exy, double nx, double ny)
{
  const double f = E / (1.0 - NU * NU);
  const StressTensor s{f * (exx + NU * eyy), f * (eyy + NU * exx), E / (1.0 + NU) * exy};
  return stress_across(s, nx, ny, 1.0).s_I;
}
}    // namespace

TEST(DiskPairs, IntactSkipsThePairsOfABrokenBond)
{
  const auto b = disk(0.3, 1e-4, 2e-4, -0.5e-4, 2);
  const auto seen = evaluate(b, PairSet::INTACT);
  EXPECT_EQ(seen.size(), 4u);
  for (const Seen &s : seen) EXPECT_TRUE(!b[s.i].broken && !b[s.j].broken);
}

TEST(DiskPairs, TipPairsReadTheDisksStressAndBreakTheirIntactBond)
{
  for (double phi : {0.0, 0.2, PI / 6.0})
    for (int cut = 0; cut < 6; cut++) {
      const double exx = 1e-4, eyy = 3e-4, exy = 0.7e-4;
      const auto b = disk(phi, exx, eyy, exy, cut);
      const auto seen = evaluate(b, PairSet::TIP);
      ASSERT_EQ(seen.size(), 6u);
      int tips = 0;
      for (const Seen &s : seen) {
        const bool tip = b[s.i].broken || b[s.j].broken;
        tips += tip;
        if (tip) {
          EXPECT_FALSE(b[s.c].broken);
          EXPECT_TRUE(b[s.o].broken);
        }
        // homogeneous strain: every pair, tip or intact, reads the continuum
        const double want = continuum_s_I(exx, eyy, exy, s.p.nx, s.p.ny);
        EXPECT_NEAR(s.p.s_I, want, 1e-10 * std::fabs(want)) << "phi " << phi << " cut " << cut;
        EXPECT_NEAR(s.p.K_tt, s.p.s_I * std::sqrt(0.5 * PI * D), 1e-12 * std::fabs(s.p.K_tt));
      }
      EXPECT_EQ(tips, 2);
    }
}

TEST(DiskPairs, AnyReadsTheBrokenBondsOwnForces)
{
  // the same pairs as tip, but the broken bond contributes no force: the
  // tip pair then reads less than the continuum in tension
  const double exx = 0.0, eyy = 3e-4, exy = 0.0;
  const auto b = disk(0.0, exx, eyy, exy, 1);
  const auto any = evaluate(b, PairSet::ANY), tip = evaluate(b, PairSet::TIP);
  ASSERT_EQ(any.size(), tip.size());
  int lower = 0;
  for (size_t q = 0; q < any.size(); q++) {
    EXPECT_EQ(any[q].c, tip[q].c);
    if (b[any[q].i].broken || b[any[q].j].broken) lower += any[q].p.s_I < tip[q].p.s_I - 1e-9;
  }
  EXPECT_EQ(lower, 2);
}

TEST(DiskPairs, NoIntactPairMeansNoTipPair)
{
  // bonds 0, 2 and 4 broken: every pair holds a broken bond, so no mean stress
  auto b = disk(0.0, 1e-4, 1e-4, 0.0, 0);
  for (int q : {2, 4}) b[q].broken = true, b[q].N = b[q].T = 0.0;
  EXPECT_TRUE(evaluate(b, PairSet::TIP).empty());
  EXPECT_EQ(evaluate(b, PairSet::ANY).size(), 6u);
}
