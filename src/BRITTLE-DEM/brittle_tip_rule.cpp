/* ----------------------------------------------------------------------
   BRITTLE-DEM: the crack-tip rule of pairs track (brittle_tip_rule.h)
------------------------------------------------------------------------- */

#include "brittle_tip_rule.h"

#include "brittle_kink_functions.h"
#include "brittle_tip_integral.h"
#include "brittle_tip_tstress.h"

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

constexpr double LINE_STEP = 0.25;    // the line terms' sample spacing, in d
// A turn of more than this between two advances in a row is a kink: a
// smooth path turns less per advance (d / sqrt 3 long) unless its radius
// is below 3.3 d. Smaller turns are left to the frame.
constexpr double KINK = 10.0 * 3.14159265358979323846 / 180.0;
// a young branch's chord that turns more than this from the tip's line is
// not its direction (tip_integral kinked/t)
constexpr double CHORD_TURN = 20.0 * 3.14159265358979323846 / 180.0;

// the intact triangle whose strain stands for the material's at (x, y): the
// nearest by centroid, on the side 'side' of the normal (nx, ny) unless 0
int field_triangle(const CrackTracker &tracker, double x, double y, double d, double nx, double ny, int side)
{
  std::vector<int> near;
  tracker.triangles_near(x, y, 1.5 * d, near);
  const auto &tri = tracker.triangles();
  int best = -1;
  double best_r = 0.0;
  for (int o : near) {
    if (tracker.broken_edges(o) != 0) continue;
    const double dx = tri[o].cx - x, dy = tri[o].cy - y;
    if (side != 0 && side * (dx * nx + dy * ny) <= 0.0) continue;
    const double r = std::hypot(dx, dy);
    if (best < 0 || r < best_r) best = o, best_r = r;
  }
  return best;
}

// the first line of path after 'from' whose direction turns by more than
// 'turn' from the one before it: where the crack behind kinked; 0 if none
size_t first_turn(const std::vector<CrackTracker::Line> &path, size_t from, double turn)
{
  const double cos_turn = std::cos(turn);
  for (size_t j = from + 1; j < path.size(); j++)
    if (path[j - 1].tx * path[j].tx + path[j - 1].ty * path[j].ty < cos_turn) return j;
  return 0;
}

// The interaction integral's weights about centre (its point, its
// direction the frame) over the annulus r_in..r_out, into g. path: the
// ideal lines of the crack behind centre (path[from] is centre's own), the
// crack running back from each line's point along its direction to the
// next one's, and on from the last along its direction. Where that crack
// kinks away from the frame's axis the auxiliary field's cut runs through
// material and the faces beyond are not along the axis: the line terms of
// brittle_tip_integral.h keep the integral exact there.
void integral_weights(const CrackTracker &tracker, const CrackTracker::Line &centre,
                      const std::vector<CrackTracker::Line> &path, size_t from, double r_in, double r_out,
                      TipGeometry &g)
{
  const std::vector<double> &xy = tracker.positions();
  const auto &tri = tracker.triangles();
  const TipMaterial &m = g.material;
  TipIntegral integral({centre.px, centre.py, centre.tx, centre.ty}, {r_in, r_out}, m.E, m.nu);
  std::map<int, int> slot;    // disk -> its entry in g.disk
  auto add_weights = [&](int field, const TipWeights &w) {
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
  auto add = [&](int o, int field) {
    TipWeights w;
    if (integral.weights(corners(tri[o], xy), corners(tri[field], xy), w)) add_weights(field, w);
  };
  // every triangle with a corner in the annulus: centroids within r_out + d
  std::vector<int> near;
  tracker.triangles_near(centre.px, centre.py, r_out + m.d, near);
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
  const size_t turn = path.empty() ? 0 : first_turn(path, from, KINK);
  if (!turn) return;
  const CrackTracker::Line &v = path[turn];
  if (std::hypot(v.px - centre.px, v.py - centre.py) >= r_out) return;
  const double h = LINE_STEP * m.d;
  // the auxiliary cut beyond the turn: back from the centre along the frame
  const double b = std::max(0.0, (centre.px - v.px) * centre.tx + (centre.py - v.py) * centre.ty);
  for (double s = b + 0.5 * h; s < r_out; s += h) {
    const double x = centre.px - s * centre.tx, y = centre.py - s * centre.ty;
    const int field = field_triangle(tracker, x, y, m.d, 0.0, 0.0, 0);
    TipWeights w;
    if (field >= 0 && integral.cut_weights(x, y, h, corners(tri[field], xy), w)) add_weights(field, w);
  }
  // both faces of every segment beyond the turn, then of the last line's continuation
  for (size_t j = turn; j < path.size(); j++) {
    const CrackTracker::Line &sg = path[j];
    const double len = j + 1 < path.size() ? std::hypot(sg.px - path[j + 1].px, sg.py - path[j + 1].py)
                                           : r_out + std::hypot(sg.px - centre.px, sg.py - centre.py);
    const double nx = -sg.ty, ny = sg.tx;
    for (double s = 0.5 * h; s < len; s += h) {
      const double x = sg.px - s * sg.tx, y = sg.py - s * sg.ty;
      for (int side = -1; side <= 1; side += 2) {
        const int field = field_triangle(tracker, x, y, m.d, nx, ny, side);
        TipWeights w;
        // the outward normal points from the material, on side 'side', into the crack
        if (field >= 0 && integral.face_weights(x, y, h, -side * nx, -side * ny, corners(tri[field], xy), w))
          add_weights(field, w);
      }
    }
  }
}

// tip_integral kinked/t: the young branch from the kink at path[turn] (the
// newest turn, within r_in of the tip l): its start is the oldest turn
// within r_in, so that a branch that turned again while young (its own K_II
// is not 0: the kink functions) is still read from its parent. Its angle
// and frame are the chord's from there to the tip, unless the chord is
// shorter than half a disk or turns more than 20 deg from the tip's own
// line (a start that wraps round a disk): then the tip's line's. T of the
// parent about the start, in the parent's frame, over the same annulus.
size_t young_branch(const CrackTracker &tracker, const std::vector<CrackTracker::Line> &path, size_t turn,
                    const CrackTracker::Line &l, double r_in, double r_out, TipGeometry &g)
{
  const TipMaterial &m = g.material;
  size_t start = turn;
  for (size_t j = first_turn(path, turn, KINK); j && std::hypot(path[j].px - l.px, path[j].py - l.py) < r_in;
       j = first_turn(path, j, KINK))
    start = j;
  const CrackTracker::Line &v = path[start];
  const double cx = l.px - v.px, cy = l.py - v.py, len = std::hypot(cx, cy);
  const double line = std::atan2(v.tx * l.ty - v.ty * l.tx, v.tx * l.tx + v.ty * l.ty);
  const double chord = std::atan2(v.tx * cy - v.ty * cx, v.tx * cx + v.ty * cy);
  const bool by_chord = len > 0.5 * m.d && std::fabs(chord - line) < CHORD_TURN;
  g.kink = by_chord ? chord : line;
  if (g.kink == 0.0) g.kink = 1e-300;    // still a young branch
  if (by_chord) g.fx = cx / len, g.fy = cy / len;
  g.branch_length = len;
  // the parent's T: the intact triangles about the start
  const auto &tri = tracker.triangles();
  const std::vector<double> &xy = tracker.positions();
  std::vector<int> near;
  tracker.triangles_near(v.px, v.py, r_out, near);
  std::vector<TStressTriangle> field;
  for (int o : near) {
    if (tracker.broken_edges(o) != 0) continue;
    TStressTriangle f{};
    for (int a = 0; a < 3; a++) {
      f.disk[a] = tri[o].v[a];
      f.x[a] = xy[2 * tri[o].v[a]];
      f.y[a] = xy[2 * tri[o].v[a] + 1];
    }
    field.push_back(f);
  }
  tstress_weights(v.px, v.py, v.tx, v.ty, r_in, r_out, m.E, m.nu, field, g.tdisk, g.tw);
  return start;
}

TipGeometry tip_geometry(const CrackTracker &tracker, int t, const TipDomainSize &size, const TipMaterial &m)
{
  const CrackTracker::Line l = tracker.line_at(t);
  const double behind = tracker.crack_length_behind(t, size.r_out * m.d);
  // at least the first ring of triangles around the tip (1.5 d)
  const double shrink = std::max(std::min(1.0, behind / (size.r_out * m.d)), 1.5 / size.r_out);
  const double r_in = shrink * size.r_in * m.d, r_out = shrink * size.r_out * m.d;
  const int walk = (int) std::ceil(r_out / (m.d / std::sqrt(3.0))) + 1;
  TipGeometry g{l, l.tx, l.ty, m, {}, {}, 0.0, {}, {}, 0.0};
  const std::vector<CrackTracker::Line> path =
      size.kinked ? tracker.ideal_path(t, 4 * walk) : std::vector<CrackTracker::Line>();
  if (path.empty()) {
    // tip_integral straight (or no ideal lines behind the tip): the frame
    // is the crack's mean direction within the domain (a pre-crack's: the
    // line fitted to it), as the integral assumes a straight crack there.
    // Not the tip's ideal direction alone: after a kink the crack behind the
    // tip still runs the old way, and the integral in the kinked frame
    // would read the old crack as mode II.
    const CrackTracker::Line pre = tracker.line_at(t, -1);
    tracker.mean_direction(t, walk, pre.tx, pre.ty, g.fx, g.fy);
    integral_weights(tracker, {l.px, l.py, g.fx, g.fy}, {}, 0, r_in, r_out, g);
    return g;
  }
  // tip_integral kinked: the tip's own frame, the kink's line terms
  const size_t turn = first_turn(path, 0, KINK);
  if (!turn || std::hypot(path[turn].px - l.px, path[turn].py - l.py) >= r_in) {
    // no kink within the inner radius, where the integral resolves it
    integral_weights(tracker, l, path, 0, r_in, r_out, g);
    return g;
  }
  // A branch shorter than r_in: the annulus sees the parent crack's field,
  // so the integral reads the parent's K about the kink's point, in the
  // parent's frame, and the branch tip's K follows by the first-order kink
  // functions (evaluate_tips). After an MTS kink its K_II is then 0: a
  // young branch grows straight, at the parent's K_eq.
  if (size.t_term) {
    const size_t start = young_branch(tracker, path, turn, l, r_in, r_out, g);
    integral_weights(tracker, path[start], path, start, r_in, r_out, g);
    return g;
  }
  const CrackTracker::Line &v = path[turn];
  g.kink = std::atan2(v.tx * l.ty - v.ty * l.tx, v.tx * l.tx + v.ty * l.ty);
  integral_weights(tracker, v, path, turn, r_in, r_out, g);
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
    TipIntensity K{0.5 * E * M[0], 0.5 * E * M[1]};
    if (g->kink != 0.0 && !g->tw.empty()) {
      // the branch tip's K from the parent's K and T (brittle_kink_functions.h)
      double T = 0.0;
      for (size_t q = 0; q < g->tdisk.size(); q++)
        for (int c = 0; c < 2; c++) T += g->tw[2 * q + c] * u[3 * g->tdisk[q] + c];
      const KinkFunctions f = kink_functions(g->kink);
      const double tl = T * std::sqrt(g->branch_length);
      K = {f.F[0][0] * K.K_I + f.F[0][1] * K.K_II + f.G[0] * tl, f.F[1][0] * K.K_I + f.F[1][1] * K.K_II + f.G[1] * tl};
    } else if (g->kink != 0.0) {
      // the branch tip's K from the parent's (Cotterell and Rice's first order)
      const double th = g->kink, c = 0.5 * std::cos(0.5 * th);
      K = {c * (K.K_I * (1.0 + std::cos(th)) - 3.0 * K.K_II * std::sin(th)),
           c * (K.K_I * std::sin(th) + K.K_II * (3.0 * std::cos(th) - 1.0))};
    }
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
