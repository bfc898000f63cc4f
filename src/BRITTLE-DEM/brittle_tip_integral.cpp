/* ----------------------------------------------------------------------
   BRITTLE-DEM: K_I and K_II by the interaction integral
   (brittle_tip_integral.h)
------------------------------------------------------------------------- */

#include "brittle_tip_integral.h"

#include <algorithm>
#include <cmath>

using namespace BrittleDEM;

namespace {
constexpr double PI = 3.14159265358979323846;

// plane-stress stress of a strain e (e12 the tensor shear strain)
void hooke(double E, double nu, const double e[2][2], double s[2][2])
{
  const double c = E / (1.0 - nu * nu);
  s[0][0] = c * (e[0][0] + nu * e[1][1]);
  s[1][1] = c * (e[1][1] + nu * e[0][0]);
  s[0][1] = s[1][0] = E / (1.0 + nu) * e[0][1];
}
}    // namespace

TipIntegral::TipIntegral(const TipFrame &tip, const TipDomain &domain, double E_, double nu_) :
    f(tip), dom(domain), E(E_), nu(nu_), mu(E_ / (2.0 * (1.0 + nu_))),
    kappa((3.0 - nu_) / (1.0 + nu_))
{
}

double TipIntegral::q_of(double x1, double x2) const
{
  const double r = std::hypot(x1, x2);
  if (r <= dom.r_in) return 1.0;
  if (r >= dom.r_out) return 0.0;
  return (dom.r_out - r) / (dom.r_out - dom.r_in);
}

void TipIntegral::aux_displacement(int m, double x1, double x2, double &u1, double &u2) const
{
  const double r = std::hypot(x1, x2), th = std::atan2(x2, x1);
  const double a = std::sqrt(r / (2.0 * PI)) / (2.0 * mu);
  const double c = std::cos(0.5 * th), s = std::sin(0.5 * th);
  if (m == 0) {
    u1 = a * c * (kappa - 1.0 + 2.0 * s * s);
    u2 = a * s * (kappa + 1.0 - 2.0 * c * c);
  } else {
    u1 = a * s * (kappa + 1.0 + 2.0 * c * c);
    u2 = -a * c * (kappa - 1.0 - 2.0 * s * s);
  }
}

void TipIntegral::aux_gradient(int m, double x1, double x2, double g[2][2]) const
{
  // central differences: the field is smooth away from the tip and its
  // faces, and the step (1e-6 r) is far below the lattice's spacing
  const double h = 1e-6 * std::hypot(x1, x2);
  double up1, up2, dn1, dn2;
  aux_displacement(m, x1 + h, x2, up1, up2);
  aux_displacement(m, x1 - h, x2, dn1, dn2);
  g[0][0] = (up1 - dn1) / (2.0 * h);
  g[1][0] = (up2 - dn2) / (2.0 * h);
  aux_displacement(m, x1, x2 + h, up1, up2);
  aux_displacement(m, x1, x2 - h, dn1, dn2);
  g[0][1] = (up1 - dn1) / (2.0 * h);
  g[1][1] = (up2 - dn2) / (2.0 * h);
}

namespace {
// gradient (d/dx1, d/dx2) of the linear field with corner values w on the
// triangle with corners X, Y; false if it is degenerate
bool linear_gradient(const double *X, const double *Y, const double *w, double &g1, double &g2)
{
  const double a11 = X[1] - X[0], a12 = X[2] - X[0], a21 = Y[1] - Y[0], a22 = Y[2] - Y[0];
  const double det = a11 * a22 - a12 * a21;
  if (det == 0.0) return false;
  const double b1 = w[1] - w[0], b2 = w[2] - w[0];
  g1 = (b1 * a22 - b2 * a21) / det;
  g2 = (b2 * a11 - b1 * a12) / det;
  return true;
}
}    // namespace

bool TipIntegral::weights(const TipTriangle &t, const TipTriangle &field, TipWeights &out) const
{
  // corners in the tip's frame
  double X[3], Y[3], q[3], FX[3], FY[3];
  for (int a = 0; a < 3; a++) {
    const double dx = t.x[a] - f.x, dy = t.y[a] - f.y;
    X[a] = f.tx * dx + f.ty * dy;
    Y[a] = -f.ty * dx + f.tx * dy;
    q[a] = q_of(X[a], Y[a]);
    const double fx = field.x[a] - f.x, fy = field.y[a] - f.y;
    FX[a] = f.tx * fx + f.ty * fy;
    FY[a] = -f.ty * fx + f.tx * fy;
  }
  if (q[0] == q[1] && q[1] == q[2]) return false;    // q_,j = 0
  double dq[2];
  if (!linear_gradient(X, Y, q, dq[0], dq[1])) return false;
  // the field's displacement gradient du[i][k] = sum_a G[k][a] U_i(a), U in the tip's frame
  const double a11 = FX[1] - FX[0], a12 = FX[2] - FX[0], a21 = FY[1] - FY[0], a22 = FY[2] - FY[0];
  const double fdet = a11 * a22 - a12 * a21;
  if (fdet == 0.0) return false;
  const double G[2][3] = {{(a21 - a22) / fdet, a22 / fdet, -a21 / fdet},
                          {(a12 - a11) / fdet, -a12 / fdet, a11 / fdet}};
  const double det = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  const double area = 0.5 * std::fabs(det);
  // C[m][i][k]: the integrand's coefficient of du[i][k], summed over the
  // three-point rule at barycentric (2/3, 1/6, 1/6) (exact for quadratics;
  // its points lie inside, off edges that a crack line may run through)
  double C[2][2][2] = {};
  for (int p = 0; p < 3; p++) {
    const int b = (p + 1) % 3, c = (p + 2) % 3;
    const double x1 = (4.0 * X[p] + X[b] + X[c]) / 6.0;
    double x2 = (4.0 * Y[p] + Y[b] + Y[c]) / 6.0;
    // a point on the auxiliary crack's faces (x1 < 0, x2 = 0) moves off them,
    // towards the centroid, far enough for the differences in aux_gradient
    const double r = std::hypot(x1, x2), cy = (Y[0] + Y[1] + Y[2]) / 3.0;
    if (x1 < 0.0 && std::fabs(x2) < 1e-4 * r) x2 = std::copysign(1e-4 * r, cy - x2);
    for (int m = 0; m < 2; m++) {
      double ga[2][2], ea[2][2], sa[2][2];
      aux_gradient(m, x1, x2, ga);
      ea[0][0] = ga[0][0];
      ea[1][1] = ga[1][1];
      ea[0][1] = ea[1][0] = 0.5 * (ga[0][1] + ga[1][0]);
      hooke(E, nu, ea, sa);
      // I = sum_j (s_ij(du) ga_i0 + sa_ij du_i0) dq_j - W(du) dq_0, linear in du
      for (int ii = 0; ii < 2; ii++)
        for (int kk = 0; kk < 2; kk++) {
          double du[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
          du[ii][kk] = 1.0;
          const double e[2][2] = {{du[0][0], 0.5 * (du[0][1] + du[1][0])},
                                  {0.5 * (du[0][1] + du[1][0]), du[1][1]}};
          double s[2][2];
          hooke(E, nu, e, s);
          double W = 0.0;
          for (int i = 0; i < 2; i++)
            for (int k = 0; k < 2; k++) W += s[i][k] * ea[i][k];
          double I = 0.0;
          for (int j = 0; j < 2; j++) {
            double term = j == 0 ? -W : 0.0;
            for (int i = 0; i < 2; i++) term += s[i][j] * ga[i][0] + sa[i][j] * du[i][0];
            I += term * dq[j];
          }
          C[m][ii][kk] += area / 3.0 * I;
        }
    }
  }
  // U_0 = tx ux + ty uy, U_1 = -ty ux + tx uy
  const double R[2][2] = {{f.tx, f.ty}, {-f.ty, f.tx}};
  for (int m = 0; m < 2; m++)
    for (int a = 0; a < 3; a++)
      for (int c = 0; c < 2; c++) {
        double v = 0.0;
        for (int i = 0; i < 2; i++)
          for (int k = 0; k < 2; k++) v += C[m][i][k] * G[k][a] * R[i][c];
        out.w[m][a][c] = v;
      }
  return true;
}

void TipIntegral::add(const TipTriangle &t, const TipTriangle &field)
{
  TipWeights w;
  if (!weights(t, field, w)) return;
  for (int m = 0; m < 2; m++)
    for (int a = 0; a < 3; a++) M[m] += w.w[m][a][0] * field.ux[a] + w.w[m][a][1] * field.uy[a];
}

TipIntensity TipIntegral::result() const
{
  return {0.5 * E * M[0], 0.5 * E * M[1]};
}
