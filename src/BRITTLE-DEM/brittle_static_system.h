/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the linear statics of a bonded disk lattice under imposed
   displacements, for quasi-static crack growth (brittle/quasistatic).

   Unknowns: x, y and theta of every disk. Each bond contributes
   kn n n^T + kt t t^T, n and t its linearised rows of dn and dt (the
   contact law of MODEL.md 2, brittle_contact_law.h); a broken bond with a
   contact pushes with kn along its row n only while n.q < 0 (an active
   set, settled at every solve). The load is one set of imposed
   displacements at unit load factor; the problem is linear and
   positively homogeneous, so every load factor scales that solution.

   One sparse Cholesky factorisation (brittle_static_factor.h), then every
   change of stiffness (a rupture, a contact closing or opening, a degree
   of freedom removed) is a low-rank update by the Woodbury identity,
   until the rank grows past a limit and the matrix is factorised again.

   Mechanisms are removed as they appear, so the matrix stays definite:
   a disk left with one bond (or none) carries no load and is dropped
   with that bond (it follows the disk it hung from, so that bond stays
   unstrained; a contact closing onto it brings it back); a disk whose bonds have no tangential stiffness
   (nu = 1/3, or only contacts left) loses its rotation unknown; a piece
   of the lattice whose imposed displacements leave it free to move
   rigidly (a fragment, or one half of a body cut through) is held in the
   free rigid modes at one disk each ("gauges"), which moves it rigidly
   and changes no force. A mechanism that these miss (a rigid cluster
   hanging by one bond) carries no load either: after the start it is held
   at the unknown where the factorisation breaks down (and freed if it is
   loaded later); at the start it raises StaticSingular, naming a disk of
   it. The update's columns are scaled to order one and the factorisation
   to a unit diagonal, so no pivot test depends on the units.

   Pure C++ and Eigen, no LAMMPS types.
------------------------------------------------------------------------- */

#ifndef BRITTLE_STATIC_SYSTEM_H
#define BRITTLE_STATIC_SYSTEM_H

#include "brittle_static_factor.h"

#include <Eigen/Dense>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace BrittleDEM {

struct StaticBond {
  int a = 0, b = 0;                 // disk indices
  double n[6] = {0, 0, 0, 0, 0, 0};    // row of dn (or of a face contact's gap) over
  double t[6] = {0, 0, 0, 0, 0, 0};    // (x, y, theta of a, x, y, theta of b); row of dt
  double kn = 0.0, kt = 0.0;
  enum Kind { INTACT, CONTACT, OPEN };    // CONTACT: broken, pushes along n when closed
  Kind kind = INTACT;
};

class StaticSingular : public std::runtime_error {
 public:
  StaticSingular(const std::string &what, int disk) : std::runtime_error(what), disk(disk) {}
  int disk;    // a disk of the mechanism, -1 if not known
};

class StaticSystem {
 public:
  struct Options {
    int max_columns = 400;           // rank of the Woodbury update before refactorising
    double column_memory = 1.0e9;    // bytes for the update's solved columns
  };
  // imposed: 3 per disk, the unit-load displacement of a held unknown, NaN
  // where free; xy: 2 per disk, the positions (for the rigid modes)
  StaticSystem(int ndisks, std::vector<StaticBond> bonds, std::vector<double> imposed,
               std::vector<double> xy, Options options);
  StaticSystem(int ndisks, std::vector<StaticBond> bonds, std::vector<double> imposed,
               std::vector<double> xy);
  ~StaticSystem();

  // a rupture: the bond keeps a compression-only contact, or nothing
  void break_bond(int b, bool contact);

  // the unit-load equilibrium: 3 per disk (x, y, theta), contacts settled
  const std::vector<double> &solve();

  const StaticBond &bond(int b) const { return bonds[b]; }
  // the bonds of disk k: n of them from the returned pointer
  const int *bonds_of(int k, int &n) const
  {
    n = adjacency_start[k + 1] - adjacency_start[k];
    return adjacency.data() + adjacency_start[k];
  }
  int nbonds() const { return (int) bonds.size(); }
  // at the last solve: the bond's normal and tangential measures (n.q, t.q)
  double normal(int b) const;
  double tangential(int b) const;
  // the stiffness the bond contributes now (0 when open, dropped, or a
  // contact that is not closed)
  double normal_stiffness(int b) const;
  double tangential_stiffness(int b) const;
  bool contact_closed(int b) const { return closed[b]; }
  // the disk was dropped: it carries no load
  bool dropped_disk(int k) const;
  // the bonds' forces on every unknown at the last solve: at a held one,
  // the force its imposed displacement applies to the body
  std::vector<double> nodal_forces() const;
  // unknowns held only to fix a free rigid motion (gauges), as dofs 3k + c
  std::vector<int> gauges() const;

  struct Counters {
    long factorizations = 0, column_solves = 0, solves = 0, contact_iterations = 0;
    long mechanisms = 0;    // unknowns held against mechanisms found by the factorisation
    int columns = 0;    // rank of the present update
    double factor_nonzeros = 0.0;
    double seconds_factor = 0.0, seconds_columns = 0.0, seconds_solve = 0.0, seconds_topology = 0.0;
  };
  const Counters &counters() const { return count; }

 private:
  // GAUGED: held against a rigid motion of its piece; MECHANISM: held
  // against a mechanism the factorisation found
  enum DofStatus : char { FREE, IMPOSED, DROPPED, GAUGED, MECHANISM };
  struct Column {
    int bond;      // -1 for a dof column
    int which;     // 0: the bond's row n, 1: its row t, 2: a held dof
    int dof;
    double s;      // the change of stiffness (infinite: a dof held at 0); +-1 once
                   // the column is scaled to order one (add_columns)
    double pull;   // w . (imposed values) over the held unknowns it touches
  };

  int ndisks;
  std::vector<StaticBond> bonds;
  std::vector<double> imposed, xy;
  Options options;
  std::vector<char> status;          // per dof, now
  std::vector<char> disk_gone;       // per disk: dropped
  std::vector<int> parent_bond;      // per dropped disk: the bond it hung by, or -1
  std::vector<int> drop_order;       // the disks in the order they were dropped
  std::vector<char> closed;          // per bond: a contact that is closed
  std::vector<char> bond_dropped;    // per bond: removed with a dropped disk
  std::vector<int> adjacency_start, adjacency;    // the bonds of every disk
  bool topology_dirty = true;
  bool hold_mechanisms = false;    // hold the mechanisms a factorisation finds (not at the start)
  // the stiff-bond graph, kept as bonds change
  std::vector<double> snap_kn, snap_kt;    // per bond: the stiffness counted below
  std::vector<int> degree, ktcount;        // per disk: stiff bonds, bonds with kt
  std::vector<int> touched, cuts;          // disks to look at again; bonds that lost all
  bool rigid_full = true;                  // pieces may have joined: look at all
  std::vector<int> seen;                   // search marks
  int stamp = 0;
  std::vector<char> bond_dirty, dof_dirty;
  std::vector<int> dirty_bonds, dirty_dofs;

  // the factorised base and its update
  std::vector<char> base_status;
  std::vector<double> base_kn, base_kt;
  std::vector<int> row_of;           // dof -> row of the base matrix, -1 if none
  std::vector<int> dof_of_row;
  StaticFactor factor;
  Eigen::VectorXd y0;                // A^{-1} b0
  Eigen::VectorXd base_diag;         // the diagonal of A
  std::vector<Column> columns;
  std::vector<std::vector<int>> bond_columns;    // per bond, its columns
  std::vector<int> dof_column;                   // per dof, its column or -1
  std::vector<std::vector<int>> column_rows;     // each column's entries
  std::vector<std::vector<double>> column_vals;
  int capacity = 0;                              // columns Z has room for
  Eigen::MatrixXd Z, G;              // A^{-1} W and W^T A^{-1} W

  std::vector<double> u, measure_n, measure_t;
  Counters count;

  double kn_now(int b) const;
  double kt_now(int b) const;
  void mark_bond(int b);
  void mark_dof(int d, char to);
  void refresh(int b);
  void prune();
  void revive(int k);
  void follow_dropped();
  bool connected(int a, int b);
  void update_rigid_modes();
  void fix_rigid_modes();
  void refactorize();
  long factorize_base(Eigen::VectorXd &b0);
  void sync();
  void add_columns(const std::vector<Column> &added);
  void remove_column(int c);
  // the column's entries on base rows, and its pull from the imposed values
  void column_entries(const Column &c, std::vector<int> &rows, std::vector<double> &vals,
                      double &imposed_part) const;
  void displacements();
  bool settle_contacts();
  bool release_loaded_holds();
  int dof_of_mechanism();
  [[noreturn]] void singular(const std::string &why, int disk);
};

}    // namespace BrittleDEM

#endif
