/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: contact law of two bonded disks (MODEL.md section 2).

   Pure functions of plain numbers, no LAMMPS types, so that the bond
   style, the breaking criterion and a future implicit solver share one
   definition of the law.
------------------------------------------------------------------------- */

#ifndef BRITTLE_CONTACT_LAW_H
#define BRITTLE_CONTACT_LAW_H

#include <cmath>

namespace BrittleDEM {

constexpr double PI = 3.14159265358979323846;
constexpr double SQRT3 = 1.73205080756887729353;

// Poisson's ratio range of a plane-stress hexagonal lattice: (-1, 1/3].
constexpr double NU_MIN = -1.0;
constexpr double NU_MAX = 1.0 / 3.0;

inline bool poisson_ratio_representable(double nu)
{
  // a tiny tolerance lets 1/3 typed as 0.333333333333 count as the limit
  return nu > NU_MIN && nu <= NU_MAX + 1e-12;
}

// Eq. 1 (Griffiths & Mustoe): contact stiffnesses of the equivalent lattice.
struct ContactStiffness {
  double kn, kt;
};

inline ContactStiffness hex_lattice_stiffness(double E, double nu, double h)
{
  const double kn = E * h / (SQRT3 * (1.0 - nu));
  double kt = kn * (1.0 - 3.0 * nu) / (1.0 + nu);
  if (kt < 0.0) kt = 0.0;    // only round-off below nu = 1/3
  return {kn, kt};
}

// Inverse of eq. 1: the continuum constants a lattice of (kn, kt) represents.
inline double hex_lattice_poisson(double kn, double kt) { return (kn - kt) / (3.0 * kn + kt); }
inline double hex_lattice_young(double kn, double kt, double h)
{
  return SQRT3 * kn * (1.0 - hex_lattice_poisson(kn, kt)) / h;
}

// Wrap an angle into (-pi, pi].
inline double wrap_angle(double a)
{
  if (a > -PI && a <= PI) return a;    // the common case, as remainder() would give it
  double w = std::remainder(a, 2.0 * PI);    // in [-pi, pi]
  if (w <= -PI) w += 2.0 * PI;
  return w;
}

// Geometry and relative displacements of the bond i -> j.
struct ContactKinematics {
  double l;         // current length
  double ex, ey;    // unit vector from i to j
  double angle;     // its direction, atan2(ey, ex)
  double dn;        // normal opening, > 0 in tension
  double dt;        // tangential displacement at the contact point
};

// r = x_j - x_i; l0, a0: reference length and angle offset; th_i, th_j:
// rotation angles. a0 is the reference direction minus the mean rotation
// at creation, so dt = 0 there.
inline ContactKinematics contact_kinematics(double rx, double ry, double l0, double a0,
                                            double th_i, double th_j)
{
  ContactKinematics k;
  k.l = std::sqrt(rx * rx + ry * ry);
  k.ex = rx / k.l;
  k.ey = ry / k.l;
  k.angle = std::atan2(ry, rx);
  k.dn = k.l - l0;
  k.dt = l0 * wrap_angle(k.angle - a0 - 0.5 * (th_i + th_j));
  return k;
}

// Time derivatives of dn and dt, from the relative velocity v_j - v_i and
// the spins w_i, w_j (z components).
struct ContactRates {
  double dn_dot, dt_dot;
};

inline ContactRates contact_rates(const ContactKinematics &k, double l0, double dvx, double dvy,
                                  double w_i, double w_j)
{
  const double vn = k.ex * dvx + k.ey * dvy;
  const double vt = -k.ey * dvx + k.ex * dvy;
  return {vn, l0 * (vt / k.l - 0.5 * (w_i + w_j))};
}

// Loads of a normal force N (> 0 pulls i towards j) and a tangential force
// T that act through dn and dt: f = -(N grad dn + T grad dt), so with
// N = dU/d(dn) and T = dU/d(dt) they are the exact derivatives of U.
struct ContactLoads {
  double fx, fy;    // force on i; the force on j is its opposite
  double torque;    // torque on i and, equal, on j
};

inline ContactLoads contact_loads(const ContactKinematics &k, double l0, double N, double T)
{
  const double s = T * l0 / k.l;    // T d(dt)/dx along the tangent
  return {N * k.ex - s * k.ey, N * k.ey + s * k.ex, 0.5 * T * l0};
}

// The contact law linearised about an unstrained bond along (ex, ey) of
// length l0: dn = n . q and dt = t . q for q = (x_i, y_i, theta_i, x_j,
// y_j, theta_j), the small displacements of the two disks. (The quasi-
// static solver's stiffness is kn n n^T + kt t t^T.)
struct LinearRows {
  double n[6], t[6];
};

inline LinearRows linear_rows(double ex, double ey, double l0)
{
  const double tx = -ey, ty = ex, half = 0.5 * l0;
  return {{-ex, -ey, 0.0, ex, ey, 0.0}, {-tx, -ty, -half, tx, ty, -half}};
}

inline double contact_energy(const ContactKinematics &k, double kn, double kt)
{
  return 0.5 * (kn * k.dn * k.dn + kt * k.dt * k.dt);
}

// Elastic energy a bond loses when it breaks, from its elastic forces N =
// kn dn and T = kt dt: all of it in tension, the shear part in compression,
// where the broken bond keeps its contact energy kn dn^2 / 2.
inline double rupture_release(double N, double T, double dn, double dt)
{
  return 0.5 * T * dt + (dn > 0.0 ? 0.5 * N * dn : 0.0);
}

// Power of a bond's elastic forces N and T (as in contact_loads) on one of
// its disks, k, moving at (vx, vy) with spin w: e = (ex, ey) the unit vector
// from k to the other disk, l the bond's length and l0 its reference length.
// The same expression serves both ends (seen from the other end e and T's
// tangent turn round, T does not); the two ends' powers add up to
// -(N dn_dot + T dt_dot) of contact_rates.
inline double end_power(double ex, double ey, double l, double l0, double N, double T, double vx,
                        double vy, double w)
{
  return N * (ex * vx + ey * vy) + T * l0 / l * (ex * vy - ey * vx) + 0.5 * T * l0 * w;
}

}    // namespace BrittleDEM

#endif
