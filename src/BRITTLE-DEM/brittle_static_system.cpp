/* ----------------------------------------------------------------------
   BRITTLE-DEM: linear statics of the lattice (see brittle_static_system.h)
------------------------------------------------------------------------- */

#include "brittle_static_system.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

using namespace BrittleDEM;

namespace {
double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
constexpr double HELD = std::numeric_limits<double>::infinity();    // a dof held at 0
constexpr double RIGID_TOLERANCE = 1e-10;    // a rigid mode no held unknown moves
constexpr double UPDATE_PIVOT = 1e-13;       // a pivot of the update this small: singular
constexpr int MAX_CONTACT_ITERATIONS = 200;
constexpr int MAX_MECHANISMS = 10000;        // held at one factorisation
constexpr double LOADED_HOLD = 1e-9;         // a held mechanism's force against the largest reaction

// the dof of entry q (0..5) of a bond's rows
inline int dof_of(const StaticBond &b, int q)
{
  return 3 * (q < 3 ? b.a : b.b) + q % 3;
}
}    // namespace

StaticSystem::StaticSystem(int ndisks_, std::vector<StaticBond> bonds_,
                           std::vector<double> imposed_, std::vector<double> xy_) :
    StaticSystem(ndisks_, std::move(bonds_), std::move(imposed_), std::move(xy_), Options())
{
}

StaticSystem::StaticSystem(int ndisks_, std::vector<StaticBond> bonds_,
                           std::vector<double> imposed_, std::vector<double> xy_,
                           Options options_) :
    ndisks(ndisks_), bonds(std::move(bonds_)), imposed(std::move(imposed_)), xy(std::move(xy_)),
    options(options_)
{
  const int ndof = 3 * ndisks, nb = (int) bonds.size();
  if ((int) imposed.size() != ndof || (int) xy.size() != 2 * ndisks)
    throw std::invalid_argument("StaticSystem: imposed needs 3 and xy 2 values per disk");
  status.assign(ndof, FREE);
  for (int d = 0; d < ndof; d++)
    if (!std::isnan(imposed[d])) status[d] = IMPOSED;
  disk_gone.assign(ndisks, 0);
  parent_bond.assign(ndisks, -1);
  closed.assign(nb, 0);
  bond_dropped.assign(nb, 0);
  bond_dirty.assign(nb, 0);
  dof_dirty.assign(ndof, 0);
  dof_column.assign(ndof, -1);
  bond_columns.resize(nb);
  measure_n.assign(nb, 0.0);
  measure_t.assign(nb, 0.0);
  u.assign(ndof, 0.0);
  adjacency_start.assign(ndisks + 1, 0);
  for (const StaticBond &b : bonds) {
    if (b.a < 0 || b.b < 0 || b.a >= ndisks || b.b >= ndisks || b.a == b.b)
      throw std::invalid_argument("StaticSystem: a bond joins disks that do not exist");
    adjacency_start[b.a + 1]++;
    adjacency_start[b.b + 1]++;
  }
  for (int k = 0; k < ndisks; k++) adjacency_start[k + 1] += adjacency_start[k];
  adjacency.assign(adjacency_start[ndisks], 0);
  std::vector<int> fill(adjacency_start.begin(), adjacency_start.end() - 1);
  for (int b = 0; b < nb; b++) {
    adjacency[fill[bonds[b].a]++] = b;
    adjacency[fill[bonds[b].b]++] = b;
  }
  degree.assign(ndisks, 0);
  ktcount.assign(ndisks, 0);
  seen.assign(ndisks, 0);
  snap_kn.assign(nb, 0.0);
  snap_kt.assign(nb, 0.0);
  for (int b = 0; b < nb; b++) refresh(b);
  for (int k = 0; k < ndisks; k++) touched.push_back(k);
  prune();
  fix_rigid_modes();
  cuts.clear();
  rigid_full = false;
  topology_dirty = false;
  refactorize();
  hold_mechanisms = true;    // from now on, mechanisms come from ruptures
}

StaticSystem::~StaticSystem() = default;

/* ---------------------------------------------------------------------- */

double StaticSystem::kn_now(int b) const
{
  if (bond_dropped[b]) return 0.0;
  const StaticBond &s = bonds[b];
  if (s.kind == StaticBond::INTACT) return s.kn;
  return s.kind == StaticBond::CONTACT && closed[b] ? s.kn : 0.0;
}

double StaticSystem::kt_now(int b) const
{
  return !bond_dropped[b] && bonds[b].kind == StaticBond::INTACT ? bonds[b].kt : 0.0;
}

double StaticSystem::normal(int b) const
{
  return measure_n[b];
}

double StaticSystem::tangential(int b) const
{
  return measure_t[b];
}

double StaticSystem::normal_stiffness(int b) const
{
  return kn_now(b);
}

double StaticSystem::tangential_stiffness(int b) const
{
  return kt_now(b);
}

bool StaticSystem::dropped_disk(int k) const
{
  return disk_gone[k];
}

std::vector<int> StaticSystem::gauges() const
{
  std::vector<int> out;
  for (int d = 0; d < 3 * ndisks; d++)
    if (status[d] == GAUGED) out.push_back(d);
  return out;
}

void StaticSystem::mark_bond(int b)
{
  if (!bond_dirty[b]) dirty_bonds.push_back(b);
  bond_dirty[b] = 1;
  refresh(b);
  topology_dirty = true;
}

void StaticSystem::mark_dof(int d, char to)
{
  if (status[d] == to) return;
  status[d] = to;
  if (!dof_dirty[d]) dirty_dofs.push_back(d);
  dof_dirty[d] = 1;
}

void StaticSystem::break_bond(int b, bool contact)
{
  bonds[b].kind = contact ? StaticBond::CONTACT : StaticBond::OPEN;
  closed[b] = 0;
  mark_bond(b);
  topology_dirty = true;
}

/* ----------------------------------------------------------------------
   mechanisms: a disk with one bond (none held) carries no load, so it and
   that bond go, which may leave its neighbour with one; a disk without
   tangential stiffness loses its rotation; a disk with no bond at all
   keeps only its held unknowns
------------------------------------------------------------------------- */

// a bond's stiffness changed: keep the disks' counts of stiff bonds, and
// note the disks to look at again and the cuts (bonds that lost it all)
void StaticSystem::refresh(int b)
{
  const double kn = kn_now(b), kt = kt_now(b);
  if (kn == snap_kn[b] && kt == snap_kt[b]) return;
  const int was = snap_kn[b] > 0.0 || snap_kt[b] > 0.0, is = kn > 0.0 || kt > 0.0;
  const int spun = snap_kt[b] > 0.0, spins = kt > 0.0;
  for (int k : {bonds[b].a, bonds[b].b}) {
    degree[k] += is - was;
    ktcount[k] += spins - spun;
    touched.push_back(k);
  }
  if (was && !is) cuts.push_back(b);
  if (!was && is) rigid_full = true;    // pieces may have joined
  snap_kn[b] = kn;
  snap_kt[b] = kt;
}

void StaticSystem::prune()
{
  auto held = [&](int k) {
    return status[3 * k] == IMPOSED || status[3 * k + 1] == IMPOSED || status[3 * k + 2] == IMPOSED;
  };
  while (!touched.empty()) {
    const int k = touched.back();
    touched.pop_back();
    if (disk_gone[k]) continue;
    if (degree[k] <= 1 && !held(k)) {
      disk_gone[k] = 1;
      parent_bond[k] = -1;
      drop_order.push_back(k);
      for (int c = 0; c < 3; c++) mark_dof(3 * k + c, DROPPED);
      for (int q = adjacency_start[k]; q < adjacency_start[k + 1]; q++) {
        const int b = adjacency[q];
        if (bond_dropped[b] || (snap_kn[b] <= 0.0 && snap_kt[b] <= 0.0)) continue;
        parent_bond[k] = b;    // the one bond it hangs by
        bond_dropped[b] = 1;
        mark_bond(b);    // touches the neighbour
      }
      continue;
    }
    if (degree[k] == 0)
      for (int c = 0; c < 3; c++)
        if (status[3 * k + c] != IMPOSED) mark_dof(3 * k + c, DROPPED);
    if (ktcount[k] == 0 && status[3 * k + 2] == FREE) mark_dof(3 * k + 2, DROPPED);
  }
}

// a contact closes onto a dropped disk: it and the disks it hung from
// carry load again, with the bonds they were dropped with
void StaticSystem::revive(int k)
{
  std::vector<int> chain;
  for (int q = k; q >= 0 && disk_gone[q];) {
    chain.push_back(q);
    disk_gone[q] = 0;
    const int b = parent_bond[q];
    q = b < 0 ? -1 : (bonds[b].a == q ? bonds[b].b : bonds[b].a);
  }
  for (int q : chain) {
    for (int c = 0; c < 3; c++)
      if (status[3 * q + c] != IMPOSED) mark_dof(3 * q + c, FREE);
    for (int a = adjacency_start[q]; a < adjacency_start[q + 1]; a++) {
      const int b = adjacency[a], o = bonds[b].a == q ? bonds[b].b : bonds[b].a;
      if (!bond_dropped[b] || disk_gone[o]) continue;
      bond_dropped[b] = 0;
      mark_bond(b);
    }
    touched.push_back(q);
  }
  topology_dirty = true;
}

// a dropped disk carries no load: it follows the disk it hung from, so
// that bond is unstrained (n.q = t.q = 0, its rotation that of the
// neighbour); dropped in turn, so the neighbour has moved first
void StaticSystem::follow_dropped()
{
  for (auto it = drop_order.rbegin(); it != drop_order.rend(); ++it) {
    const int k = *it, b = parent_bond[k];
    if (!disk_gone[k] || b < 0) continue;
    const StaticBond &s = bonds[b];
    const int j = s.a == k ? s.b : s.a, me = s.a == k ? 0 : 3;
    const double th = u[3 * j + 2];
    u[3 * k] = u[3 * j] - th * (xy[2 * k + 1] - xy[2 * j + 1]);
    u[3 * k + 1] = u[3 * j + 1] + th * (xy[2 * k] - xy[2 * j]);
    u[3 * k + 2] = th;
    double rn = 0.0, rt = 0.0;
    for (int q = 0; q < 6; q++) {
      rn += s.n[q] * u[dof_of(s, q)];
      rt += s.t[q] * u[dof_of(s, q)];
    }
    const double nx = s.n[me], ny = s.n[me + 1], tx = s.t[me], ty = s.t[me + 1];
    const double det = nx * ty - ny * tx, nn = nx * nx + ny * ny;
    double dx = 0.0, dy = 0.0;
    if (s.kt > 0.0 && std::fabs(det) > 1e-12 * nn) {
      dx = (-rn * ty + rt * ny) / det;
      dy = (-rt * nx + rn * tx) / det;
    } else if (nn > 0.0) {
      dx = -rn * nx / nn;
      dy = -rn * ny / nn;
    }
    u[3 * k] += dx;
    u[3 * k + 1] += dy;
  }
}

// are disks a and b still joined by stiff bonds? Two searches, one from
// each, in turns: the cost is that of the smaller side
bool StaticSystem::connected(int a, int b)
{
  if (++stamp == 0) {
    std::fill(seen.begin(), seen.end(), 0);
    stamp = 1;
  }
  const int mark[2] = {2 * stamp, 2 * stamp + 1};
  std::vector<int> front[2] = {{a}, {b}};
  seen[a] = mark[0];
  seen[b] = mark[1];
  size_t next[2] = {0, 0};
  while (next[0] < front[0].size() && next[1] < front[1].size())
    for (int side = 0; side < 2; side++) {
      if (next[side] >= front[side].size()) return false;
      const int k = front[side][next[side]++];
      for (int q = adjacency_start[k]; q < adjacency_start[k + 1]; q++) {
        const int e = adjacency[q];
        if (snap_kn[e] <= 0.0 && snap_kt[e] <= 0.0) continue;
        const int o = bonds[e].a == k ? bonds[e].b : bonds[e].a;
        if (seen[o] == mark[1 - side]) return true;
        if (seen[o] != mark[side]) {
          seen[o] = mark[side];
          front[side].push_back(o);
        }
      }
    }
  return false;
}

// the rigid modes need a new look only when pieces may have split or joined
void StaticSystem::update_rigid_modes()
{
  bool split = rigid_full;
  for (int b : cuts)
    if (!split && !disk_gone[bonds[b].a] && !disk_gone[bonds[b].b])
      split = !connected(bonds[b].a, bonds[b].b);
  cuts.clear();
  rigid_full = false;
  if (split) fix_rigid_modes();
}

/* ----------------------------------------------------------------------
   every connected piece must be held against its three rigid motions
   (x, y, rotation about its centroid); a motion that no held unknown
   moves carries no load, and holding one disk against it (a gauge)
   moves the piece rigidly and changes no force. Gauges are chosen anew
   at every change of topology.
------------------------------------------------------------------------- */

void StaticSystem::fix_rigid_modes()
{
  for (int d = 0; d < 3 * ndisks; d++)
    if (status[d] == GAUGED) mark_dof(d, FREE);
  std::vector<int> piece(ndisks, -1), members, stack;
  for (int seed = 0; seed < ndisks; seed++) {
    if (disk_gone[seed] || piece[seed] >= 0) continue;
    members.clear();
    stack.assign(1, seed);
    piece[seed] = seed;
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      members.push_back(k);
      for (int q = adjacency_start[k]; q < adjacency_start[k + 1]; q++) {
        const int b = adjacency[q];
        if (kn_now(b) <= 0.0 && kt_now(b) <= 0.0) continue;
        const int other = bonds[b].a == k ? bonds[b].b : bonds[b].a;
        if (piece[other] < 0 && !disk_gone[other]) {
          piece[other] = seed;
          stack.push_back(other);
        }
      }
    }
    // the rigid modes (ux, uy, omega R) and what each held unknown sees of them
    double xc = 0.0, yc = 0.0, R = 0.0;
    for (int k : members) xc += xy[2 * k], yc += xy[2 * k + 1];
    xc /= members.size();
    yc /= members.size();
    for (int k : members) R = std::max(R, std::hypot(xy[2 * k] - xc, xy[2 * k + 1] - yc));
    if (!(R > 0.0)) R = 1.0;
    auto row = [&](int d) {
      const int k = d / 3, c = d % 3;
      const double dx = (xy[2 * k] - xc) / R, dy = (xy[2 * k + 1] - yc) / R;
      if (c == 0) return Eigen::Vector3d(1.0, 0.0, -dy);
      if (c == 1) return Eigen::Vector3d(0.0, 1.0, dx);
      return Eigen::Vector3d(0.0, 0.0, 1.0 / R);
    };
    // a rotation only moves the unknowns that exist: a piece of one disk
    // without its rotation has no rotation mode
    bool spins = false;
    for (int k : members) spins |= status[3 * k + 2] != DROPPED;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    if (members.size() == 1 && !spins) C(2, 2) = 1.0;
    for (int k : members)
      for (int c = 0; c < 3; c++)
        if (status[3 * k + c] == IMPOSED || status[3 * k + c] == MECHANISM)
          C += row(3 * k + c) * row(3 * k + c).transpose();
    for (int tries = 0; tries < 3; tries++) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
      if (eig.eigenvalues()[0] > RIGID_TOLERANCE) break;
      const Eigen::Vector3d mode = eig.eigenvectors().col(0);
      int best = -1;
      double most = 0.0;
      for (int k : members)
        for (int c = 0; c < 3; c++) {
          if (status[3 * k + c] != FREE) continue;
          const double seen = std::fabs(row(3 * k + c).dot(mode));
          if (seen > most * (1.0 + 1e-12)) {
            most = seen;
            best = 3 * k + c;
          }
        }
      if (best < 0) break;    // nothing left to hold: singular, reported by the solve
      mark_dof(best, GAUGED);
      C += row(best) * row(best).transpose();
    }
  }
}

/* ----------------------------------------------------------------------
   the base: the present stiffness factorised, the update emptied
------------------------------------------------------------------------- */

// assemble the present stiffness on the free unknowns and factorise it:
// -1, or where it broke down (StaticFactor::factorize); b0 the right-hand side
long StaticSystem::factorize_base(Eigen::VectorXd &b0)
{
  const int ndof = 3 * ndisks, nb = (int) bonds.size();
  base_status = status;
  base_kn.assign(nb, 0.0);
  base_kt.assign(nb, 0.0);
  row_of.assign(ndof, -1);
  dof_of_row.clear();
  for (int d = 0; d < ndof; d++)
    if (status[d] == FREE) {
      row_of[d] = (int) dof_of_row.size();
      dof_of_row.push_back(d);
    }
  const int nrows = (int) dof_of_row.size();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve((size_t) 21 * nb);
  b0 = Eigen::VectorXd::Zero(nrows);
  for (int b = 0; b < nb; b++) {
    const double kn = kn_now(b), kt = kt_now(b);
    base_kn[b] = kn;
    base_kt[b] = kt;
    if (kn <= 0.0 && kt <= 0.0) continue;
    const StaticBond &s = bonds[b];
    for (int p = 0; p < 6; p++) {
      const int rp = row_of[dof_of(s, p)];
      if (rp < 0) continue;
      for (int q = 0; q < 6; q++) {
        const double k = kn * s.n[p] * s.n[q] + kt * s.t[p] * s.t[q];
        if (k == 0.0) continue;
        const int dq = dof_of(s, q), rq = row_of[dq];
        if (rq >= 0) {
          if (rp >= rq) entries.emplace_back(rp, rq, k);
        } else if (status[dq] == IMPOSED) {
          b0[rp] -= k * imposed[dq];
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(nrows, nrows);
  A.setFromTriplets(entries.begin(), entries.end());
  base_diag = A.diagonal();
  entries.clear();
  entries.shrink_to_fit();
  count.factorizations++;
  const double t0 = now();
  const long bad = nrows > 0 ? factor.factorize(A) : -1;
  count.seconds_factor += now() - t0;
  return bad;
}

/* ----------------------------------------------------------------------
   the base: the present stiffness factorised, the update emptied. A
   mechanism that the pruning and the rigid modes did not remove (a rigid
   cluster hanging by one bond, a hinge) carries no load: once the growth
   has begun it is held at the unknown where the factorisation broke down
   and the matrix factorised again; at the start it is an error.
------------------------------------------------------------------------- */

void StaticSystem::refactorize()
{
  Eigen::VectorXd b0;
  for (int attempt = 0;; attempt++) {
    const long bad = factorize_base(b0);
    if (bad == -1) break;
    const int d = bad >= 0 ? dof_of_row[bad] : dof_of_mechanism();
    if (!hold_mechanisms || attempt >= MAX_MECHANISMS) {
      const char *what[3] = {"x displacement", "y displacement", "rotation"};
      singular(std::string(bad >= 0 ? "the stiffness is singular at the " :
                                      "the stiffness is singular to round-off, at the ") +
                   what[d % 3] + " of a disk",
               d / 3);
    }
    status[d] = MECHANISM;
    count.mechanisms++;
  }
  const int nrows = (int) dof_of_row.size();
  if (nrows > 0) {
    y0 = factor.solve(b0);
    count.factor_nonzeros = factor.factor_nonzeros();
  } else {
    y0.resize(0);
  }
  // the update: empty, with room for as many columns as the memory allows
  columns.clear();
  column_rows.clear();
  column_vals.clear();
  for (auto &c : bond_columns) c.clear();
  std::fill(dof_column.begin(), dof_column.end(), -1);
  capacity = std::max(1, std::min(options.max_columns,
                                  (int) (options.column_memory / (8.0 * std::max(nrows, 1)))));
  Z.resize(nrows, capacity);
  G.resize(capacity, capacity);
  for (int b : dirty_bonds) bond_dirty[b] = 0;
  for (int d : dirty_dofs) dof_dirty[d] = 0;
  dirty_bonds.clear();
  dirty_dofs.clear();
  count.columns = 0;
}

/* ----------------------------------------------------------------------
   the update's columns: for a bond, its row n or t with the change of its
   stiffness; for a dof held since the base, the unit vector with an
   infinite stiffness. A' = A + W S W^T on the base's free rows.
------------------------------------------------------------------------- */

void StaticSystem::column_entries(const Column &c, std::vector<int> &rows,
                                  std::vector<double> &vals, double &pull) const
{
  rows.clear();
  vals.clear();
  pull = 0.0;
  if (c.which == 2) {
    rows.push_back(row_of[c.dof]);
    vals.push_back(1.0);
    return;
  }
  const StaticBond &s = bonds[c.bond];
  const double *w = c.which == 0 ? s.n : s.t;
  for (int q = 0; q < 6; q++) {
    if (w[q] == 0.0) continue;
    const int d = dof_of(s, q);
    if (row_of[d] >= 0) {
      rows.push_back(row_of[d]);
      vals.push_back(w[q]);
    } else if (base_status[d] == IMPOSED) {
      pull += w[q] * imposed[d];
    }
  }
}

void StaticSystem::sync()
{
  if (topology_dirty) {
    const double t0 = now();
    prune();
    update_rigid_modes();
    topology_dirty = false;
    count.seconds_topology += now() - t0;
  }
  std::vector<Column> added;
  bool rebuild = false;
  for (int b : dirty_bonds) {
    bond_dirty[b] = 0;
    while (!bond_columns[b].empty()) remove_column(bond_columns[b].back());
    const double dkn = kn_now(b) - base_kn[b], dkt = kt_now(b) - base_kt[b];
    if (dkn != 0.0) added.push_back({b, 0, -1, dkn, 0.0});
    if (dkt != 0.0) added.push_back({b, 1, -1, dkt, 0.0});
  }
  dirty_bonds.clear();
  for (int d : dirty_dofs) {
    dof_dirty[d] = 0;
    if (base_status[d] != FREE) {
      rebuild |= status[d] == FREE;    // a row the base does not have
      continue;
    }
    const bool held = status[d] != FREE;
    if (!held && dof_column[d] >= 0) remove_column(dof_column[d]);
    if (held && dof_column[d] < 0) added.push_back({-1, 2, d, HELD, 0.0});
  }
  dirty_dofs.clear();
  if (rebuild || (int) (columns.size() + added.size()) > capacity) {
    refactorize();
    return;
  }
  add_columns(added);
}

void StaticSystem::add_columns(const std::vector<Column> &added)
{
  const int nrows = (int) dof_of_row.size();
  std::vector<int> rows;
  std::vector<double> vals;
  std::vector<Column> kept;
  std::vector<std::vector<int>> kept_rows;
  std::vector<std::vector<double>> kept_vals;
  for (Column c : added) {
    column_entries(c, rows, vals, c.pull);
    if (rows.empty()) continue;    // only held dofs: the free system does not see it
    // columns of order one (W S W^T unchanged), so the pivot test of the
    // update does not depend on the units: a bond's rows times sqrt|s|,
    // a held dof's unit vector times the base's diagonal there
    if (c.which == 2) {
      vals[0] = std::sqrt(base_diag[rows[0]]);
    } else {
      const double f = std::sqrt(std::fabs(c.s));
      for (double &v : vals) v *= f;
      c.pull *= f;
      c.s = c.s > 0.0 ? 1.0 : -1.0;
    }
    kept.push_back(c);
    kept_rows.push_back(rows);
    kept_vals.push_back(vals);
  }
  if (kept.empty()) return;
  const int k0 = (int) columns.size(), m = (int) kept.size();
  const double t0 = now();
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(nrows, m);
  for (int j = 0; j < m; j++)
    for (size_t e = 0; e < kept_rows[j].size(); e++) W(kept_rows[j][e], j) += kept_vals[j][e];
  Z.middleCols(k0, m) = factor.solve(W);
  count.column_solves += m;
  for (int j = 0; j < m; j++) {
    const int c = k0 + j;
    columns.push_back(kept[j]);
    column_rows.push_back(kept_rows[j]);
    column_vals.push_back(kept_vals[j]);
    if (kept[j].bond >= 0) bond_columns[kept[j].bond].push_back(c);
    else dof_column[kept[j].dof] = c;
  }
  const int k = (int) columns.size();
  for (int i = k0; i < k; i++)
    for (int j = 0; j < k; j++) {
      double g = 0.0;
      for (size_t e = 0; e < column_rows[i].size(); e++) g += column_vals[i][e] * Z(column_rows[i][e], j);
      G(i, j) = G(j, i) = g;
    }
  count.columns = k;
  count.seconds_columns += now() - t0;
}

// swap the last column into c's place
void StaticSystem::remove_column(int c)
{
  const int last = (int) columns.size() - 1;
  auto unlink = [&](int col, int to) {
    const Column &cc = columns[col];
    if (cc.bond >= 0) {
      auto &list = bond_columns[cc.bond];
      for (int &x : list)
        if (x == col) x = to;
      if (to < 0) list.erase(std::remove(list.begin(), list.end(), -1), list.end());
    } else {
      dof_column[cc.dof] = to;
    }
  };
  unlink(c, -1);
  if (c != last) {
    unlink(last, c);
    Z.col(c) = Z.col(last);
    G.row(c).head(last + 1) = G.row(last).head(last + 1);
    G.col(c).head(last + 1) = G.col(last).head(last + 1);
    G(c, c) = G(last, last);
    columns[c] = columns[last];
    column_rows[c] = std::move(column_rows[last]);
    column_vals[c] = std::move(column_vals[last]);
  }
  columns.pop_back();
  column_rows.pop_back();
  column_vals.pop_back();
  count.columns = (int) columns.size();
}

/* ----------------------------------------------------------------------
   x = A'^{-1} b' by the Woodbury identity, with b' = b0 - W g the base's
   right-hand side corrected for the columns' pull on held unknowns:
   x = y0 - Z h,  h = g + M^{-1} (W^T y0 - G g),  M = S^{-1} + G
------------------------------------------------------------------------- */

void StaticSystem::displacements()
{
  const double t0 = now();
  const int k = (int) columns.size();
  Eigen::VectorXd x = y0;
  if (k > 0) {
    Eigen::VectorXd r(k), g(k);
    for (int c = 0; c < k; c++) {
      double dot = 0.0;
      for (size_t e = 0; e < column_rows[c].size(); e++) dot += column_vals[c][e] * y0[column_rows[c][e]];
      r[c] = dot;
      g[c] = std::isinf(columns[c].s) ? 0.0 : columns[c].s * columns[c].pull;
    }
    Eigen::MatrixXd M = G.topLeftCorner(k, k);
    for (int c = 0; c < k; c++)
      if (!std::isinf(columns[c].s)) M(c, c) += 1.0 / columns[c].s;
    Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
    const Eigen::VectorXd d = ldlt.vectorD().cwiseAbs();
    if (ldlt.info() != Eigen::Success || !(d.minCoeff() > UPDATE_PIVOT * d.maxCoeff())) {
      // a mechanism the pruning missed, or round-off: start from a fresh base
      refactorize();
      displacements();
      return;
    }
    const Eigen::VectorXd h = g + ldlt.solve(r - G.topLeftCorner(k, k) * g);
    x.noalias() -= Z.leftCols(k) * h;
  }
  for (int dof = 0; dof < 3 * ndisks; dof++)
    u[dof] = status[dof] == IMPOSED ? imposed[dof] : (status[dof] == FREE ? x[row_of[dof]] : 0.0);
  follow_dropped();
  for (int b = 0; b < (int) bonds.size(); b++) {
    const StaticBond &s = bonds[b];
    double mn = 0.0, mt = 0.0;
    for (int q = 0; q < 6; q++) {
      const double v = u[dof_of(s, q)];
      mn += s.n[q] * v;
      mt += s.t[q] * v;
    }
    measure_n[b] = mn;
    measure_t[b] = mt;
  }
  count.solves++;
  count.seconds_solve += now() - t0;
}

// the compression-only contacts: closed while pressed, open in tension
bool StaticSystem::settle_contacts()
{
  double scale = 0.0;
  for (double v : u) scale = std::max(scale, std::fabs(v));
  const double tol = 1e-12 * scale;
  bool changed = false;
  for (int b = 0; b < (int) bonds.size(); b++) {
    if (bonds[b].kind != StaticBond::CONTACT || bond_dropped[b]) continue;
    const double m = measure_n[b];
    if ((!closed[b] && m < -tol) || (closed[b] && m > tol)) {
      closed[b] = !closed[b];
      if (closed[b])
        for (int k : {bonds[b].a, bonds[b].b})
          if (disk_gone[k]) revive(k);
      mark_bond(b);
      changed = true;
    }
  }
  return changed;
}

const std::vector<double> &StaticSystem::solve()
{
  for (int pass = 0; pass < 2; pass++) {
    int iteration = 0;
    for (; iteration < MAX_CONTACT_ITERATIONS; iteration++) {
      sync();
      displacements();
      if (!settle_contacts()) break;
      topology_dirty = true;
      count.contact_iterations++;
    }
    if (iteration == MAX_CONTACT_ITERATIONS)
      throw std::runtime_error("the contacts of broken bonds do not settle (" +
                               std::to_string(MAX_CONTACT_ITERATIONS) + " iterations)");
    if (pass > 0 || !release_loaded_holds()) break;
  }
  return u;
}

// a mechanism held earlier that a closing contact or a joined piece now
// loads is a mechanism no more: free it (the next factorisation holds it
// again if it still is one)
bool StaticSystem::release_loaded_holds()
{
  if (count.mechanisms == 0) return false;
  const std::vector<double> f = nodal_forces();
  double scale = 0.0;
  for (int d = 0; d < 3 * ndisks; d++)
    if (status[d] == IMPOSED) scale = std::max(scale, std::fabs(f[d]));
  bool released = false;
  for (int d = 0; d < 3 * ndisks; d++)
    if (status[d] == MECHANISM && std::fabs(f[d]) > LOADED_HOLD * scale) {
      mark_dof(d, FREE);
      released = true;
    }
  return released;
}

std::vector<double> StaticSystem::nodal_forces() const
{
  std::vector<double> f(3 * ndisks, 0.0);
  for (int b = 0; b < (int) bonds.size(); b++) {
    const double N = kn_now(b) * measure_n[b], T = kt_now(b) * measure_t[b];
    if (N == 0.0 && T == 0.0) continue;
    const StaticBond &s = bonds[b];
    for (int q = 0; q < 6; q++) f[dof_of(s, q)] += N * s.n[q] + T * s.t[q];
  }
  return f;
}

// the mode a near-singular factor amplifies most: its largest entry
int StaticSystem::dof_of_mechanism()
{
  const int nrows = (int) dof_of_row.size();
  Eigen::VectorXd r(nrows);
  for (int i = 0; i < nrows; i++) r[i] = std::sin(1.0 + 12.9898 * i);    // any fixed, rich vector
  const Eigen::VectorXd x = factor.solve(r);
  Eigen::Index top = 0;
  x.cwiseAbs().maxCoeff(&top);
  return nrows ? dof_of_row[top] : 0;
}

void StaticSystem::singular(const std::string &why, int disk)
{
  throw StaticSingular(why, disk);
}
