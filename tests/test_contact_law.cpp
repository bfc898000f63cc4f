// The contact law as pure functions: exact derivatives, rigid-motion
// invariance, eq. 1 and its inverse.
#include "bond_dofs.h"
#include "brittle_contact_law.h"

#include <gtest/gtest.h>
#include <random>

using namespace BrittleDEM;
using BrittleDEMTest::Dofs;
using BrittleDEMTest::random_bond;

namespace {
double energy(const Dofs &q, double l0, double a0, double kn, double kt)
{
  return contact_energy(contact_kinematics(q.xj - q.xi, q.yj - q.yi, l0, a0, q.thi, q.thj), kn,
                        kt);
}
}    // namespace

TEST(ContactLaw, LoadsAreExactDerivativesOfTheEnergy)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kn = 1.0e4, kt = 5.0e3;
  double worst = 0.0;
  for (int trial = 0; trial < 500; trial++) {
    const double l0 = 1.0 + 0.1 * u(rng);
    const double a0 = 3.2 * u(rng);    // includes reference directions near +-pi
    Dofs q = random_bond(rng, u, l0, a0);

    const ContactKinematics k = contact_kinematics(q.xj - q.xi, q.yj - q.yi, l0, a0, q.thi, q.thj);
    const ContactLoads L = contact_loads(k, l0, kn * k.dn, kt * k.dt);
    // generalised forces on (xi, yi, xj, yj, thi, thj)
    const double analytic[6] = {L.fx, L.fy, -L.fx, -L.fy, L.torque, L.torque};
    worst = std::max(worst, BrittleDEMTest::force_error(q, analytic, 1e-6, 1.0, [&](const Dofs &p) {
                       return energy(p, l0, a0, kn, kt);
                     }));
  }
  std::printf("max |F - F_fd| / max|F| = %.3e over 500 random bonds\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(ContactLaw, RigidMotionOfAnySizeLeavesNoLoad)
{
  const double l0 = 1.0, a0 = 0.4, kn = 1.0e4, kt = 5.0e3;
  for (double omega : {0.1, 1.0, 3.0, 3.5, -4.0, 7.0, 30.0}) {
    // rotate the bond by omega and each disk by omega, then translate
    const double rx = l0 * std::cos(a0 + omega), ry = l0 * std::sin(a0 + omega);
    const ContactKinematics k = contact_kinematics(rx, ry, l0, a0, omega, omega);
    const ContactLoads L = contact_loads(k, l0, kn * k.dn, kt * k.dt);
    EXPECT_NEAR(k.dn, 0.0, 1e-14) << "omega " << omega;
    EXPECT_NEAR(k.dt, 0.0, 1e-13) << "omega " << omega;
    EXPECT_NEAR(L.fx, 0.0, 1e-9);
    EXPECT_NEAR(L.fy, 0.0, 1e-9);
    EXPECT_NEAR(L.torque, 0.0, 1e-9);
  }
}

TEST(ContactLaw, TangentialDisplacementIsTheContactSlip)
{
  // small rotations: dt = l0 (a - a0) - R_i th_i - R_j th_j with R = l0/2
  const double l0 = 2.0, a0 = 0.0;
  const double thi = 1e-4, thj = -3e-4, da = 2e-4;
  const ContactKinematics k =
      contact_kinematics(l0 * std::cos(da), l0 * std::sin(da), l0, a0, thi, thj);
  EXPECT_NEAR(k.dt, l0 * da - 0.5 * l0 * thi - 0.5 * l0 * thj, 1e-15);
}

TEST(ContactLaw, StiffnessesInvertToTheInputConstants)
{
  for (double nu : {-0.9, -0.5, 0.0, 1.0 / 7.0, 0.25, 1.0 / 3.0}) {
    const double E = 72.0e9, h = 1.0e-3;
    const ContactStiffness c = hex_lattice_stiffness(E, nu, h);
    EXPECT_NEAR(hex_lattice_poisson(c.kn, c.kt), nu, 1e-14);
    EXPECT_NEAR(hex_lattice_young(c.kn, c.kt, h) / E, 1.0, 1e-14);
  }
  const ContactStiffness paper = hex_lattice_stiffness(1.0, 1.0 / 7.0, 1.0);
  EXPECT_NEAR(paper.kt / paper.kn, 0.5, 1e-15);    // the paper's kt/kn
  EXPECT_EQ(hex_lattice_stiffness(1.0, 1.0 / 3.0, 1.0).kt, 0.0);
}

TEST(ContactLaw, RepresentablePoissonRange)
{
  EXPECT_TRUE(poisson_ratio_representable(1.0 / 3.0));
  EXPECT_TRUE(poisson_ratio_representable(-0.999));
  EXPECT_FALSE(poisson_ratio_representable(-1.0));
  EXPECT_FALSE(poisson_ratio_representable(0.34));
}

TEST(ContactLaw, WrapAngleRange)
{
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -PI);
    EXPECT_LE(w, PI);
    EXPECT_NEAR(std::remainder(w - a, 2 * PI), 0.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(wrap_angle(-PI), PI);
}

// a bond that breaks loses all its energy in tension; in compression the
// broken bond keeps kn dn^2 / 2 as contact energy, so it loses the shear part
TEST(ContactLaw, RuptureReleaseIsTheEnergyTheBrokenBondNoLongerHolds)
{
  const double kn = 3.0, kt = 1.5;
  for (double dn : {0.02, -0.02})
    for (double dt : {0.01, -0.03}) {
      ContactKinematics k{};
      k.dn = dn;
      k.dt = dt;
      const double before = contact_energy(k, kn, kt);
      const double after = dn < 0.0 ? 0.5 * kn * dn * dn : 0.0;
      EXPECT_NEAR(rupture_release(kn * dn, kt * dt, dn, dt), before - after, 1e-16);
    }
}

// the linearised rows of the quasi-static solver are the derivatives of dn
// and dt at an unstrained bond (central differences of contact_kinematics)
TEST(ContactLaw, LinearRowsAreTheDerivativesOfTheKinematics)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> angle(-PI, PI), len(0.5, 2.0), rot(-3.0, 3.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; trial++) {
    const double a = angle(gen), l0 = len(gen), th_i = rot(gen), th_j = rot(gen);
    const double ex = std::cos(a), ey = std::sin(a);
    // reference angle offset of a bond created at these rotations
    const double a0 = a - 0.5 * (th_i + th_j);
    const LinearRows rows = linear_rows(ex, ey, l0);
    const double h = 1e-6;
    for (int q = 0; q < 6; q++) {
      double dp[6] = {0, 0, 0, 0, 0, 0}, dm[6] = {0, 0, 0, 0, 0, 0};
      dp[q] = h;
      dm[q] = -h;
      auto kin = [&](const double *d) {
        return contact_kinematics(l0 * ex + d[3] - d[0], l0 * ey + d[4] - d[1], l0, a0,
                                  th_i + d[2], th_j + d[5]);
      };
      const ContactKinematics kp = kin(dp), km = kin(dm);
      worst = std::max(worst, std::fabs((kp.dn - km.dn) / (2 * h) - rows.n[q]));
      worst = std::max(worst, std::fabs((kp.dt - km.dt) / (2 * h) - rows.t[q]));
    }
  }
  std::printf("linear rows against central differences: largest error %.2e\n", worst);
  EXPECT_LT(worst, 1e-8);
}

// the powers of a bond's elastic forces on its two disks add up to minus the
// rate of its energy: central differences of U along a random motion of the
// two disks, each end's power computed as seen from that end
TEST(ContactLaw, EndPowersAreMinusTheRateOfTheBondEnergy)
{
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kn = 1.0e4, kt = 5.0e3;
  double worst = 0.0;
  for (int trial = 0; trial < 500; trial++) {
    const double l0 = 1.0 + 0.1 * u(rng);
    const double a0 = 3.2 * u(rng);
    Dofs q = random_bond(rng, u, l0, a0);
    const Dofs v{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};    // velocities and spins
    auto at = [&](double t) {
      return Dofs{q.xi + t * v.xi, q.yi + t * v.yi, q.xj + t * v.xj,
                  q.yj + t * v.yj, q.thi + t * v.thi, q.thj + t * v.thj};
    };
    const double h = 1e-6;
    const double rate = (energy(at(h), l0, a0, kn, kt) - energy(at(-h), l0, a0, kn, kt)) / (2 * h);

    const ContactKinematics k = contact_kinematics(q.xj - q.xi, q.yj - q.yi, l0, a0, q.thi, q.thj);
    const double N = kn * k.dn, T = kt * k.dt;
    const double power = end_power(k.ex, k.ey, k.l, l0, N, T, v.xi, v.yi, v.thi) +
        end_power(-k.ex, -k.ey, k.l, l0, N, T, v.xj, v.yj, v.thj);
    const double scale = std::fabs(N) + std::fabs(T) + 1e-300;
    worst = std::max(worst, std::fabs(power + rate) / scale);
  }
  std::printf("max |P_i + P_j + dU/dt| / (|N| + |T|) = %.3e over 500 random bonds\n", worst);
  EXPECT_LT(worst, 1e-6);
}
