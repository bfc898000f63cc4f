// The critical time-step estimate (brittle_timestep.h) against the exact
// highest frequency of a uniform hexagonal lattice of the contact law:
// the dynamical matrix of x, y, theta, built by finite differences of the
// pure law's loads, maximised over the Brillouin zone.
#include "brittle_contact_law.h"
#include "brittle_timestep.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

using namespace BrittleDEM;

namespace {
using Matrix3 = Eigen::Matrix3d;

// loads (fx, fy, torque) on disk 0 of the bond 0 -> b, direction e, at
// small displacements u0 = (x, y, theta) of disk 0 and ub of disk b
Eigen::Vector3d loads(const double e[2], const Eigen::Vector3d &u0, const Eigen::Vector3d &ub,
                      double kn, double kt)
{
  const double l0 = 1.0, a0 = std::atan2(e[1], e[0]);
  const ContactKinematics k =
      contact_kinematics(e[0] + ub[0] - u0[0], e[1] + ub[1] - u0[1], l0, a0, u0[2], ub[2]);
  const ContactLoads L = contact_loads(k, l0, kn * k.dn, kt * k.dt);
  return {L.fx, L.fy, L.torque};
}

// stiffness blocks K00 = -dF0/du0 and K0b = -dF0/dub by central differences
void blocks(const double e[2], double kn, double kt, Matrix3 &k00, Matrix3 &k0b)
{
  const double h = 1e-6;
  for (int c = 0; c < 3; c++) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[c] = h;
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    k00.col(c) = -(loads(e, d, z, kn, kt) - loads(e, -d, z, kn, kt)) / (2 * h);
    k0b.col(c) = -(loads(e, z, d, kn, kt) - loads(e, z, -d, kn, kt)) / (2 * h);
  }
}

// largest w^2 over the zone, for m = 1 and disc radius r (l0 = 1)
double lattice_max_w2(double kn, double kt, double r, int n)
{
  Matrix3 k00[6], k0b[6];
  double dir[6][2];
  for (int b = 0; b < 6; b++) {
    dir[b][0] = std::cos(b * PI / 3);
    dir[b][1] = std::sin(b * PI / 3);
    blocks(dir[b], kn, kt, k00[b], k0b[b]);
  }
  const Eigen::Vector3d minv_sqrt(1.0, 1.0, 1.0 / std::sqrt(disc_inertia(1.0, r)));
  // reciprocal vectors of a1 = (1, 0), a2 = (1/2, sqrt3/2)
  const double b1[2] = {2 * PI, -2 * PI / SQRT3}, b2[2] = {0.0, 4 * PI / SQRT3};
  double best = 0.0;
  for (int s = 0; s < n; s++)
    for (int t = 0; t < n; t++) {
      const double q[2] = {(s * b1[0] + t * b2[0]) / n, (s * b1[1] + t * b2[1]) / n};
      Eigen::Matrix3cd D = Eigen::Matrix3cd::Zero();
      for (int b = 0; b < 6; b++) {
        const std::complex<double> phase = std::exp(
            std::complex<double>(0.0, q[0] * dir[b][0] + q[1] * dir[b][1]));
        D += k00[b].cast<std::complex<double>>() + phase * k0b[b].cast<std::complex<double>>();
      }
      D = minv_sqrt.asDiagonal() * D * minv_sqrt.asDiagonal();
      D = 0.5 * (D + D.adjoint()).eval();    // finite-difference round-off
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3cd> eig(D, Eigen::EigenvaluesOnly);
      best = std::max(best, eig.eigenvalues().maxCoeff());
    }
  return best;
}
}    // namespace

TEST(Timestep, EstimateIsTheLatticesHighestFrequency)
{
  const double nus[] = {-0.9, -0.5, 0.0, 1.0 / 7.0, 0.2, 0.25, 1.0 / 3.0};
  const double radii[] = {0.5, 0.35, 0.7};    // disc radius / bond length
  double worst_low = 0.0, worst_high = 0.0;
  for (double r : radii)
    for (double nu : nus) {
      const ContactStiffness c = hex_lattice_stiffness(1.0e4, nu, 1.0);
      DiskFrequencies w;
      for (int b = 0; b < 6; b++) w.add_bond(c.kn, c.kt, 1.0, 1.0, r);
      const double exact = lattice_max_w2(c.kn, c.kt, r, 48);
      const double ratio = exact / w.max2();    // > 1: the estimate is too long a step
      worst_low = std::min(worst_low == 0.0 ? ratio : worst_low, ratio);
      worst_high = std::max(worst_high, ratio);
      std::printf("r/l0 %.2f nu %+.3f: exact w^2 %.6g, estimate %.6g (%s), exact/estimate %.5f\n",
                  r, nu, exact, w.max2(), w.rotation_limits() ? "rotation" : "translation", ratio);
      EXPECT_GT(ratio, 1.0 - 1e-6);    // never above the lattice's own frequency
      EXPECT_LT(ratio, 1.01);
    }
  std::printf("exact/estimate of w^2 over the cases: %.6f to %.6f\n", worst_low, worst_high);
  // at the standard disc (r = l0/2) the estimate is the exact value
  const ContactStiffness c = hex_lattice_stiffness(1.0e4, 1.0 / 7.0, 1.0);
  DiskFrequencies w;
  for (int b = 0; b < 6; b++) w.add_bond(c.kn, c.kt, 1.0, 1.0, 0.5);
  EXPECT_NEAR(lattice_max_w2(c.kn, c.kt, 0.5, 48) / w.max2(), 1.0, 1e-6);
}

TEST(Timestep, CriticalStepOfVelocityVerlet)
{
  EXPECT_DOUBLE_EQ(critical_step(4.0), 1.0);    // dt_c = 2 / w
  EXPECT_TRUE(std::isinf(critical_step(0.0)));  // no stiffness, no limit
  EXPECT_DOUBLE_EQ(disc_inertia(2.0, 0.5), 0.25);
}

// One damped mode, m x'' = -k x - c v, integrated as LAMMPS's velocity
// Verlet does it (the force at step n+1 sees the half-step velocity):
// the spectral radius of the step's amplification matrix crosses 1 at the
// damped critical step of brittle_timestep.h, for any damping ratio.
namespace {
double amplification_radius(double w, double c, double dt)
{
  Eigen::Matrix3d A;    // state (x, v, v at the previous half step)
  for (int j = 0; j < 3; j++) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[j] = 1.0;
    const double x = e[0], v = e[1], w_half = e[2];
    const double vh = v + 0.5 * dt * (-w * w * x - c * w_half);
    const double xp = x + dt * vh;
    const double vp = vh + 0.5 * dt * (-w * w * xp - c * vh);
    A.col(j) << xp, vp, vh;
  }
  return A.eigenvalues().cwiseAbs().maxCoeff();
}
}    // namespace

TEST(Timestep, DampedCriticalStepIsTheStabilityLimitOfTheScheme)
{
  for (double zeta : {0.0, 0.05, 0.3, 0.7, 1.0, 2.0}) {
    const double w = 3.0, c = 2.0 * zeta * w;
    const double dt = critical_step(w * w, c);
    EXPECT_LE(amplification_radius(w, c, 0.999 * dt), 1.0 + 1e-9) << "zeta " << zeta;
    EXPECT_GT(amplification_radius(w, c, 1.001 * dt), 1.0 + 1e-6) << "zeta " << zeta;
  }
  // a disk's two modes: the damping rates add like the stiffnesses
  DiskFrequencies d;
  d.add_bond(4.0, 0.0, 1.0, 1.0, 0.5, 0.4, 0.0);
  EXPECT_DOUBLE_EQ(d.dt_trans(), critical_step(4.0, 0.4));
  EXPECT_TRUE(std::isinf(d.dt_rot()));
}
