// The pieces of pairs track against exact answers: the MTS kink
// (brittle_mts.h) against the closed form of MODEL.md 4 and the hoop
// stress's stationarity; the interaction integral (brittle_tip_integral.h)
// on fields whose K is known; the tracker's exits (brittle_crack_tracker.h)
// following a straight line at any lattice angle.
#include "brittle_crack_tracker.h"
#include "brittle_hex_lattice.h"
#include "brittle_mts.h"
#include "brittle_tip_integral.h"

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

using namespace BrittleDEM;

namespace {
const double PI = 3.14159265358979323846;

// the hoop stress intensity at angle th of a tip with K_I, K_II
double hoop(double KI, double KII, double th)
{
  const double c = std::cos(0.5 * th);
  return c * (KI * c * c - 1.5 * KII * std::sin(th));
}

// disks of a hexagonal lattice of spacing 1 at angle phi within radius R of
// the origin, shifted so that the origin is a triangle's centroid
struct Patch {
  std::vector<double> xy;
  std::vector<int> ends;
};

Patch hex_patch(double phi, double R)
{
  Patch p;
  const HexLattice L = HexLattice::with_centroid_at(1.0, phi, 0.0, 0.0);
  const int n = (int) (R * 1.2) + 2;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++) {
      const double x = L.ox + i * L.e1x + j * L.e2x, y = L.oy + i * L.e1y + j * L.e2y;
      if (std::hypot(x, y) <= R) p.xy.insert(p.xy.end(), {x, y});
    }
  const int m = (int) p.xy.size() / 2;
  for (int a = 0; a < m; a++)
    for (int b = a + 1; b < m; b++)
      if (std::fabs(std::hypot(p.xy[2 * a] - p.xy[2 * b], p.xy[2 * a + 1] - p.xy[2 * b + 1]) - 1.0) < 1e-9)
        p.ends.insert(p.ends.end(), {a, b});
  return p;
}
}    // namespace

TEST(MtsKink, ModeIGoesStraight)
{
  const MtsKink k = mts_kink(2.0, 0.0);
  EXPECT_EQ(k.theta, 0.0);
  EXPECT_EQ(k.K_eq, 2.0);
}

TEST(MtsKink, ClosedFormOfModel4)
{
  // MODEL.md 4: th0 = asin(K_II / s) - acos(K_I / s), s = sqrt(K_I^2 + 9 K_II^2)
  for (double r : {-2.0, -0.529, -0.1, 0.05, 0.529, 1.0, 3.0}) {
    const double KI = 1.3, KII = r * KI, s = std::sqrt(KI * KI + 9 * KII * KII);
    const double th0 = r > 0 ? std::asin(KII / s) - std::acos(KI / s) : -(std::asin(-KII / s) - std::acos(KI / s));
    const MtsKink k = mts_kink(KI, KII);
    EXPECT_NEAR(k.theta, th0, 1e-12) << "K_II/K_I = " << r;
    EXPECT_NEAR(k.K_eq, hoop(KI, KII, th0), 1e-12);
    // a maximum of the hoop stress: larger than at +-1e-4 and stationary
    const double h = 1e-5;
    EXPECT_GT(k.K_eq, hoop(KI, KII, k.theta + 1e-4));
    EXPECT_GT(k.K_eq, hoop(KI, KII, k.theta - 1e-4));
    EXPECT_NEAR((hoop(KI, KII, k.theta + h) - hoop(KI, KII, k.theta - h)) / (2 * h), 0.0, 1e-8);
  }
  // the beam of MODEL.md 5.2: K_II/K_I = 0.529 kinks by -41.4 degrees
  EXPECT_NEAR(mts_kink(1.0, 0.529).theta * 180 / PI, -41.4, 0.05);
}

TEST(MtsKink, ModeIILimit)
{
  // K_I -> 0+: theta -> -acos(1/3) = -70.53 deg, K_eq -> 2 K_II / sqrt(3)
  const MtsKink k = mts_kink(1e-9, 1.0);
  EXPECT_NEAR(k.theta, -std::acos(1.0 / 3.0), 1e-6);
  EXPECT_NEAR(k.K_eq, 2.0 / std::sqrt(3.0), 1e-6);
  // a closed tip (K_I <= 0, faces in frictionless contact) is in pure mode II
  for (double KI : {0.0, -0.5}) {
    const MtsKink c = mts_kink(KI, -2.0);
    EXPECT_NEAR(c.theta, std::acos(1.0 / 3.0), 1e-12);
    EXPECT_NEAR(c.K_eq, 4.0 / std::sqrt(3.0), 1e-12);
  }
}

// A uniform stress along the crack (the T-stress) has no K: its traction on
// the auxiliary crack's faces vanishes, so the interaction integral does too.
TEST(TipIntegral, UniformStressAlongTheCrackHasNoK)
{
  const double E = 2.0, nu = 0.25;
  for (double phi : {0.0, 0.3, PI / 6}) {
    const Patch p = hex_patch(phi, 10.0);
    CrackTracker tracker(p.xy, p.ends);
    // strain of a uniaxial stress s11 = 1e-3 E along x1 = (cos 0.2, sin 0.2)
    const double c = std::cos(0.2), s = std::sin(0.2), e = 1e-3;
    std::vector<double> u(3 * p.xy.size() / 2);
    for (size_t k = 0; k < p.xy.size() / 2; k++) {
      const double x1 = c * p.xy[2 * k] + s * p.xy[2 * k + 1], x2 = -s * p.xy[2 * k] + c * p.xy[2 * k + 1];
      const double u1 = e * x1, u2 = -nu * e * x2;
      u[3 * k] = c * u1 - s * u2;
      u[3 * k + 1] = s * u1 + c * u2;
    }
    TipIntegral integral({0.0, 0.0, c, s}, {2.0, 6.0}, E, nu);
    for (const auto &t : tracker.triangles()) {
      TipTriangle tt;
      for (int a = 0; a < 3; a++) {
        tt.x[a] = p.xy[2 * t.v[a]];
        tt.y[a] = p.xy[2 * t.v[a] + 1];
        tt.ux[a] = u[3 * t.v[a]];
        tt.uy[a] = u[3 * t.v[a] + 1];
      }
      integral.add(tt);
    }
    // against the K that the same stress across the crack would give at
    // r = 1. K_I vanishes to 1e-3 of it; K_II to 0.4-0.7% (phi 0.3, pi/6),
    // the three-point rule on the triangles that the auxiliary faces cross:
    // 0.1 degrees of kink for a crack of 20 d in a T-stress equal to the load
    const double scale = e * E * std::sqrt(2 * PI);
    EXPECT_LT(std::fabs(integral.result().K_I), 1e-3 * scale) << "phi " << phi;
    EXPECT_LT(std::fabs(integral.result().K_II), 1e-2 * scale) << "phi " << phi;
  }
}

// A crack cut along a line at angle beta, then advanced step by step by the
// tracker's exit rule along the same line, stays within one triangle of it
// at any lattice angle.
TEST(CrackTracker, ExitsFollowAStraightLine)
{
  for (double phi : {0.0, PI / 24, PI / 12, PI / 8, PI / 6, 0.3}) {
    const Patch p = hex_patch(phi, 24.0);
    CrackTracker tracker(p.xy, p.ends);
    const int nl = (int) p.ends.size() / 2;
    std::vector<char> broken(nl, 0);
    // the pre-crack: every link crossing y = 0 for -20 < x < 0 (the origin
    // is a triangle's centroid)
    for (int b = 0; b < nl; b++) {
      const double ya = p.xy[2 * p.ends[2 * b] + 1], yb = p.xy[2 * p.ends[2 * b + 1] + 1];
      const double xa = p.xy[2 * p.ends[2 * b]], xb = p.xy[2 * p.ends[2 * b + 1]];
      if (ya * yb < 0.0) {
        const double x = xa + (xb - xa) * (0 - ya) / (yb - ya);
        if (x > -20.0 && x < 0.0) broken[b] = 1;
      }
    }
    tracker.update(broken);
    int tip = -1;
    for (int t = 0; t < (int) tracker.triangles().size(); t++)
      if (tracker.broken_edges(t) == 1 && std::hypot(tracker.triangles()[t].cx, tracker.triangles()[t].cy) < 0.6)
        tip = t;
    ASSERT_GE(tip, 0) << "phi " << phi;
    CrackTracker::Line l = tracker.line_at(tip);
    EXPECT_NEAR(l.tx, 1.0, 1e-3) << "phi " << phi;
    EXPECT_NEAR(l.py, 0.0, 0.3) << "phi " << phi;
    double worst = 0.0;
    for (int step = 0; step < 30; step++) {
      const CrackTracker::Advance a = tracker.advance(tip, l, 1.0, 0.0);
      ASSERT_GE(a.exit, 0);
      broken[a.exit] = 1;
      tracker.store(a.exit, a.line);
      tracker.update(broken);
      int next = -1;
      for (int t = 0; t < (int) tracker.triangles().size(); t++) {
        const auto &tr = tracker.triangles()[t];
        if (tracker.broken_edges(t) == 1 && (tr.e[0] == a.exit || tr.e[1] == a.exit || tr.e[2] == a.exit))
          next = t;
      }
      ASSERT_GE(next, 0) << "phi " << phi << " step " << step;
      tip = next;
      l = tracker.line_at(tip);
      // the broken link's midpoint: where a rupture is recorded
      const int a0 = p.ends[2 * a.exit], a1 = p.ends[2 * a.exit + 1];
      worst = std::max(worst, std::fabs(0.5 * (p.xy[2 * a0 + 1] + p.xy[2 * a1 + 1])));
    }
    // issue 14's bound for a mode-I crack: within 1 d of its line
    EXPECT_LT(worst, 1.0) << "phi " << phi;
    EXPECT_GT(tracker.triangles()[tip].cx, 12.0) << "phi " << phi;    // it went forwards
  }
}
