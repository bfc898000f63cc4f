/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: frictionless contact across a crack face.

   A broken bond's default contact pushes along the line of centres. On a
   crack that crosses the lattice obliquely (every bond of a face at an
   angle to it, as at 30 degrees to a row) those pushes interlock the two
   zigzag faces: sliding one along the other compresses one family of
   bonds, so the "frictionless" faces carry shear. This contact pushes
   along the face normal n instead, so the faces slide freely and resist
   only closing.

   n makes the angle psi with the bond's reference direction and turns
   with the disks' mean rotation, so the law is invariant under rigid
   motions: with a0 the reference angle (direction minus mean rotation at
   creation), n = (cos phi, sin phi), phi = a0 + psi + (th_i + th_j)/2,

       g = n . r - l0 cos(psi)       (< 0: closed)       U = kn g^2 / 2 when closed

   r = x_j - x_i. Forces and torques are the exact derivatives of U.
   Pure functions, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_FACE_CONTACT_H
#define BRITTLE_FACE_CONTACT_H

#include "brittle_contact_law.h"

#include <cmath>

namespace BrittleDEM {

struct FaceKinematics {
  double nx, ny;    // face normal, pointing from i's side to j's
  double g;         // normal gap, < 0 when the faces are pressed together
  double lever;     // t_n . r, t_n = rot90(n): d g / d phi
};

inline FaceKinematics face_kinematics(double rx, double ry, double l0, double a0, double psi,
                                      double th_i, double th_j)
{
  const double phi = a0 + psi + 0.5 * (th_i + th_j);
  FaceKinematics f;
  f.nx = std::cos(phi);
  f.ny = std::sin(phi);
  f.g = f.nx * rx + f.ny * ry - l0 * std::cos(psi);
  f.lever = -f.ny * rx + f.nx * ry;
  return f;
}

// d g / dt from the relative velocity v_j - v_i and the spins w_i, w_j.
inline double face_gap_rate(const FaceKinematics &f, double dvx, double dvy, double w_i, double w_j)
{
  return f.nx * dvx + f.ny * dvy + 0.5 * f.lever * (w_i + w_j);
}

// The face gap linearised about the present configuration (normal n,
// lever t_n . r): dg = row . q for q = (x_i, y_i, theta_i, x_j, y_j,
// theta_j), since n turns with the disks' mean rotation.
inline void face_linear_row(const FaceKinematics &f, double row[6])
{
  const double half = 0.5 * f.lever;
  const double r[6] = {-f.nx, -f.ny, half, f.nx, f.ny, half};
  for (int q = 0; q < 6; q++) row[q] = r[q];
}

// Loads of the normal force G = dU/dg (< 0 pushes the faces apart): the
// force on i is G n, on j -G n; the torque on each disk is -G lever / 2
// (they balance the moment of the pair of forces).
inline ContactLoads face_loads(const FaceKinematics &f, double G)
{
  return {G * f.nx, G * f.ny, -0.5 * G * f.lever};
}

// psi of a face with unit normal (nx, ny), for the bond i -> j whose
// reference angle is a0, seen while the disks' mean rotation is th_mean:
// in (-pi/2, pi/2], the normal turned to point from i's side to j's.
inline double face_angle(double nx, double ny, double a0, double th_mean)
{
  double psi = std::remainder(std::atan2(ny, nx) - a0 - th_mean, 2.0 * PI);
  if (psi > 0.5 * PI) psi -= PI;
  else if (psi <= -0.5 * PI) psi += PI;
  return psi;
}

}    // namespace BrittleDEM

#endif
