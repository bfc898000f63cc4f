/* ----------------------------------------------------------------------
   BRITTLE-DEM: the T stress by a least-squares fit of Williams' series
   (brittle_tip_tstress.h)
------------------------------------------------------------------------- */

#include "brittle_tip_tstress.h"

#include <cmath>
#include <map>
#include <utility>

using namespace BrittleDEM;

namespace {
constexpr int NTERMS = 5;    // K_I, K_II (n = 1), T (n = 2), the two n = 3 terms
constexpr int T_TERM = 2;    // its coefficient a_2 = T / 4

// Williams' term n of the symmetric (a_n) or antisymmetric (b_n) series: the
// stresses (s11, s22, s12) at polar (r, th) in the tip's frame, unit coefficient
void williams_term(int n, bool symmetric, double r, double th, double s[3])
{
  const double h = 0.5 * n, p = std::pow(r, h - 1.0), sg = (n % 2) ? -1.0 : 1.0;
  const double c1 = std::cos((h - 1.0) * th), c3 = std::cos((h - 3.0) * th);
  const double s1 = std::sin((h - 1.0) * th), s3 = std::sin((h - 3.0) * th);
  if (symmetric) {
    s[0] = h * p * ((2.0 + h + sg) * c1 - (h - 1.0) * c3);
    s[1] = h * p * ((2.0 - h - sg) * c1 + (h - 1.0) * c3);
    s[2] = h * p * ((h - 1.0) * s3 - (h + sg) * s1);
  } else {
    s[0] = -h * p * ((2.0 + h - sg) * s1 - (h - 1.0) * s3);
    s[1] = -h * p * ((2.0 - h + sg) * s1 + (h - 1.0) * s3);
    s[2] = h * p * ((h - 1.0) * c3 - (h - sg) * c1);
  }
}

void basis(double x1, double x2, double B[NTERMS][3])
{
  const double r = std::hypot(x1, x2), th = std::atan2(x2, x1);
  williams_term(1, true, r, th, B[0]);
  williams_term(1, false, r, th, B[1]);
  williams_term(2, true, r, th, B[2]);    // sigma_11 = 4 a_2
  williams_term(3, true, r, th, B[3]);
  williams_term(3, false, r, th, B[4]);
}

// solve N z = e_k by Gauss-Jordan with partial pivoting; false if singular
bool solve_unit(double N[NTERMS][NTERMS], int k, double z[NTERMS])
{
  double A[NTERMS][NTERMS + 1];
  for (int i = 0; i < NTERMS; i++) {
    for (int j = 0; j < NTERMS; j++) A[i][j] = N[i][j];
    A[i][NTERMS] = i == k ? 1.0 : 0.0;
  }
  for (int c = 0; c < NTERMS; c++) {
    int piv = c;
    for (int i = c + 1; i < NTERMS; i++)
      if (std::fabs(A[i][c]) > std::fabs(A[piv][c])) piv = i;
    for (int j = 0; j <= NTERMS; j++) std::swap(A[c][j], A[piv][j]);
    if (std::fabs(A[c][c]) < 1e-14 * std::fabs(N[c][c]) || A[c][c] == 0.0) return false;
    for (int i = 0; i < NTERMS; i++) {
      if (i == c) continue;
      const double f = A[i][c] / A[c][c];
      for (int j = c; j <= NTERMS; j++) A[i][j] -= f * A[c][j];
    }
  }
  for (int i = 0; i < NTERMS; i++) z[i] = A[i][NTERMS] / A[i][i];
  return true;
}
}    // namespace

bool BrittleDEM::tstress_weights(double px, double py, double tx, double ty, double r_in, double r_out, double E,
                                 double nu, const std::vector<TStressTriangle> &triangles, std::vector<int> &disk,
                                 std::vector<double> &w)
{
  disk.clear();
  w.clear();
  // per triangle kept: its area, basis at the centroid, and its stress as a
  // linear form of its corners' (global) displacements: S[q][a][c]
  struct Kept {
    const TStressTriangle *t;
    double area, B[NTERMS][3], S[3][3][2];
  };
  std::vector<Kept> kept;
  double N[NTERMS][NTERMS] = {};
  const double R[2][2] = {{tx, ty}, {-ty, tx}};    // frame components U_i = R_ic u_c
  const double stiff = E / (1.0 - nu * nu), shear = E / (1.0 + nu);
  for (const TStressTriangle &t : triangles) {
    double X[3], Y[3];
    for (int a = 0; a < 3; a++) {
      X[a] = tx * (t.x[a] - px) + ty * (t.y[a] - py);
      Y[a] = -ty * (t.x[a] - px) + tx * (t.y[a] - py);
    }
    const double cx = (X[0] + X[1] + X[2]) / 3.0, cy = (Y[0] + Y[1] + Y[2]) / 3.0;
    const double r = std::hypot(cx, cy);
    if (r < r_in || r > r_out) continue;
    const double a11 = X[1] - X[0], a12 = X[2] - X[0], a21 = Y[1] - Y[0], a22 = Y[2] - Y[0];
    const double det = a11 * a22 - a12 * a21;
    if (det == 0.0) continue;
    // gradient of the linear shape functions: G[k][a] = d N_a / d x_k
    const double G[2][3] = {{(a21 - a22) / det, a22 / det, -a21 / det}, {(a12 - a11) / det, -a12 / det, a11 / det}};
    Kept k{&t, 0.5 * std::fabs(det), {}, {}};
    basis(cx, cy, k.B);
    for (int a = 0; a < 3; a++)
      for (int c = 0; c < 2; c++) {
        const double e11 = G[0][a] * R[0][c], e22 = G[1][a] * R[1][c];
        const double e12 = 0.5 * (G[1][a] * R[0][c] + G[0][a] * R[1][c]);
        k.S[0][a][c] = stiff * (e11 + nu * e22);
        k.S[1][a][c] = stiff * (e22 + nu * e11);
        k.S[2][a][c] = shear * e12;
      }
    for (int i = 0; i < NTERMS; i++)
      for (int j = 0; j < NTERMS; j++)
        for (int q = 0; q < 3; q++) N[i][j] += k.area * k.B[i][q] * k.B[j][q];
    kept.push_back(k);
  }
  double z[NTERMS];
  if (kept.size() < NTERMS || !solve_unit(N, T_TERM, z)) return false;
  // a_2 = z . sum over triangles of area B s: T = 4 a_2, a linear form of u
  std::map<int, int> slot;
  for (const Kept &k : kept) {
    double coef[3] = {0.0, 0.0, 0.0};
    for (int q = 0; q < 3; q++)
      for (int i = 0; i < NTERMS; i++) coef[q] += 4.0 * k.area * z[i] * k.B[i][q];
    for (int a = 0; a < 3; a++) {
      auto it = slot.find(k.t->disk[a]);
      if (it == slot.end()) {
        it = slot.emplace(k.t->disk[a], (int) disk.size()).first;
        disk.push_back(k.t->disk[a]);
        w.insert(w.end(), 2, 0.0);
      }
      for (int c = 0; c < 2; c++)
        for (int q = 0; q < 3; q++) w[2 * it->second + c] += coef[q] * k.S[q][a][c];
    }
  }
  return true;
}
