// Patch tests of the pair criterion (MODEL.md section 3): under any
// homogeneous strain, at any lattice angle, every pair of adjacent bonds
// returns the principal stresses and axis of the continuum stress.
#include "brittle_contact_law.h"
#include "brittle_pair_criterion.h"

#include <gtest/gtest.h>
#include <cmath>
#include <random>

using namespace BrittleDEM;

namespace {
struct Strain {
  double xx, yy, xy;
};

// the 6 bonds of a disk of a lattice at angle phi under a homogeneous
// small strain with no rotation (disks do not rotate: moment equilibrium):
// dn = d e.eps.e, dt = d t.eps.e, the linear limit the criterion is for
void lattice_bonds(double phi, const Strain &eps, double E, double nu, double d, double h,
                   BondSample out[6])
{
  const ContactStiffness c = hex_lattice_stiffness(E, nu, h);
  for (int b = 0; b < 6; b++) {
    const double a0 = phi + b * PI / 3.0;
    const double ex = std::cos(a0), ey = std::sin(a0);
    const double gx = eps.xx * ex + eps.xy * ey, gy = eps.xy * ex + eps.yy * ey;    // eps.e
    const double dn = d * (ex * gx + ey * gy), dt = d * (-ey * gx + ex * gy);
    out[b] = {ex, ey, c.kn * dn, c.kt * dt, dn, dt};
  }
}

struct Principal {
  double s1, s2;    // s1: the principal stress whose axis is within 45 deg of n
  double ax, ay;    // its axis
};

Principal continuum(const Strain &eps, double E, double nu, double nx, double ny)
{
  const double f = E / (1.0 - nu * nu);
  const double sxx = f * (eps.xx + nu * eps.yy), syy = f * (eps.yy + nu * eps.xx);
  const double sxy = E / (1.0 + nu) * eps.xy;
  const double mean = 0.5 * (sxx + syy), rad = std::hypot(0.5 * (sxx - syy), sxy);
  const double th = 0.5 * std::atan2(2.0 * sxy, sxx - syy);    // axis of the larger one
  Principal p{mean + rad, mean - rad, std::cos(th), std::sin(th)};
  // at a tie (both axes 45 degrees from n) the criterion takes the larger
  if (std::fabs(p.ax * nx + p.ay * ny) < std::sqrt(0.5) - 1e-9) {
    std::swap(p.s1, p.s2);
    p.ax = -std::sin(th);
    p.ay = std::cos(th);
  }
  return p;
}

double check_patch(double phi, const Strain &eps, double nu)
{
  const double E = 3.0e10, d = 1.0e-3, h = 2.0e-3;
  BondSample b[6];
  lattice_bonds(phi, eps, E, nu, d, h, b);
  double worst = 0.0;
  for (int k = 0; k < 6; k++) {
    const PairStress p = pair_stress(b[k], b[(k + 1) % 6], d, h, E, nu);
    const double beta = principal_angle(p);
    const Principal c = continuum(eps, E, nu, p.nx, p.ny);
    const double scale = std::max(std::fabs(c.s1), std::fabs(c.s2));
    // axis: n turned by beta towards t = e_kj - e_ki
    const double tx = b[(k + 1) % 6].ex - b[k].ex, ty = b[(k + 1) % 6].ey - b[k].ey;
    const double tn = std::hypot(tx, ty);
    const double ax = std::cos(beta) * p.nx + std::sin(beta) * tx / tn;
    const double ay = std::cos(beta) * p.ny + std::sin(beta) * ty / tn;
    const double axis_err = std::fabs(ax * c.ay - ay * c.ax);    // sine of the angle between
    const bool degenerate = std::fabs(c.s1 - c.s2) < 1e-6 * scale;    // any axis is principal
    const bool finite = std::isfinite(p.s_I) && std::isfinite(p.s_II) && std::isfinite(beta) &&
        std::isfinite(p.K_tt);
    if (!finite) return INFINITY;
    worst = std::max({worst, std::fabs(p.s_I - c.s1) / scale, std::fabs(p.s_II - c.s2) / scale,
                      degenerate ? 0.0 : axis_err});
  }
  return worst;
}
}    // namespace

TEST(PairCriterion, PatchTestReturnsTheContinuumPrincipalStresses)
{
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double eps = 1e-4;
  for (double phi : {0.0, PI / 12.0, PI / 6.0})
    for (double nu : {-0.5, 0.0, 1.0 / 7.0, 0.25, 1.0 / 3.0}) {
      double worst = 0.0;
      // uniaxial, biaxial, isotropic (s_t = 0, any axis), pure shear, random
      std::vector<Strain> cases = {{eps, 0, 0}, {0, eps, 0}, {eps, eps, 0}, {eps, -eps, 0},
                                   {0, 0, eps}, {eps, 0.3 * eps, -0.7 * eps}};
      // pure shear in the frame of the first pair: A = s_tt - s_nn = 0
      const double an = phi + PI / 6.0, g = eps;
      cases.push_back({-g * std::sin(2 * an), g * std::sin(2 * an), g * std::cos(2 * an)});
      for (int r = 0; r < 200; r++) cases.push_back({eps * u(rng), eps * u(rng), eps * u(rng)});
      for (const Strain &s : cases) worst = std::max(worst, check_patch(phi, s, nu));
      std::printf("phi %.4f nu %+.4f: %zu strains, max relative error of s_I, s_II, axis %.2e\n",
                  phi, nu, cases.size(), worst);
      EXPECT_LT(worst, 1e-9);
    }
}

// The Cartesian tensor of every pair (the mean a tip pair reads, pairs tip)
// is the continuum stress, and reading it across any pair's line returns
// that pair's own s_I: at every angle, for random homogeneous strains.
TEST(PairCriterion, PairTensorIsTheContinuumStressAndReadsBackEveryPair)
{
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double E = 3.0e10, d = 1.0e-3, h = 2.0e-3, eps = 1e-4;
  double worst = 0.0;
  for (double phi : {0.0, 0.1, PI / 12.0, PI / 6.0, 1.0})
    for (double nu : {-0.5, 1.0 / 7.0, 1.0 / 3.0})
      for (int r = 0; r < 50; r++) {
        const Strain s{eps * u(rng), eps * u(rng), eps * u(rng)};
        const double f = E / (1.0 - nu * nu);
        const double sxx = f * (s.xx + nu * s.yy), syy = f * (s.yy + nu * s.xx),
                     sxy = E / (1.0 + nu) * s.xy;
        const double scale = std::hypot(sxx, syy, sxy);
        BondSample b[6];
        lattice_bonds(phi, s, E, nu, d, h, b);
        for (int k = 0; k < 6; k++) {
          const PairStress p = pair_stress(b[k], b[(k + 1) % 6], d, h, E, nu);
          const StressTensor t = stress_tensor(p);
          worst = std::max({worst, std::fabs(t.xx - sxx) / scale, std::fabs(t.yy - syy) / scale,
                            std::fabs(t.xy - sxy) / scale});
          for (int q = 0; q < 6; q++) {
            const PairStress o = pair_stress(b[q], b[(q + 1) % 6], d, h, E, nu);
            const PairStress back = stress_across(t, o.nx, o.ny, std::sqrt(0.5 * PI * d));
            worst = std::max({worst, std::fabs(back.s_I - o.s_I) / scale,
                              std::fabs(back.s_n - o.s_n) / scale,
                              std::fabs(back.s_t - o.s_t) / scale,
                              std::fabs(back.K_tt - o.K_tt) / (scale * std::sqrt(d))});
          }
        }
      }
  std::printf("max relative error of the pair tensor and of reading it back %.2e\n", worst);
  EXPECT_LT(worst, 1e-9);
}
