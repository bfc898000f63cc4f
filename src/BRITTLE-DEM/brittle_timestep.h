/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: critical time step of velocity Verlet for bonded disks.

   Pure functions, no LAMMPS types. A bond's energy is
     U = kn dn^2/2 + kt dt^2/2,  dn = e.(u_j - u_i),
     dt = [t.u_j - (l0/2) th_j] - [t.u_i + (l0/2) th_i]   (linearised),
   each bracket a function of one disk's own (x, y, theta). With
   (a - b)^2 <= 2 a^2 + 2 b^2, the energy of any motion is at most twice
   the sum over disks of the energy that disk's motion alone stores, so

     w_max^2 <= 2 max_i lambda_max(M_i^-1/2 K_ii M_i^-1/2),

   K_ii the disk's own 3x3 block of the stiffness in (x, y, theta) and
   M_i = diag(m, m, I), I = m r^2/2 (a disc). This is a true upper bound
   for any bond network: chains, free edges, single bonds, broken bonds.
   It is exact for a chain's zone-edge mode and for the spin mode of a
   hexagonal lattice, which limits the step there for nu < 0.2; for
   0.2 < nu < 1/3 it is at most 8% (in dt) below the lattice's true limit.

   Damping: the dampers (cn along e, ct along t) have the stiffness's
   structure, so the same argument bounds the modal damping rate by
   c_max = 2 lambda_max(M_i^-1/2 C_ii M_i^-1/2). LAMMPS's velocity Verlet,
   whose forces at step n+1 see the half-step velocities, is stable for
   w dt < 2 (sqrt(1 + zeta^2) - zeta), zeta = c / (2 w) (exact for one
   mode, tests/test_timestep.cpp); that limit falls with both w and c, so
   w_max and c_max give a step below every mode's limit. (For dampers not
   proportional to the stiffness the modes couple; the bound is then a
   very good estimate rather than a proof.)
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIMESTEP_H
#define BRITTLE_TIMESTEP_H

#include <cmath>

namespace BrittleDEM {

inline double disc_inertia(double m, double r) { return 0.5 * m * r * r; }

// a disc's |f|^2/m + tau_z^2/I (tau null: no torque): its part of the
// modified energy velocity Verlet conserves, -dt^2/8 times this summed
// (compute brittle/energy's 7th term; fix brittle/break's rebooking)
inline double force_square(const double *f, const double *tau, double m, double r)
{
  return (f[0] * f[0] + f[1] * f[1]) / m + (tau ? tau[2] * tau[2] / disc_inertia(m, r) : 0.0);
}

// velocity Verlet is stable for dt < 2 / w; infinity without stiffness;
// with the damping rate c (zeta = c / 2w), for dt < 2 (sqrt(1 + zeta^2) - zeta) / w
inline double critical_step(double w2, double c = 0.0)
{
  if (!(w2 > 0.0)) return INFINITY;
  const double w = std::sqrt(w2), zeta = 0.5 * c / w;
  return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / w;
}

// a symmetric 3x3 matrix in (x, y, theta)
struct Sym3 {
  double xx = 0.0, xy = 0.0, yy = 0.0, xt = 0.0, yt = 0.0, tt = 0.0;
};

// largest eigenvalue of a symmetric 3x3 matrix (trigonometric closed form),
// and the share of its eigenvector in the third component (theta)
struct Eigen3Top {
  double value;
  double theta_share;
};

inline Eigen3Top largest_eigen(const Sym3 &a)
{
  const double q = (a.xx + a.yy + a.tt) / 3.0;
  const double off = a.xy * a.xy + a.xt * a.xt + a.yt * a.yt;
  const double p2 = (a.xx - q) * (a.xx - q) + (a.yy - q) * (a.yy - q) + (a.tt - q) * (a.tt - q) +
      2.0 * off;
  double lam;
  if (!(p2 > 0.0)) {
    lam = q;    // a multiple of the identity
  } else {
    const double p = std::sqrt(p2 / 6.0);
    const double bxx = (a.xx - q) / p, byy = (a.yy - q) / p, btt = (a.tt - q) / p;
    const double bxy = a.xy / p, bxt = a.xt / p, byt = a.yt / p;
    double r = 0.5 * (bxx * (byy * btt - byt * byt) - bxy * (bxy * btt - byt * bxt) +
                      bxt * (bxy * byt - byy * bxt));
    r = r < -1.0 ? -1.0 : (r > 1.0 ? 1.0 : r);
    lam = q + 2.0 * p * std::cos(std::acos(r) / 3.0);
  }
  // eigenvector: the largest cross product of two rows of (a - lam I)
  const double r0[3] = {a.xx - lam, a.xy, a.xt}, r1[3] = {a.xy, a.yy - lam, a.yt},
               r2[3] = {a.xt, a.yt, a.tt - lam};
  const double *rows[3][2] = {{r0, r1}, {r0, r2}, {r1, r2}};
  double best[3] = {0.0, 0.0, 1.0}, best_n = 0.0;
  for (auto &pr : rows) {
    const double *u = pr[0], *v = pr[1];
    const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    const double n = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (n > best_n) {
      best_n = n;
      for (int k = 0; k < 3; k++) best[k] = c[k];
    }
  }
  // a repeated top eigenvalue leaves every cross product ~0: any vector of
  // its space will do, and theta's share is then read off the diagonal
  const double share = best_n > 0.0 ? best[2] * best[2] / best_n : (a.tt >= lam ? 1.0 : 0.0);
  return {lam, share};
}

// The bound of one disk: its own blocks of the stiffness and damping.
struct DiskFrequencies {
  Sym3 k, c;    // not yet mass-scaled

  // a bond along the unit vector (ex, ey) from the disk, reference length
  // l0 (lever l0/2 of the tangential force), stiffnesses and dampers
  void add_bond(double kn, double kt, double l0, double ex, double ey, double cn = 0.0,
                double ct = 0.0)
  {
    add(k, kn, kt, 0.5 * l0, ex, ey);
    add(c, cn, ct, 0.5 * l0, ex, ey);
  }
  // a bond whose direction is unknown (its partner is not on this rank):
  // kn (e.u)^2 + kt (t.u + L th)^2 <= max(kn, 2 kt) |u|^2 + 2 kt L^2 th^2
  void add_bond_any_direction(double kn, double kt, double l0, double cn = 0.0, double ct = 0.0)
  {
    add_diagonal(k, std::fmax(kn, 2.0 * kt), 2.0 * kt * 0.25 * l0 * l0);
    add_diagonal(c, std::fmax(cn, 2.0 * ct), 2.0 * ct * 0.25 * l0 * l0);
  }
  // the bound for mass m and disc radius r
  struct Bound {
    double w2, c;        // bounds on w^2 and on the damping rate
    bool rotation;       // the top mode is mostly spin
    double dt() const { return critical_step(w2, c); }
  };
  Bound bound(double m, double r) const
  {
    const double I = disc_inertia(m, r);
    const Eigen3Top kw = largest_eigen(scaled(k, m, I));
    const Eigen3Top cw = largest_eigen(scaled(c, m, I));
    return {2.0 * kw.value, 2.0 * cw.value, kw.theta_share > 0.5};
  }

 private:
  static void add(Sym3 &s, double a_n, double a_t, double lever, double ex, double ey)
  {
    const double tx = -ey, ty = ex;
    s.xx += a_n * ex * ex + a_t * tx * tx;
    s.xy += a_n * ex * ey + a_t * tx * ty;
    s.yy += a_n * ey * ey + a_t * ty * ty;
    s.xt += a_t * lever * tx;
    s.yt += a_t * lever * ty;
    s.tt += a_t * lever * lever;
  }
  static void add_diagonal(Sym3 &s, double uu, double tt)
  {
    s.xx += uu;
    s.yy += uu;
    s.tt += tt;
  }
  static Sym3 scaled(const Sym3 &s, double m, double I)
  {
    const double rm = 1.0 / m, rmi = 1.0 / std::sqrt(m * I), ri = 1.0 / I;
    Sym3 o;
    o.xx = s.xx * rm;
    o.xy = s.xy * rm;
    o.yy = s.yy * rm;
    o.xt = s.xt * rmi;
    o.yt = s.yt * rmi;
    o.tt = s.tt * ri;
    return o;
  }
};

}    // namespace BrittleDEM

#endif
