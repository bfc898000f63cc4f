/* ----------------------------------------------------------------------
   BRITTLE-DEM: the crack-tip rule of pairs track (brittle_tip_rule.h)
------------------------------------------------------------------------- */

#include "brittle_tip_rule.h"

#include "brittle_tip_integral.h"

#include <algorithm>
#include <cmath>

using namespace BrittleDEM;

namespace {
TipTriangle corners(const CrackTracker::Triangle &t, const std::vector<double> &xy,
                    const std::vector<double> &u)
{
  TipTriangle c;
  for (int a = 0; a < 3; a++) {
    const int v = t.v[a];
    c.x[a] = xy[2 * v];
    c.y[a] = xy[2 * v + 1];
    c.ux[a] = u[3 * v];
    c.uy[a] = u[3 * v + 1];
  }
  return c;
}
}    // namespace

std::vector<TipAdvance> BrittleDEM::evaluate_tips(const CrackTracker &tracker,
                                                  const std::vector<double> &u,
                                                  const TipDomainSize &size,
                                                  const std::function<TipMaterial(int)> &material,
                                                  const std::function<bool(int)> &wanted)
{
  std::vector<TipAdvance> out;
  std::vector<int> near;
  const std::vector<double> &xy = tracker.positions();
  const auto &tri = tracker.triangles();
  for (int t = 0; t < (int) tri.size(); t++) {
    if (tracker.broken_edges(t) != 1 || (wanted && !wanted(t))) continue;
    const CrackTracker::Line l = tracker.line_at(t);
    const TipMaterial m = material(t);
    const double behind = tracker.crack_length_behind(t, size.r_out * m.d);
    // at least the first ring of triangles around the tip (1.5 d)
    const double shrink = std::max(std::min(1.0, behind / (size.r_out * m.d)), 1.5 / size.r_out);
    const double r_in = shrink * size.r_in * m.d, r_out = shrink * size.r_out * m.d;
    // the frame is the crack's own direction within the domain (the
    // integral assumes a straight crack there): the mean of the ideal
    // directions of the edges it crossed within r_out (a pre-crack's: the
    // line fitted to it). Not the tip's ideal direction alone: after a kink
    // the crack behind the tip still runs the old way, and the integral in
    // the kinked frame would read the old crack as mode II.
    const int walk = (int) std::ceil(r_out / (m.d / std::sqrt(3.0))) + 1;
    const CrackTracker::Line pre = tracker.line_at(t, -1);
    CrackTracker::Line f = l;
    tracker.mean_direction(t, walk, pre.tx, pre.ty, f.tx, f.ty);
    TipIntegral integral({l.px, l.py, f.tx, f.ty}, {r_in, r_out}, m.E, m.nu);
    // every triangle with a corner in the annulus: centroids within r_out + d
    tracker.triangles_near(l.px, l.py, r_out + m.d, near);
    for (int o : near) {
      const int nb = tracker.broken_edges(o);
      if (nb == 0) {
        integral.add(corners(tri[o], xy, u));
      } else if (nb == 2) {
        // crossed by the crack: its own corners span the opening, so its
        // strain is the intact triangle's across its intact edge
        const int n = tracker.intact_neighbour(o);
        if (n >= 0) integral.add(corners(tri[o], xy, u), corners(tri[n], xy, u));
      }
    }
    const TipIntensity K = integral.result();
    TipAdvance a{t, K.K_I, K.K_II, {0.0, 0.0}, {-1, l}};
    if (K.K_I > 0.0 || K.K_II != 0.0) {
      a.kink = mts_kink(K.K_I, K.K_II);
      const double c = std::cos(a.kink.theta), s = std::sin(a.kink.theta);
      a.advance = tracker.advance(t, l, c * f.tx - s * f.ty, s * f.tx + c * f.ty);
    }
    out.push_back(a);
  }
  return out;
}
