/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the stress intensity factors K_I and K_II of a crack tip in
   the lattice, by the interaction integral (Yau, Wang & Corten 1980) in
   its domain form (Moran & Shih 1987), plane stress.

   The lattice is elastically the isotropic continuum E, nu (MODEL.md 2):
   in each intact lattice triangle the linear interpolation of the disks'
   displacements gives the strain, Hooke's law the stress. With the
   auxiliary Williams field of mode m (K_m = 1) about the tip,
     M_m = sum over triangles of the area times
           (s_ij u^aux_i,1 + s^aux_ij u_i,1 - s_ik e^aux_ik delta_1j) q_,j,
   K_m = E M_m / 2, in the tip's frame (x1 along the crack's direction).
   q is 1 within r_in of the tip and falls linearly to 0 at r_out (nodal
   values, interpolated). The domain integral does not need the tip's
   exact position within r_in: it reads the K of the far field, so the
   lattice's configuration at the tip does not enter. Triangles that the
   crack crosses are left out (their strain spans the opening). No LAMMPS
   types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_TIP_INTEGRAL_H
#define BRITTLE_TIP_INTEGRAL_H

namespace BrittleDEM {

struct TipFrame {
  double x, y;      // the tip
  double tx, ty;    // the crack's direction (unit)
};

struct TipDomain {
  double r_in, r_out;    // q = 1 within r_in, 0 beyond r_out
};

// one lattice triangle: its corners' positions and displacements
struct TipTriangle {
  double x[3], y[3];
  double ux[3], uy[3];
};

struct TipIntensity {
  double K_I, K_II;
};

// a triangle's part of the integral as a linear form of its field
// corners' displacements: M_m += sum over a, c of w[m][a][c] u_c(a)
struct TipWeights {
  double w[2][3][2];
};

class TipIntegral {
 public:
  TipIntegral(const TipFrame &tip, const TipDomain &domain, double E, double nu);
  void add(const TipTriangle &t) { add(t, t); }
  // a triangle the crack crosses, whose own displacements span the opening:
  // its area and q from t, its strain from an intact neighbour 'field'
  void add(const TipTriangle &t, const TipTriangle &field);
  TipIntensity result() const;
  // the integral is linear in the displacements: a triangle's weights
  // (false if it adds nothing), from the corners' positions only. So a tip
  // whose domain and cracks stay as they are is evaluated by a dot product.
  bool weights(const TipTriangle &t, const TipTriangle &field, TipWeights &out) const;

  // The line terms of a kinked crack, linear forms like weights(). When the
  // parent crack's faces lie in the domain, the auxiliary field (a straight
  // crack along the frame) is not traction-free on them, and its own cut
  // (x1 < 0, x2 = 0) runs through material beyond the kink: the divergence
  // theorem then leaves a term on each. At the point (x, y) of such a line,
  // over the length ds, with the material's strain that of 'field':
  // the cut, sum_i s_i2 [[u^aux_i,1]] q ds ([[.]]: the x2 > 0 side's minus the other's)
  bool cut_weights(double x, double y, double ds, const TipTriangle &field, TipWeights &out) const;
  // a traction-free face of outward normal (mx, my) (out of the material):
  // (s : e^aux m_1 - (s^aux m) . u_,1) q ds
  bool face_weights(double x, double y, double ds, double mx, double my, const TipTriangle &field,
                    TipWeights &out) const;

 private:
  TipFrame f;
  TipDomain dom;
  double E, nu, mu, kappa;
  double M[2] = {0.0, 0.0};

  double q_of(double x1, double x2) const;
  // the tip frame's coordinates of (x, y)
  void to_frame(double x, double y, double &x1, double &x2) const;
  // the field's displacement gradient du[i][k] = sum_a G[k][a] U_i(a) (U in the frame)
  bool gradient_operator(const TipTriangle &field, double G[2][3]) const;
  // weights from the coefficients C[m][i][k] of du[i][k]
  void to_weights(const double C[2][2][2], const double G[2][3], TipWeights &out) const;
  // the auxiliary strain and stress of mode m at (x1, x2)
  void aux_fields(int m, double x1, double x2, double ga[2][2], double ea[2][2], double sa[2][2]) const;
  // gradient of the auxiliary displacement of mode m at (x1, x2), tip frame
  void aux_gradient(int m, double x1, double x2, double g[2][2]) const;
  void aux_displacement(int m, double x1, double x2, double &u1, double &u2) const;
};

}    // namespace BrittleDEM

#endif
