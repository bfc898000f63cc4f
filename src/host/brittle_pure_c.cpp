/* ----------------------------------------------------------------------
   BRITTLE-DEM: C entry points to the pure laws (see brittle_pure_c.h).
------------------------------------------------------------------------- */

#include "brittle_pure_c.h"

#include "brittle_pair_criterion.h"

using namespace BrittleDEM;

namespace {
BondSample unpack(const double *v)
{
  return {v[0], v[1], v[2], v[3], v[4], v[5]};
}
}    // namespace

void brittle_pair_ktt(int n, const double *bi, const double *bj, double d, double h, double E,
                      double nu, double *ktt, double *beta)
{
  const PairConstants c = pair_constants(d, h, E, nu);
  for (int p = 0; p < n; p++) {
    const PairStress s = pair_stress(unpack(bi + 6 * p), unpack(bj + 6 * p), c);
    ktt[p] = s.K_tt;
    if (beta) beta[p] = principal_angle(s);
  }
}
