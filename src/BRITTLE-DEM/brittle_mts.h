/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the maximum tangential stress criterion (Erdogan & Sih
   1963) of a crack tip with stress intensities K_I > 0 and K_II: the kink
   angle theta_c (from the crack's direction, counter-clockwise positive)
   that maximises the hoop stress, and the equivalent mode-I intensity
   K_eq = cos(theta/2) [K_I cos^2(theta/2) - 3/2 K_II sin(theta)] there.
   No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_MTS_H
#define BRITTLE_MTS_H

#include <cmath>

namespace BrittleDEM {

struct MtsKink {
  double theta;    // kink angle, opposite in sign to K_II
  double K_eq;     // the hoop stress intensity along theta
};

// K_II of either sign. K_I <= 0 is a closed tip: its faces in contact
// (frictionless) carry the compression, so it kinks as in pure mode II.
inline MtsKink mts_kink(double K_I, double K_II)
{
  if (K_II == 0.0) return {0.0, K_I};
  if (K_I <= 0.0) {
    const double theta = -std::copysign(std::acos(1.0 / 3.0), K_II);
    return {theta, -1.5 * K_II * std::cos(0.5 * theta) * std::sin(theta)};
  }
  // d(sigma_theta)/d(theta) = 0: K_I sin(theta) + K_II (3 cos(theta) - 1) = 0,
  // the root with the hoop stress a maximum
  const double r = K_II / K_I;
  const double theta = 2.0 * std::atan((1.0 - std::sqrt(1.0 + 8.0 * r * r)) / (4.0 * r));
  const double c = std::cos(0.5 * theta);
  return {theta, c * (K_I * c * c - 1.5 * K_II * std::sin(theta))};
}

}    // namespace BrittleDEM

#endif
