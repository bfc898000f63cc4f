// The crack-face contact as pure functions: exact derivatives, rigid-motion
// invariance, free sliding along the face, and the packing of its angle.
#include "bond_dofs.h"
#include "brittle_face_contact.h"
#include "brittle_state.h"

#include <gtest/gtest.h>
#include <random>

using namespace BrittleDEM;
using BrittleDEMTest::Dofs;
using BrittleDEMTest::random_bond;

namespace {
// U = kn g^2 / 2 when closed, 0 when open
double energy(const Dofs &q, double l0, double a0, double psi, double kn)
{
  const FaceKinematics f = face_kinematics(q.xj - q.xi, q.yj - q.yi, l0, a0, psi, q.thi, q.thj);
  return f.g < 0.0 ? 0.5 * kn * f.g * f.g : 0.0;
}
}    // namespace

TEST(FaceContact, LoadsAreExactDerivativesOfTheEnergy)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kn = 1.0e4;
  double worst = 0.0;
  int closed = 0;
  for (int trial = 0; trial < 500; trial++) {
    const double l0 = 1.0 + 0.1 * u(rng);
    const double a0 = 3.2 * u(rng);
    const double psi = 1.5 * u(rng);
    Dofs q = random_bond(rng, u, l0, a0);
    const FaceKinematics f = face_kinematics(q.xj - q.xi, q.yj - q.yi, l0, a0, psi, q.thi, q.thj);
    if (f.g >= -1e-4) continue;    // away from the kink of U at g = 0
    closed++;
    const ContactLoads L = face_loads(f, kn * f.g);
    const double analytic[6] = {L.fx, L.fy, -L.fx, -L.fy, L.torque, L.torque};
    worst = std::max(worst, BrittleDEMTest::force_error(q, analytic, 1e-7, 0.0, [&](const Dofs &p) {
                       return energy(p, l0, a0, psi, kn);
                     }));
  }
  std::printf("face contact: max |F - F_fd| / max|F| = %.3e over %d closed random bonds\n", worst,
              closed);
  EXPECT_GT(closed, 100);
  EXPECT_LT(worst, 1e-6);
}

TEST(FaceContact, GapRateIsTheTimeDerivativeOfTheGap)
{
  const double l0 = 1.0, a0 = 0.7, psi = -0.4;
  const double x[6] = {0.1, -0.2, 0.1 + 0.95 * std::cos(0.8), -0.2 + 0.95 * std::sin(0.8), 0.3, -0.1};
  const double v[6] = {0.3, -0.7, -0.2, 0.4, 1.1, -0.6};    // vxi vyi vxj vyj wi wj
  const double dt = 1e-6;
  auto gap = [&](double s) {
    return face_kinematics(x[2] + s * v[2] - x[0] - s * v[0], x[3] + s * v[3] - x[1] - s * v[1], l0,
                           a0, psi, x[4] + s * v[4], x[5] + s * v[5])
        .g;
  };
  const FaceKinematics f = face_kinematics(x[2] - x[0], x[3] - x[1], l0, a0, psi, x[4], x[5]);
  const double rate = face_gap_rate(f, v[2] - v[0], v[3] - v[1], v[4], v[5]);
  EXPECT_NEAR(rate, (gap(dt) - gap(-dt)) / (2 * dt), 1e-8);
}

TEST(FaceContact, RigidMotionOfAnySizeLeavesTheGapAtZero)
{
  const double l0 = 1.0, a0 = 0.4;
  for (double psi : {-1.2, -0.5, 0.0, 0.52, 1.5})
    for (double omega : {0.1, 1.0, 3.5, -4.0, 30.0}) {
      const double rx = l0 * std::cos(a0 + omega), ry = l0 * std::sin(a0 + omega);
      const FaceKinematics f = face_kinematics(rx, ry, l0, a0, psi, omega, omega);
      EXPECT_NEAR(f.g, 0.0, 1e-13) << "psi " << psi << " omega " << omega;
    }
}

TEST(FaceContact, SlidingAlongTheFaceIsFreeClosingIsResisted)
{
  // a bond at 30 degrees to the face normal (the 30-degree crack of the
  // biaxial plate): sliding along the face shortens the bond, so a contact
  // along the line of centres would push back; this one does not
  const double l0 = 1.0, a0 = 0.0, psi = PI / 6.0;
  const double nx = std::cos(psi), ny = std::sin(psi);
  const double tx = -ny, ty = nx;
  for (double slide : {-0.02, -0.005, 0.005, 0.02}) {
    const double rx = l0 + slide * tx, ry = slide * ty;
    const FaceKinematics f = face_kinematics(rx, ry, l0, a0, psi, 0.0, 0.0);
    EXPECT_NEAR(f.g, 0.0, 1e-15) << "slide " << slide;
    if (slide > 0) {
      EXPECT_LT(std::hypot(rx, ry), l0);    // the bond is shorter
    }
  }
  const double close = -0.01;
  const FaceKinematics f = face_kinematics(l0 + close * nx, close * ny, l0, a0, psi, 0.0, 0.0);
  EXPECT_NEAR(f.g, close, 1e-15);
  const ContactLoads L = face_loads(f, 1.0e4 * f.g);
  // i is pushed back along -n, away from j
  EXPECT_NEAR(L.fx, 1.0e4 * close * nx, 1e-9);
  EXPECT_NEAR(L.fy, 1.0e4 * close * ny, 1e-9);
}

TEST(FaceContact, AngleOfTheFaceIsPackedIntoTheFlagsExactly)
{
  using LAMMPS_NS::BrittleState;
  double worst = 0.0;
  for (int q = -1000; q <= 1000; q++) {
    const double psi = 0.5 * PI * q / 1000.0;
    const int flags = BrittleState::face_flags(psi);
    EXPECT_TRUE(flags & BrittleState::FACE);
    EXPECT_FALSE(flags & (BrittleState::BROKEN | BrittleState::NO_CONTACT | BrittleState::DROPPED));
    EXPECT_GE(flags, 0);
    worst = std::max(worst, std::fabs(BrittleState::face_psi(flags | 7) - psi));
  }
  std::printf("face angle: max packing error %.2e rad\n", worst);
  EXPECT_LT(worst, 4e-7);
  // the normal is turned to point from i's side to j's: cos(psi) >= 0
  for (double ang : {0.3, 2.0, -2.9, 3.1})
    EXPECT_LE(std::fabs(face_angle(std::cos(ang), std::sin(ang), 0.2, 0.1)), 0.5 * PI);
  EXPECT_NEAR(face_angle(std::cos(2.5), std::sin(2.5), 0.0, 0.0), 2.5 - PI, 1e-15);
}

// the face gap's linear row is its derivative at the present configuration
TEST(FaceContact, LinearRowIsTheDerivativeOfTheGap)
{
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> angle(-PI, PI), psi_of(-1.4, 1.4), len(0.5, 2.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; trial++) {
    const double a = angle(gen), psi = psi_of(gen), l0 = len(gen), th_i = 0.3, th_j = -1.1;
    const double a0 = a - 0.5 * (th_i + th_j);
    const double rx = l0 * std::cos(a) * 0.98, ry = l0 * std::sin(a) * 0.98;
    const FaceKinematics f0 = face_kinematics(rx, ry, l0, a0, psi, th_i, th_j);
    double row[6];
    face_linear_row(f0, row);
    const double h = 1e-6;
    for (int q = 0; q < 6; q++) {
      double dp[6] = {0, 0, 0, 0, 0, 0}, dm[6] = {0, 0, 0, 0, 0, 0};
      dp[q] = h;
      dm[q] = -h;
      auto gap = [&](const double *d) {
        return face_kinematics(rx + d[3] - d[0], ry + d[4] - d[1], l0, a0, psi, th_i + d[2],
                               th_j + d[5]).g;
      };
      worst = std::max(worst, std::fabs((gap(dp) - gap(dm)) / (2 * h) - row[q]));
    }
  }
  std::printf("face gap row against central differences: largest error %.2e\n", worst);
  EXPECT_LT(worst, 1e-8);
}
