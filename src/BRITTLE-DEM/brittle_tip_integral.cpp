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

void TipIntegral::to_frame(double x, double y, double &x1, double &x2) const
{
  const double dx = x - f.x, dy = y - f.y;
  x1 = f.tx * dx + f.ty * dy;
  x2 = -f.ty * dx + f.tx * dy;
}

bool TipIntegral::gradient_operator(const TipTriangle &field, double G[2][3]) const
{
  double FX[3], FY[3];
  for (int a = 0; a < 3; a++) to_frame(field.x[a], field.y[a], FX[a], FY[a]);
  const double a11 = FX[1] - FX[0], a12 = FX[2] - FX[0], a21 = FY[1] - FY[0], a22 = FY[2] - FY[0];
  const double fdet = a11 * a22 - a12 * a21;
  if (fdet == 0.0) return false;
  G[0][0] = (a21 - a22) / fdet, G[0][1] = a22 / fdet, G[0][2] = -a21 / fdet;
  G[1][0] = (a12 - a11) / fdet, G[1][1] = -a12 / fdet, G[1][2] = a11 / fdet;
  return true;
}

void TipIntegral::to_weights(const double C[2][2][2], const double G[2][3], TipWeights &out) const
{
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
}

void TipIntegral::aux_fields(int m, double x1, double x2, double ga[2][2], double ea[2][2], double sa[2][2]) const
{
  aux_gradient(m, x1, x2, ga);
  ea[0][0] = ga[0][0];
  ea[1][1] = ga[1][1];
  ea[0][1] = ea[1][0] = 0.5 * (ga[0][1] + ga[1][0]);
  hooke(E, nu, ea, sa);
}

namespace {
// the stress of the unit displacement gradient du[ii][kk] = 1
void unit_stress(double E, double nu, int ii, int kk, double du[2][2], double s[2][2])
{
  du[0][0] = du[0][1] = du[1][0] = du[1][1] = 0.0;
  du[ii][kk] = 1.0;
  const double e[2][2] = {{du[0][0], 0.5 * (du[0][1] + du[1][0])}, {0.5 * (du[0][1] + du[1][0]), du[1][1]}};
  hooke(E, nu, e, s);
}
}    // namespace

bool TipIntegral::weights(const TipTriangle &t, const TipTriangle &field, TipWeights &out) const
{
  // corners in the tip's frame
  double X[3], Y[3], q[3];
  for (int a = 0; a < 3; a++) {
    to_frame(t.x[a], t.y[a], X[a], Y[a]);
    q[a] = q_of(X[a], Y[a]);
  }
  if (q[0] == q[1] && q[1] == q[2]) return false;    // q_,j = 0
  double dq[2];
  if (!linear_gradient(X, Y, q, dq[0], dq[1])) return false;
  double G[2][3];
  if (!gradient_operator(field, G)) return false;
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
      aux_fields(m, x1, x2, ga, ea, sa);
      // I = sum_j (s_ij(du) ga_i0 + sa_ij du_i0) dq_j - W(du) dq_0, linear in du
      for (int ii = 0; ii < 2; ii++)
        for (int kk = 0; kk < 2; kk++) {
          double du[2][2], s[2][2];
          unit_stress(E, nu, ii, kk, du, s);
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
  to_weights(C, G, out);
  return true;
}

bool TipIntegral::cut_weights(double x, double y, double ds, const TipTriangle &field, TipWeights &out) const
{
  double x1, x2, G[2][3];
  to_frame(x, y, x1, x2);
  const double q = q_of(x1, x2), r = std::hypot(x1, x2);
  if (q == 0.0 || r == 0.0 || !gradient_operator(field, G)) return false;
  // [[u^aux_i,1]] on the cut: the opening (kappa + 1) / mu sqrt(r / 2 pi)
  // along e2 (mode I) or e1 (mode II), and r = -x1 there
  const double jump = -(kappa + 1.0) / (2.0 * mu * std::sqrt(2.0 * PI * r));
  double C[2][2][2] = {};
  for (int m = 0; m < 2; m++) {
    const int i = m == 0 ? 1 : 0;
    for (int ii = 0; ii < 2; ii++)
      for (int kk = 0; kk < 2; kk++) {
        double du[2][2], s[2][2];
        unit_stress(E, nu, ii, kk, du, s);
        C[m][ii][kk] = s[i][1] * jump * q * ds;
      }
  }
  to_weights(C, G, out);
  return true;
}

bool TipIntegral::face_weights(double x, double y, double ds, double mx, double my, const TipTriangle &field,
                               TipWeights &out) const
{
  double x1, x2, G[2][3];
  to_frame(x, y, x1, x2);
  const double q = q_of(x1, x2);
  if (q == 0.0 || !gradient_operator(field, G)) return false;
  const double m1 = f.tx * mx + f.ty * my, m2 = -f.ty * mx + f.tx * my;    // the normal in the frame
  double C[2][2][2] = {};
  for (int m = 0; m < 2; m++) {
    double ga[2][2], ea[2][2], sa[2][2];
    aux_fields(m, x1, x2, ga, ea, sa);
    const double t_aux[2] = {sa[0][0] * m1 + sa[0][1] * m2, sa[1][0] * m1 + sa[1][1] * m2};
    for (int ii = 0; ii < 2; ii++)
      for (int kk = 0; kk < 2; kk++) {
        double du[2][2], s[2][2];
        unit_stress(E, nu, ii, kk, du, s);
        double W = 0.0;
        for (int i = 0; i < 2; i++)
          for (int k = 0; k < 2; k++) W += s[i][k] * ea[i][k];
        C[m][ii][kk] = (W * m1 - (t_aux[0] * du[0][0] + t_aux[1] * du[1][0])) * q * ds;
      }
  }
  to_weights(C, G, out);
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
