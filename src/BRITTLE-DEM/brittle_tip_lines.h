/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: ideal crack-tip lines kept per broken bond, by the bond's
   atom IDs (the same on every rank), for pairs track
   (brittle_crack_tracker.h). A line is a point, relative to the bond's
   midpoint in the lattice at rest (so it holds for any periodic image and
   any rigid motion), and a unit direction. Two owners keep them:
   - fix brittle/break, for the edges its tips broke (brittle_tip_track.h);
   - bond style brittle, for the edge nearest each end of a pre-crack that
     brittle/crack cut: the end itself is the tip's ideal point, and the
     segment's direction the crack's (instead of a line fitted to the
     centroids of the triangles the cut crossed, up to 0.3 d off the end).
   Packed as 6 doubles per line (a, b, point, direction) for restart and
   data files.
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_TIP_LINES_H
#define LMP_BRITTLE_TIP_LINES_H

#include "lmptype.h"

#include <array>
#include <map>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class BrittleTipLines {
 public:
  using Key = std::pair<tagint, tagint>;    // the bond's atom IDs, the smaller first
  using Line = std::array<double, 4>;       // point - midpoint at rest, direction

  static Key key(tagint a, tagint b) { return a < b ? Key(a, b) : Key(b, a); }

  void keep(tagint a, tagint b, const Line &l) { lines[key(a, b)] = l; }
  // keep the lines of 'other' whose bonds have none here
  void add_missing(const BrittleTipLines &other)
  {
    for (const auto &l : other.lines) lines.insert(l);
  }
  const Line *find(tagint a, tagint b) const
  {
    const auto it = lines.find(key(a, b));
    return it == lines.end() ? nullptr : &it->second;
  }
  const std::map<Key, Line> &all() const { return lines; }
  bool empty() const { return lines.empty(); }
  int size() const { return (int) lines.size(); }
  void clear() { lines.clear(); }

  std::vector<double> packed() const
  {
    std::vector<double> v;
    for (const auto &l : lines) {
      v.push_back((double) l.first.first);
      v.push_back((double) l.first.second);
      v.insert(v.end(), l.second.begin(), l.second.end());
    }
    return v;
  }
  void unpack(const double *v, int nlines)
  {
    lines.clear();
    for (int q = 0; q < nlines; q++, v += 6) keep((tagint) v[0], (tagint) v[1], {v[2], v[3], v[4], v[5]});
  }

 private:
  std::map<Key, Line> lines;
};

}    // namespace LAMMPS_NS

#endif
