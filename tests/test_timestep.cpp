// The critical time-step bound (brittle_timestep.h) against the exact
// highest frequency of a uniform hexagonal lattice of the contact law (the
// dynamical matrix of x, y, theta, built by finite differences of the
// pure law's loads, maximised over the Brillouin zone) and of finite
// networks: chains, free edges, single bonds, irregular patches.
#include "brittle_contact_law.h"
#include "brittle_timestep.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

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

// the bound of one disk of the uniform hexagonal lattice (6 bonds, l0 = 1, m = 1)
DiskFrequencies::Bound hex_disk_bound(double kn, double kt, double r)
{
  DiskFrequencies w;
  for (int b = 0; b < 6; b++) w.add_bond(kn, kt, 1.0, std::cos(b * PI / 3), std::sin(b * PI / 3));
  return w.bound(1.0, r);
}

TEST(Timestep, BoundIsAboveTheHexLatticesHighestFrequency)
{
  const double nus[] = {-0.9, -0.5, 0.0, 1.0 / 7.0, 0.2, 0.23, 0.25, 0.3, 1.0 / 3.0};
  const double radii[] = {0.5, 0.35, 0.7};    // disc radius / bond length
  for (double r : radii) {
    double lowest = 1.0;
    for (double nu : nus) {
      const ContactStiffness c = hex_lattice_stiffness(1.0e4, nu, 1.0);
      const DiskFrequencies::Bound b = hex_disk_bound(c.kn, c.kt, r);
      const double exact = lattice_max_w2(c.kn, c.kt, r, 48);
      const double ratio = exact / b.w2;    // <= 1: the bound is safe
      lowest = std::min(lowest, ratio);
      std::printf("r/l0 %.2f nu %+.3f: exact w^2 %.6g, bound %.6g (%s), exact/bound %.5f, "
                  "step %.4f of the bound's\n",
                  r, nu, exact, b.w2, b.rotation ? "rotation" : "translation", ratio,
                  std::sqrt(1.0 / ratio));
      EXPECT_LE(ratio, 1.0 + 1e-6);    // never below the lattice's own frequency
      // at the standard disc, the spin mode (nu < 0.2) is the bound itself
      if (r == 0.5 && nu < 0.2) {
        EXPECT_NEAR(ratio, 1.0, 1e-6) << "nu " << nu;
      }
    }
    std::printf("r/l0 %.2f: the true critical step is at most %.4f times the bound's\n", r,
                std::sqrt(1.0 / lowest));
    // the header's claim for r = l0/2: at most 8% in dt below the true limit
    if (r == 0.5) {
      EXPECT_GT(lowest, 1.0 / (1.08 * 1.08));
    }
  }
}

// The full stiffness of a finite network of disks (x, y, theta each), by
// central differences of the pure law's loads, against the bound: chains,
// free edges, a single bond and an irregular patch, the cases a per-disk
// estimate of the regular lattice can get wrong.
namespace {
struct Network {
  std::vector<std::array<double, 2>> x;
  std::vector<std::array<int, 2>> bonds;
};

double network_max_w2(const Network &n, double kn, double kt, double r)
{
  const int N = (int) n.x.size();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 * N, 3 * N);
  const double h = 1e-6;
  for (const auto &bd : n.bonds) {
    const int a = bd[0], b = bd[1];
    const double rx = n.x[b][0] - n.x[a][0], ry = n.x[b][1] - n.x[a][1];
    const double l0 = std::hypot(rx, ry), a0 = std::atan2(ry, rx);
    // loads on a (fx, fy, torque) and on b (-fx, -fy, torque) at displacements u
    auto loads = [&](const double *u) {
      const ContactKinematics k = contact_kinematics(rx + u[3] - u[0], ry + u[4] - u[1], l0, a0,
                                                     u[2], u[5]);
      const ContactLoads L = contact_loads(k, l0, kn * k.dn, kt * k.dt);
      return std::array<double, 6>{L.fx, L.fy, L.torque, -L.fx, -L.fy, L.torque};
    };
    const int dof[6] = {3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2};
    for (int c = 0; c < 6; c++) {
      double up[6] = {0, 0, 0, 0, 0, 0}, um[6] = {0, 0, 0, 0, 0, 0};
      up[c] = h;
      um[c] = -h;
      const auto fp = loads(up), fm = loads(um);
      for (int q = 0; q < 6; q++) K(dof[q], dof[c]) -= (fp[q] - fm[q]) / (2 * h);
    }
  }
  Eigen::VectorXd s(3 * N);
  for (int i = 0; i < N; i++) {
    s[3 * i] = s[3 * i + 1] = 1.0;
    s[3 * i + 2] = 1.0 / std::sqrt(disc_inertia(1.0, r));
  }
  Eigen::MatrixXd D = s.asDiagonal() * K * s.asDiagonal();
  D = 0.5 * (D + D.transpose()).eval();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(D, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

double network_bound_w2(const Network &n, double kn, double kt, double r)
{
  std::vector<DiskFrequencies> w(n.x.size());
  for (const auto &bd : n.bonds) {
    const int a = bd[0], b = bd[1];
    const double rx = n.x[b][0] - n.x[a][0], ry = n.x[b][1] - n.x[a][1], l = std::hypot(rx, ry);
    w[a].add_bond(kn, kt, l, rx / l, ry / l);
    w[b].add_bond(kn, kt, l, -rx / l, -ry / l);
  }
  double top = 0.0;
  for (const auto &d : w) top = std::max(top, d.bound(1.0, r).w2);
  return top;
}

Network chain(int n)
{
  Network net;
  for (int i = 0; i < n; i++) net.x.push_back({(double) i, 0.0});
  for (int i = 0; i + 1 < n; i++) net.bonds.push_back({i, i + 1});
  return net;
}

// a hexagonal patch with free edges, its sites moved at random by up to jitter
Network patch(int nx, int ny, double jitter)
{
  Network net;
  unsigned seed = 12345;
  auto rnd = [&]() {
    seed = seed * 1103515245u + 12345u;
    return ((seed >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++)
      net.x.push_back({i + 0.5 * (j % 2) + jitter * rnd(), j * SQRT3 / 2 + jitter * rnd()});
  for (int a = 0; a < (int) net.x.size(); a++)
    for (int b = a + 1; b < (int) net.x.size(); b++)
      if (std::hypot(net.x[b][0] - net.x[a][0], net.x[b][1] - net.x[a][1]) < 1.0 + 2 * jitter + 0.05)
        net.bonds.push_back({a, b});
  return net;
}
}    // namespace

TEST(Timestep, BoundHoldsForChainsFreeEdgesAndSingleBonds)
{
  struct Case {
    const char *name;
    Network net;
  };
  Network triangle;
  triangle.x = {{0, 0}, {1, 0}, {0.5, SQRT3 / 2}};
  triangle.bonds = {{0, 1}, {1, 2}, {0, 2}};
  const Case cases[] = {{"single bond", chain(2)},   {"chain of 3", chain(3)},
                        {"chain of 24", chain(24)},  {"triangle", triangle},
                        {"hex patch 6x5", patch(6, 5, 0.0)},
                        {"irregular patch 6x5", patch(6, 5, 0.06)}};
  for (const Case &c : cases)
    for (double nu : {-0.5, 1.0 / 7.0, 0.25, 1.0 / 3.0})
      for (double r : {0.5, 0.35}) {
        const ContactStiffness k = hex_lattice_stiffness(1.0e4, nu, 1.0);
        const double exact = network_max_w2(c.net, k.kn, k.kt, r);
        const double bound = network_bound_w2(c.net, k.kn, k.kt, r);
        std::printf("%-20s nu %+.3f r %.2f: exact w^2 %.6g, bound %.6g, exact/bound %.4f\n",
                    c.name, nu, r, exact, bound, exact / bound);
        EXPECT_LE(exact, bound * (1.0 + 1e-6)) << c.name << " nu " << nu << " r " << r;
      }
  // the chain's zone-edge mode: the bound is sharp (central forces, nu = 1/3)
  const ContactStiffness k = hex_lattice_stiffness(1.0e4, 1.0 / 3.0, 1.0);
  const Network long_chain = chain(40);
  EXPECT_GT(network_max_w2(long_chain, k.kn, k.kt, 0.5) / network_bound_w2(long_chain, k.kn, k.kt, 0.5), 0.995);
}

TEST(Timestep, LargestEigenOfASymmetric3x3)
{
  unsigned seed = 7;
  auto rnd = [&]() {
    seed = seed * 1103515245u + 12345u;
    return ((seed >> 8) & 0xffff) / 32768.0 - 1.0;
  };
  double worst = 0.0, worst_share = 0.0;
  for (int trial = 0; trial < 2000; trial++) {
    Sym3 a;
    a.xx = rnd(), a.xy = rnd(), a.yy = rnd(), a.xt = rnd(), a.yt = rnd(), a.tt = rnd();
    if (trial % 4 == 0) a.xy = a.xt = a.yt = 0.0;    // diagonal, with ties at times
    if (trial % 8 == 1) a.yy = a.xx, a.xy = 0.0;     // a repeated pair
    Matrix3 m;
    m << a.xx, a.xy, a.xt, a.xy, a.yy, a.yt, a.xt, a.yt, a.tt;
    Eigen::SelfAdjointEigenSolver<Matrix3> eig(m);
    const Eigen3Top top = largest_eigen(a);
    const double scale = m.norm();
    worst = std::max(worst, std::fabs(top.value - eig.eigenvalues()[2]) / scale);
    const double gap = eig.eigenvalues()[2] - eig.eigenvalues()[1];
    if (gap > 1e-3 * scale)
      worst_share = std::max(worst_share,
                             std::fabs(top.theta_share - std::pow(eig.eigenvectors()(2, 2), 2)));
  }
  std::printf("largest eigenvalue of 2000 symmetric 3x3: error %.2e of the norm; theta share "
              "%.2e\n", worst, worst_share);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_share, 1e-6);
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
  // a disk with one bond along x: twice its block, for both the stiffness
  // and the damper (the two-disk system's w^2 = kn (1/m + 1/m))
  DiskFrequencies d;
  d.add_bond(4.0, 0.0, 1.0, 1.0, 0.0, 0.4, 0.0);
  const DiskFrequencies::Bound b = d.bound(1.0, 0.5);
  EXPECT_DOUBLE_EQ(b.w2, 8.0);
  EXPECT_DOUBLE_EQ(b.dt(), critical_step(8.0, 0.8));
  EXPECT_FALSE(b.rotation);
}
