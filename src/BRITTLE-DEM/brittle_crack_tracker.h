/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the crack tips of a gathered lattice, for the tracking
   rule (pairs track) of brittle/quasistatic.

   A crack runs through lattice triangles, entering and leaving each one
   across a broken edge. A triangle with exactly one broken edge is a tip:
   the crack has entered it and not left. Each tip carries the crack's
   ideal line, a point on it and its direction: stored for the entry edge
   (an advance's, or a pre-crack's end: brittle_tip_lines.h), else fitted
   to the centroids of the triangles the crack crossed before. The crack
   advances through one of the tip's two other edges: the one that keeps the lattice path nearest the
   ideal line continued along the kinked direction (error diffusion), so
   that the path follows the line at any lattice angle. No LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_CRACK_TRACKER_H
#define BRITTLE_CRACK_TRACKER_H

#include <map>
#include <utility>
#include <vector>

namespace BrittleDEM {

class CrackTracker {
 public:
  struct Triangle {
    int v[3];         // disks
    int e[3];         // links; e[q] joins v[(q + 1) % 3] and v[(q + 2) % 3]
    double cx, cy;    // centroid
  };
  struct Line {
    double px, py;    // the ideal tip
    double tx, ty;    // the crack's direction there
  };
  struct Advance {
    int exit;         // the link to break
    Line line;        // the ideal line after the advance
  };

  // disks at xy (2 per disk), links joining disks ends[2 b], ends[2 b + 1]
  CrackTracker(const std::vector<double> &xy, const std::vector<int> &ends);

  const std::vector<Triangle> &triangles() const { return tri; }
  const std::vector<double> &positions() const { return pos; }    // the disks', 2 each
  // the triangle of disk k and its partners i, j (-1 if they form none)
  int triangle_of(int k, int i, int j) const;
  // count broken edges: broken[b] for every link
  void update(const std::vector<char> &broken);
  int broken_edges(int t) const { return nbroken[t]; }
  int entry_of(int t) const;    // a tip's broken edge
  // the triangle across t's only intact edge, if it has no broken edge; else -1
  int intact_neighbour(int t) const;

  // the ideal line at tip t: max_walk 0, the line stored for its entry
  // edge, else as for -1; max_walk > 0 (-1): fitted to the centroids of the
  // last max_walk (64) triangles the crack crossed, the tip's included
  Line line_at(int t, int max_walk = 0) const;
  // the crack's mean direction over the last 'walk' edges it crossed into
  // tip t: each edge's stored direction, (fx, fy) where it has none (a
  // pre-crack's edge)
  void mean_direction(int t, int walk, double fx, double fy, double &dx, double &dy) const;
  // the length of the crack behind tip t along its triangles' centroids,
  // counted up to 'enough'
  double crack_length_behind(int t, double enough) const;
  // the exit of tip t along direction (dx, dy) from its ideal line
  Advance advance(int t, const Line &at, double dx, double dy) const;
  // the stored ideal lines of the edges the crack crossed into tip t, the
  // entry edge's first, up to 'walk' of them or the first edge with none
  std::vector<Line> ideal_path(int t, int walk) const;
  // keep the line of an advance for its exit link
  void store(int link, const Line &l) { lines[link] = l; }
  // the triangles whose centroids lie within r of (x, y)
  void triangles_near(double x, double y, double r, std::vector<int> &out) const;

 private:
  std::vector<double> pos;
  std::vector<Triangle> tri;
  std::vector<int> tri_of_link;    // two per link, -1 where none
  std::vector<int> nbroken;
  std::vector<char> is_broken;
  std::map<std::pair<int, int>, int> link_index;
  std::map<std::pair<int, std::pair<int, int>>, int> by_vertices;
  std::map<int, Line> lines;
  // centroids binned on a square grid of cell 'cell' from (x0, y0)
  double cell = 1.0, x0 = 0.0, y0 = 0.0;
  int nx = 0, ny = 0;
  std::vector<std::vector<int>> bins;
  void bin_triangles();

  int other_triangle(int link, int t) const;
  // which of t's edges (0, 1, 2) link e is
  int slot_of(int t, int e) const { return tri[t].e[0] == e ? 0 : tri[t].e[1] == e ? 1 : 2; }
  // Back along the crack from tip t: visit(e, o) for the entry edge e and
  // the triangle o beyond it (-1 at a free edge), then on across o's other
  // broken edge while o is one the crack crossed (two broken edges) and
  // visit returns true.
  template <class Visit> void walk_back(int t, Visit visit) const
  {
    int came = entry_of(t), cur = t;
    while (came >= 0) {
      const int next = other_triangle(came, cur);
      if (!visit(came, next) || next < 0 || nbroken[next] != 2) return;
      int onward = -1;
      for (int e : tri[next].e)
        if (e != came && is_broken[e]) onward = e;
      came = onward;
      cur = next;
    }
  }
  // the centroid beyond edge q of triangle t (mirrored where none)
  void beyond(int t, int q, double &x, double &y) const;
};

}    // namespace BrittleDEM

#endif
