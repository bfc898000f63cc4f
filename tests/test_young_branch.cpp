// pairs track's young branches (tip_integral kinked/t) against exact
// answers: the kink functions (brittle_kink_functions.h) at theta = 0 and
// in their first-order limit (Cotterell and Rice), with the parity of each;
// the T stress of a tip (brittle_tip_tstress.h) read from the exact
// Williams field of a crack in the lattice.
#include "brittle_hex_lattice.h"
#include "brittle_kink_functions.h"
#include "brittle_tip_tstress.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

using namespace BrittleDEM;

namespace {
const double PI = 3.14159265358979323846;

// Cotterell and Rice's first-order functions, exact to first order in theta
void first_order(double th, double F[2][2])
{
  const double c = 0.5 * std::cos(0.5 * th);
  F[0][0] = c * (1.0 + std::cos(th));
  F[0][1] = -3.0 * c * std::sin(th);
  F[1][0] = c * std::sin(th);
  F[1][1] = c * (3.0 * std::cos(th) - 1.0);
}
}    // namespace

TEST(KinkFunctions, StraightExtensionIsTheIdentity)
{
  const KinkFunctions f = kink_functions(0.0);
  EXPECT_EQ(f.F[0][0], 1.0);
  EXPECT_EQ(f.F[1][1], 1.0);
  EXPECT_EQ(f.F[0][1], 0.0);
  EXPECT_EQ(f.F[1][0], 0.0);
  EXPECT_EQ(f.G[0], 0.0);
  EXPECT_EQ(f.G[1], 0.0);
}

TEST(KinkFunctions, FirstOrderLimitAndParity)
{
  // the first-order functions differ by O(theta^2): within 2e-3 at 5 deg and
  // 5e-3 at 10 deg (the finite-element table: 3e-3 at 10 deg)
  for (double deg : {2.5, 5.0, 10.0}) {
    const double th = deg * PI / 180.0;
    const KinkFunctions f = kink_functions(th), g = kink_functions(-th);
    double F1[2][2];
    first_order(th, F1);
    for (int p = 0; p < 2; p++)
      for (int q = 0; q < 2; q++)
        EXPECT_LT(std::fabs(f.F[p][q] - F1[p][q]), deg <= 5.0 ? 2e-3 : 5e-3) << deg << " deg, F" << p << q;
    // F_I,I, F_II,II and G_I even, the others odd
    EXPECT_EQ(g.F[0][0], f.F[0][0]);
    EXPECT_EQ(g.F[1][1], f.F[1][1]);
    EXPECT_EQ(g.G[0], f.G[0]);
    EXPECT_EQ(g.F[0][1], -f.F[0][1]);
    EXPECT_EQ(g.F[1][0], -f.F[1][0]);
    EXPECT_EQ(g.G[1], -f.G[1]);
    // the T term vanishes with the kink
    EXPECT_LT(std::fabs(f.G[1]), 2.0 * th);
    EXPECT_LT(std::fabs(f.G[0]), 2.0 * th * th);
  }
}

TEST(KinkFunctions, SmoothAcrossTheTable)
{
  // the cubics through the table join without jumps: a step of 0.01 deg
  // changes no value by more than 1e-3 anywhere from 0 to 90 deg
  KinkFunctions prev = kink_functions(0.0);
  for (int k = 1; k <= 9000; k++) {
    const KinkFunctions f = kink_functions(k * 0.01 * PI / 180.0);
    for (int p = 0; p < 2; p++) {
      for (int q = 0; q < 2; q++) EXPECT_LT(std::fabs(f.F[p][q] - prev.F[p][q]), 1e-3) << k * 0.01 << " deg";
      EXPECT_LT(std::fabs(f.G[p] - prev.G[p]), 1e-3) << k * 0.01 << " deg";
    }
    prev = f;
  }
}

namespace {
// the intact triangles of a hexagonal lattice (spacing 1, angle phi) within
// radius R of a crack tip at the origin, the crack along -x: triangles with
// an edge that crosses y = 0 at x < 0 are left out
std::vector<TStressTriangle> lattice_triangles(double phi, double R)
{
  const HexLattice L = HexLattice::with_centroid_at(1.0, phi, 0.0, 0.0);
  std::vector<double> xy;
  const int n = (int) (R * 1.2) + 2;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++) {
      const double x = L.ox + i * L.e1x + j * L.e2x, y = L.oy + i * L.e1y + j * L.e2y;
      if (std::hypot(x, y) <= R) xy.insert(xy.end(), {x, y});
    }
  const int m = (int) xy.size() / 2;
  auto bonded = [&](int a, int b) {
    return std::fabs(std::hypot(xy[2 * a] - xy[2 * b], xy[2 * a + 1] - xy[2 * b + 1]) - 1.0) < 1e-9;
  };
  auto cut = [&](int a, int b) {
    const double ya = xy[2 * a + 1], yb = xy[2 * b + 1];
    if ((ya > 0) == (yb > 0)) return false;
    const double x = xy[2 * a] + (xy[2 * b] - xy[2 * a]) * ya / (ya - yb);
    return x < 0.0;
  };
  std::vector<TStressTriangle> out;
  for (int a = 0; a < m; a++)
    for (int b = a + 1; b < m; b++) {
      if (!bonded(a, b)) continue;
      for (int c = b + 1; c < m; c++) {
        if (!bonded(a, c) || !bonded(b, c) || cut(a, b) || cut(a, c) || cut(b, c)) continue;
        TStressTriangle t{};
        const int v[3] = {a, b, c};
        for (int k = 0; k < 3; k++) {
          t.disk[k] = v[k];
          t.x[k] = xy[2 * v[k]];
          t.y[k] = xy[2 * v[k] + 1];
        }
        out.push_back(t);
      }
    }
  return out;
}

// plane-stress Williams field of the crack along -x: K_I, K_II and T
void williams(double x, double y, double KI, double KII, double T, double E, double nu, double &ux, double &uy)
{
  const double mu = E / (2.0 * (1.0 + nu)), kappa = (3.0 - nu) / (1.0 + nu);
  const double r = std::hypot(x, y), th = std::atan2(y, x), f = std::sqrt(r / (2.0 * PI)) / (2.0 * mu);
  ux = f * (KI * std::cos(0.5 * th) * (kappa - std::cos(th)) + KII * std::sin(0.5 * th) * (kappa + 2.0 + std::cos(th))) +
      T * x / E;
  uy = f * (KI * std::sin(0.5 * th) * (kappa - std::cos(th)) - KII * std::cos(0.5 * th) * (kappa - 2.0 + std::cos(th))) -
      nu * T * y / E;
}

double read_t(double phi, double KI, double KII, double T)
{
  const double E = 1.0e4, nu = 1.0 / 7.0;
  const std::vector<TStressTriangle> tris = lattice_triangles(phi, 9.0);
  std::map<int, std::pair<double, double>> at;    // disk -> position
  for (const TStressTriangle &t : tris)
    for (int a = 0; a < 3; a++) at[t.disk[a]] = {t.x[a], t.y[a]};
  std::vector<int> disk;
  std::vector<double> w;
  EXPECT_TRUE(tstress_weights(0.0, 0.0, 1.0, 0.0, 2.0, 6.0, E, nu, tris, disk, w));
  double sum = 0.0;
  for (size_t q = 0; q < disk.size(); q++) {
    double ux, uy;
    williams(at[disk[q]].first, at[disk[q]].second, KI, KII, T, E, nu, ux, uy);
    sum += w[2 * q] * ux + w[2 * q + 1] * uy;
  }
  return sum;
}
}    // namespace

TEST(TStress, UniformStressIsReadExactly)
{
  // an affine field is exact on the lattice's triangles and a Williams term
  for (double phi : {0.0, 0.3, PI / 6}) EXPECT_NEAR(read_t(phi, 0.0, 0.0, 1.0), 1.0, 1e-9) << "phi " << phi;
}

TEST(TStress, KFieldAddsLittle)
{
  // the singular terms on the lattice's triangles (linear interpolation of
  // the r^1/2 displacements) leak into T: within 0.2% of K / sqrt(d) at
  // any angle (measured 0.04-0.05%), and T itself comes back on top of it
  for (double phi : {0.0, 0.3, PI / 6}) {
    const double t0 = read_t(phi, 1.0, 0.5, 0.0), t1 = read_t(phi, 1.0, 0.5, 0.3);
    std::printf("phi %.3f: T read %.5f in the K field alone, %.5f with T = 0.3\n", phi, t0, t1);
    EXPECT_LT(std::fabs(t0), 2e-3) << "phi " << phi;
    EXPECT_NEAR(t1 - t0, 0.3, 1e-9) << "phi " << phi;
  }
}
