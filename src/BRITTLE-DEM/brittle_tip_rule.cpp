/* ----------------------------------------------------------------------
   BRITTLE-DEM: the crack-tip rule of pairs track (brittle_tip_rule.h)
------------------------------------------------------------------------- */

#include "brittle_tip_rule.h"

#include "brittle_tip_integral.h"

#include <algorithm>
#include <cmath>

using namespace BrittleDEM;

namespace {
// a lattice triangle's corners at their positions (the integral's weights
// depend on positions only; the displacements enter by the dot product)
TipTriangle corners(const CrackTracker::Triangle &t, const std::vector<double> &xy)
{
  TipTriangle c{};
  for (int a = 0; a < 3; a++) {
    c.x[a] = xy[2 * t.v[a]];
    c.y[a] = xy[2 * t.v[a] + 1];
  }
  return c;
}

TipGeometry tip_geometry(const CrackTracker &tracker, int t, const TipDomainSize &size, const TipMaterial &m)
{
  const std::vector<double> &xy = tracker.positions();
  const auto &tri = tracker.triangles();
  const CrackTracker::Line l = tracker.line_at(t);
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
  TipGeometry g{l, pre.tx, pre.ty, m, {}, {}};
  tracker.mean_direction(t, walk, pre.tx, pre.ty, g.fx, g.fy);
  TipIntegral integral({l.px, l.py, g.fx, g.fy}, {r_in, r_out}, m.E, m.nu);
  std::map<int, int> slot;    // disk -> its entry in g.disk
  auto add = [&](int o, int field) {
    TipWeights w;
    if (!integral.weights(corners(tri[o], xy), corners(tri[field], xy), w)) return;
    for (int a = 0; a < 3; a++) {
      const int v = tri[field].v[a];
      auto it = slot.find(v);
      if (it == slot.end()) {
        it = slot.emplace(v, (int) g.disk.size()).first;
        g.disk.push_back(v);
        g.w.insert(g.w.end(), 4, 0.0);
      }
      for (int mode = 0; mode < 2; mode++)
        for (int c = 0; c < 2; c++) g.w[4 * it->second + 2 * mode + c] += w.w[mode][a][c];
    }
  };
  // every triangle with a corner in the annulus: centroids within r_out + d
  std::vector<int> near;
  tracker.triangles_near(l.px, l.py, r_out + m.d, near);
  for (int o : near) {
    const int nb = tracker.broken_edges(o);
    if (nb == 0) {
      add(o, o);
    } else if (nb == 2) {
      // crossed by the crack: its own corners span the opening, so its
      // strain is the intact triangle's across its intact edge
      const int n = tracker.intact_neighbour(o);
      if (n >= 0) add(o, n);
    }
  }
  return g;
}
}    // namespace

std::vector<TipAdvance> BrittleDEM::evaluate_tips(const CrackTracker &tracker, const std::vector<double> &u,
                                                  const TipDomainSize &size,
                                                  const std::function<TipMaterial(int)> &material,
                                                  const std::function<bool(int)> &wanted, TipCache *cache)
{
  std::vector<TipAdvance> out;
  const auto &tri = tracker.triangles();
  TipGeometry local;
  for (int t = 0; t < (int) tri.size(); t++) {
    if (tracker.broken_edges(t) != 1 || (wanted && !wanted(t))) continue;
    const TipGeometry *g = &local;
    if (cache) {
      auto it = cache->find(t);
      if (it == cache->end()) it = cache->emplace(t, tip_geometry(tracker, t, size, material(t))).first;
      g = &it->second;
    } else {
      local = tip_geometry(tracker, t, size, material(t));
    }
    double M[2] = {0.0, 0.0};
    for (size_t q = 0; q < g->disk.size(); q++)
      for (int m = 0; m < 2; m++)
        for (int c = 0; c < 2; c++) M[m] += g->w[4 * q + 2 * m + c] * u[3 * g->disk[q] + c];
    const double E = g->material.E;
    const TipIntensity K{0.5 * E * M[0], 0.5 * E * M[1]};
    const CrackTracker::Line &l = g->line;
    TipAdvance a{t, K.K_I, K.K_II, {0.0, 0.0}, {-1, l}};
    if (K.K_I > 0.0 || K.K_II != 0.0) {
      a.kink = mts_kink(K.K_I, K.K_II);
      const double c = std::cos(a.kink.theta), s = std::sin(a.kink.theta);
      a.advance = tracker.advance(t, l, c * g->fx - s * g->fy, s * g->fx + c * g->fy);
    }
    out.push_back(a);
  }
  return out;
}
