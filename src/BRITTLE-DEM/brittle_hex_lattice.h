/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the geometry of the hexagonal disk lattice at any angle.
   Pure functions, no LAMMPS types.

   Disk centres p(i, j) = o + d (i e1 + j e2), e1 = (cos phi, sin phi),
   e2 = (cos(phi + pi/3), sin(phi + pi/3)). Placement: a disk centre at a given point (o = that
   point), or a given point the centroid of the triangle p(0,0), p(1,0),
   p(0,1) (o = point - d (e1 + e2) / 3).
------------------------------------------------------------------------- */

#ifndef BRITTLE_HEX_LATTICE_H
#define BRITTLE_HEX_LATTICE_H

#include <cmath>

namespace BrittleDEM {

struct HexLattice {
  double d;          // disk diameter, the nearest-neighbour distance
  double ox, oy;     // the centre of disk (0, 0)
  double e1x, e1y, e2x, e2y;

  // a disk centre at (x, y)
  static HexLattice with_disk_at(double d, double phi, double x, double y)
  {
    HexLattice L{d, x, y, std::cos(phi), std::sin(phi), std::cos(phi + M_PI / 3.0),
                 std::sin(phi + M_PI / 3.0)};
    return L;
  }
  // (x, y) the centroid of a lattice triangle
  static HexLattice with_centroid_at(double d, double phi, double x, double y)
  {
    HexLattice L = with_disk_at(d, phi, x, y);
    L.ox = x - d * (L.e1x + L.e2x) / 3.0;
    L.oy = y - d * (L.e1y + L.e2y) / 3.0;
    return L;
  }

  // lattice coordinates (u, v) of the point (x, y): p(u, v) = (x, y)
  void coordinates(double x, double y, double &u, double &v) const
  {
    const double det = d * (e1x * e2y - e1y * e2x);    // d sin(pi/3)
    const double rx = x - ox, ry = y - oy;
    u = (rx * e2y - ry * e2x) / det;
    v = (ry * e1x - rx * e1y) / det;
  }
};

}    // namespace BrittleDEM

#endif
