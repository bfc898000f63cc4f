/* ----------------------------------------------------------------------
   BRITTLE-DEM: crack tips and their ideal lines (brittle_crack_tracker.h)
------------------------------------------------------------------------- */

#include "brittle_crack_tracker.h"

#include <algorithm>
#include <cmath>

using namespace BrittleDEM;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double ADJACENT = 0.3;    // two bonds this close to 60 degrees apart are adjacent
constexpr int MAX_WALK = 64;        // triangles a fitted line looks back over

std::pair<int, int> key(int a, int b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}
}    // namespace

CrackTracker::CrackTracker(const std::vector<double> &xy, const std::vector<int> &ends) : pos(xy)
{
  const int n = (int) xy.size() / 2, nl = (int) ends.size() / 2;
  std::vector<std::vector<int>> around(n);
  for (int b = 0; b < nl; b++) {
    link_index[key(ends[2 * b], ends[2 * b + 1])] = b;
    around[ends[2 * b]].push_back(ends[2 * b + 1]);
    around[ends[2 * b + 1]].push_back(ends[2 * b]);
  }
  tri_of_link.assign(2 * nl, -1);
  for (int k = 0; k < n; k++) {
    std::vector<std::pair<double, int>> by_angle;
    for (int p : around[k])
      by_angle.push_back({std::atan2(pos[2 * p + 1] - pos[2 * k + 1], pos[2 * p] - pos[2 * k]), p});
    std::sort(by_angle.begin(), by_angle.end());
    const int m = (int) by_angle.size();
    for (int q = 0; q < m && m > 1; q++) {
      const auto &a = by_angle[q], &b = by_angle[(q + 1) % m];
      double gap = b.first - a.first;
      if (gap < 0.0) gap += 2.0 * PI;
      if (std::fabs(gap - PI / 3.0) > ADJACENT) continue;
      const auto ij = link_index.find(key(a.second, b.second));
      if (ij == link_index.end()) continue;
      int v[3] = {k, a.second, b.second};
      std::sort(v, v + 3);
      const auto id = std::make_pair(v[0], std::make_pair(v[1], v[2]));
      if (by_vertices.count(id)) continue;
      Triangle t;
      for (int r = 0; r < 3; r++) t.v[r] = v[r];
      for (int r = 0; r < 3; r++) t.e[r] = link_index.at(key(v[(r + 1) % 3], v[(r + 2) % 3]));
      t.cx = (pos[2 * v[0]] + pos[2 * v[1]] + pos[2 * v[2]]) / 3.0;
      t.cy = (pos[2 * v[0] + 1] + pos[2 * v[1] + 1] + pos[2 * v[2] + 1]) / 3.0;
      const int it = (int) tri.size();
      by_vertices[id] = it;
      tri.push_back(t);
      for (int r = 0; r < 3; r++) {
        int *slot = &tri_of_link[2 * t.e[r]];
        (slot[0] < 0 ? slot[0] : slot[1]) = it;
      }
    }
  }
  nbroken.assign(tri.size(), 0);
  bin_triangles();
}

void CrackTracker::bin_triangles()
{
  if (tri.empty()) return;
  // cells of a few lattice spacings: a triangle's longest edge
  double edge = 0.0, xmax = tri[0].cx, ymax = tri[0].cy;
  x0 = tri[0].cx, y0 = tri[0].cy;
  for (const Triangle &t : tri) {
    edge = std::max(edge, std::hypot(pos[2 * t.v[0]] - pos[2 * t.v[1]], pos[2 * t.v[0] + 1] - pos[2 * t.v[1] + 1]));
    x0 = std::min(x0, t.cx), y0 = std::min(y0, t.cy);
    xmax = std::max(xmax, t.cx), ymax = std::max(ymax, t.cy);
  }
  cell = 4.0 * edge;
  nx = (int) ((xmax - x0) / cell) + 1;
  ny = (int) ((ymax - y0) / cell) + 1;
  bins.assign((size_t) nx * ny, {});
  for (size_t t = 0; t < tri.size(); t++) {
    const int ix = (int) ((tri[t].cx - x0) / cell), iy = (int) ((tri[t].cy - y0) / cell);
    bins[(size_t) iy * nx + ix].push_back((int) t);
  }
}

void CrackTracker::triangles_near(double x, double y, double r, std::vector<int> &out) const
{
  out.clear();
  if (bins.empty()) return;
  const int ix0 = std::max(0, (int) std::floor((x - r - x0) / cell));
  const int ix1 = std::min(nx - 1, (int) std::floor((x + r - x0) / cell));
  const int iy0 = std::max(0, (int) std::floor((y - r - y0) / cell));
  const int iy1 = std::min(ny - 1, (int) std::floor((y + r - y0) / cell));
  for (int iy = iy0; iy <= iy1; iy++)
    for (int ix = ix0; ix <= ix1; ix++)
      for (int t : bins[(size_t) iy * nx + ix])
        if (std::hypot(tri[t].cx - x, tri[t].cy - y) <= r) out.push_back(t);
}

int CrackTracker::triangle_of(int k, int i, int j) const
{
  int v[3] = {k, i, j};
  std::sort(v, v + 3);
  const auto f = by_vertices.find(std::make_pair(v[0], std::make_pair(v[1], v[2])));
  return f == by_vertices.end() ? -1 : f->second;
}

void CrackTracker::update(const std::vector<char> &broken)
{
  is_broken = broken;
  for (size_t t = 0; t < tri.size(); t++) {
    nbroken[t] = 0;
    for (int e : tri[t].e) nbroken[t] += broken[e] ? 1 : 0;
  }
}

int CrackTracker::entry_of(int t) const
{
  for (int e : tri[t].e)
    if (is_broken[e]) return e;
  return -1;
}

int CrackTracker::intact_neighbour(int t) const
{
  int found = -1;
  for (int e : tri[t].e)
    if (!is_broken[e]) {
      if (found >= 0) return -1;    // more than one intact edge
      found = other_triangle(e, t);
    }
  return found >= 0 && nbroken[found] == 0 ? found : -1;
}

int CrackTracker::other_triangle(int link, int t) const
{
  const int a = tri_of_link[2 * link], b = tri_of_link[2 * link + 1];
  return a == t ? b : a;
}

void CrackTracker::beyond(int t, int q, double &x, double &y) const
{
  const int o = other_triangle(tri[t].e[q], t);
  if (o >= 0) {
    x = tri[o].cx;
    y = tri[o].cy;
    return;
  }
  // no triangle there (a free edge): the centroid mirrored across the edge
  const int a = tri[t].v[(q + 1) % 3], b = tri[t].v[(q + 2) % 3];
  const double mx = 0.5 * (pos[2 * a] + pos[2 * b]), my = 0.5 * (pos[2 * a + 1] + pos[2 * b + 1]);
  x = 2.0 * mx - tri[t].cx;
  y = 2.0 * my - tri[t].cy;
}

CrackTracker::Line CrackTracker::line_at(int t, int max_walk) const
{
  const int entry = entry_of(t);
  if (max_walk == 0) {
    const auto stored = lines.find(entry);
    if (stored != lines.end()) return stored->second;
  }
  if (max_walk <= 0) max_walk = MAX_WALK;

  // fit a line to the centroids of the triangles the crack crossed
  std::vector<double> cx{tri[t].cx}, cy{tri[t].cy};
  walk_back(t, [&](int, int o) {
    if (o < 0 || nbroken[o] != 2 || (int) cx.size() >= max_walk) return false;
    cx.push_back(tri[o].cx);
    cy.push_back(tri[o].cy);
    return true;
  });
  Line l{tri[t].cx, tri[t].cy, 0.0, 0.0};
  if (cx.size() == 1) {
    // only the tip: the crack came in across the entry edge
    double bx, by;
    beyond(t, slot_of(t, entry), bx, by);
    const double dx = tri[t].cx - bx, dy = tri[t].cy - by, r = std::hypot(dx, dy);
    l.tx = dx / r;
    l.ty = dy / r;
    return l;
  }
  const int m = (int) cx.size();
  double mx = 0.0, my = 0.0;
  for (int q = 0; q < m; q++) mx += cx[q] / m, my += cy[q] / m;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int q = 0; q < m; q++) {
    sxx += (cx[q] - mx) * (cx[q] - mx);
    syy += (cy[q] - my) * (cy[q] - my);
    sxy += (cx[q] - mx) * (cy[q] - my);
  }
  const double a = 0.5 * std::atan2(2.0 * sxy, sxx - syy);    // the principal axis
  l.tx = std::cos(a);
  l.ty = std::sin(a);
  if (l.tx * (cx[0] - cx[m - 1]) + l.ty * (cy[0] - cy[m - 1]) < 0.0) l.tx = -l.tx, l.ty = -l.ty;
  const double s = l.tx * (cx[0] - mx) + l.ty * (cy[0] - my);
  l.px = mx + s * l.tx;
  l.py = my + s * l.ty;
  return l;
}

void CrackTracker::mean_direction(int t, int walk, double fx, double fy, double &dx, double &dy) const
{
  dx = dy = 0.0;
  int seen = 0;
  walk_back(t, [&](int e, int) {
    if (seen >= walk) return false;
    const auto stored = lines.find(e);
    dx += stored != lines.end() ? stored->second.tx : fx;
    dy += stored != lines.end() ? stored->second.ty : fy;
    return ++seen < walk;
  });
  const double r = std::hypot(dx, dy);
  if (r > 0.0) dx /= r, dy /= r;
  else dx = fx, dy = fy;
}

double CrackTracker::crack_length_behind(int t, double enough) const
{
  const int entry = entry_of(t);
  // across the entry edge: half the way to the next centroid at least
  double bx, by;
  beyond(t, slot_of(t, entry), bx, by);
  double length = 0.5 * std::hypot(tri[t].cx - bx, tri[t].cy - by);
  int prev = t;
  walk_back(t, [&](int, int o) {
    if (o < 0 || length >= enough) return false;
    length += std::hypot(tri[o].cx - tri[prev].cx, tri[o].cy - tri[prev].cy);
    prev = o;
    return true;
  });
  return length;
}

std::vector<CrackTracker::Line> CrackTracker::ideal_path(int t, int walk) const
{
  std::vector<Line> out;
  walk_back(t, [&](int e, int) {
    const auto it = lines.find(e);
    if (it == lines.end()) return false;
    out.push_back(it->second);
    return (int) out.size() < walk;
  });
  return out;
}

CrackTracker::Advance CrackTracker::advance(int t, const Line &at, double dx, double dy) const
{
  Advance best{-1, at};
  double best_off = 0.0, best_ahead = 0.0;
  bool best_forward = false;
  for (int q = 0; q < 3; q++) {
    const int e = tri[t].e[q];
    if (is_broken[e]) continue;
    double x, y;
    beyond(t, q, x, y);
    const double ahead = dx * (x - at.px) + dy * (y - at.py);
    const double off = std::fabs(dx * (y - at.py) - dy * (x - at.px));
    const bool forward = ahead > 0.0;
    const bool better = best.exit < 0 || (forward && !best_forward) ||
        (forward == best_forward && (forward ? off < best_off : ahead > best_ahead));
    if (!better) continue;
    best.exit = e;
    best.line = {at.px + ahead * dx, at.py + ahead * dy, dx, dy};
    best_off = off;
    best_ahead = ahead;
    best_forward = forward;
  }
  return best;
}
