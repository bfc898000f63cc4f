/* ----------------------------------------------------------------------
   BRITTLE-DEM: a young branch's kink functions (brittle_kink_functions.h)
------------------------------------------------------------------------- */

#include "brittle_kink_functions.h"

#include <algorithm>
#include <cmath>

using namespace BrittleDEM;

namespace {
constexpr double PI = 3.14159265358979323846;

// benchmarks/kink_functions.py, l -> 0 (results.json "extrapolated"):
// theta (deg); F_I,I, F_I,II, F_II,I, F_II,II, G_I, G_II (theta 0: the identity)
struct Node {
  double theta;
  double v[6];
};
constexpr Node TABLE[] = {
    {0.0, {1.0, 0.0, 0.0, 1.0, 0.0, 0.0}},
    {10.0, {0.988556, -0.259549, 0.086600, 0.976488, 0.048133, -0.273416}},
    {20.0, {0.955036, -0.506573, 0.168286, 0.907379, 0.187118, -0.516649}},
    {30.0, {0.901473, -0.729413, 0.240632, 0.797436, 0.401693, -0.703502}},
    {40.0, {0.830870, -0.918566, 0.300180, 0.655309, 0.667690, -0.814035}},
    {50.0, {0.747347, -1.065802, 0.343391, 0.487825, 0.956864, -0.838618}},
    {60.0, {0.655053, -1.167682, 0.370351, 0.310001, 1.237296, -0.775215}},
    {70.5288, {0.553846, -1.222848, 0.378741, 0.118727, 1.491673, -0.626073}},
    {80.0, {0.462820, -1.229221, 0.371925, -0.041904, 1.660860, -0.435302}},
    {90.0, {0.371083, -1.193861, 0.349553, -0.194574, 1.761562, -0.200332}},
};
constexpr int NNODES = sizeof(TABLE) / sizeof(TABLE[0]);
constexpr bool EVEN[6] = {true, false, false, true, true, false};

// node k of the table extended to negative angles by parity (k = -1, -2)
void node(int k, double &theta, double v[6])
{
  const Node &n = TABLE[k < 0 ? -k : k];
  theta = k < 0 ? -n.theta : n.theta;
  for (int j = 0; j < 6; j++) v[j] = (k < 0 && !EVEN[j]) ? -n.v[j] : n.v[j];
}
}    // namespace

KinkFunctions BrittleDEM::kink_functions(double theta)
{
  const double a = std::min(std::fabs(theta) * 180.0 / PI, TABLE[NNODES - 1].theta);
  int k = 0;
  while (k < NNODES - 2 && a > TABLE[k + 1].theta) k++;
  // the cubic through nodes k-1 .. k+2 (shifted into the table at its end)
  const int first = std::min(k - 1, NNODES - 4);
  double th[4], v[4][6];
  for (int i = 0; i < 4; i++) node(first + i, th[i], v[i]);
  double out[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 4; i++) {
    double l = 1.0;
    for (int j = 0; j < 4; j++)
      if (j != i) l *= (a - th[j]) / (th[i] - th[j]);
    for (int c = 0; c < 6; c++) out[c] += l * v[i][c];
  }
  const double s = theta < 0.0 ? -1.0 : 1.0;
  KinkFunctions f;
  f.F[0][0] = out[0];
  f.F[0][1] = s * out[1];
  f.F[1][0] = s * out[2];
  f.F[1][1] = out[3];
  f.G[0] = out[4];
  f.G[1] = s * out[5];
  return f;
}
