// The six degrees of freedom of one bond's two disks, and a central-difference
// check of generalised forces against the energy they derive from.
#pragma once

#include <algorithm>
#include <cmath>

namespace BrittleDEMTest {

struct Dofs {
  double xi, yi, xj, yj, thi, thj;
};

// A bond of reference length l0 and angle a0 between two disks at random
// places and turns (up to 20 rad), its length within 5% of l0 and its
// direction within 0.3 rad of a0 turned by the disks' mean turn. The draws
// from u(rng) come in a fixed order: xi, yi, thi, thj, direction, length.
template <class Rng, class Dist> Dofs random_bond(Rng &rng, Dist &u, double l0, double a0)
{
  Dofs q{u(rng), u(rng), 0, 0, 20.0 * u(rng), 20.0 * u(rng)};
  const double dir = a0 + 0.5 * (q.thi + q.thj) + 0.3 * u(rng);
  const double len = l0 * (1.0 + 0.05 * u(rng));
  q.xj = q.xi + len * std::cos(dir);
  q.yj = q.yi + len * std::sin(dir);
  return q;
}

// Largest |F_c + dU/dq_c| over q = (xi, yi, xj, yj, thi, thj), dU/dq_c by central
// differences of step h, relative to max(floor, max_c |F_c|).
template <class Energy>
double force_error(Dofs q, const double (&force)[6], double h, double floor, Energy energy)
{
  double *dof[6] = {&q.xi, &q.yi, &q.xj, &q.yj, &q.thi, &q.thj};
  double scale = floor;
  for (double f : force) scale = std::max(scale, std::fabs(f));
  double worst = 0.0;
  for (int c = 0; c < 6; c++) {
    const double keep = *dof[c];
    *dof[c] = keep + h;
    const double ep = energy(q);
    *dof[c] = keep - h;
    const double em = energy(q);
    *dof[c] = keep;
    worst = std::max(worst, std::fabs(-(ep - em) / (2 * h) - force[c]) / scale);
  }
  return worst;
}

}    // namespace BrittleDEMTest
