/* ----------------------------------------------------------------------
   BRITTLE-DEM: compute brittle/pieces (see compute_brittle_pieces.h)
------------------------------------------------------------------------- */

#include "compute_brittle_pieces.h"

#include "atom.h"
#include "brittle_state.h"
#include "comm.h"
#include "brittle_host.h"
#include "error.h"
#include "group.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
enum { GROUPS, LINE };
}

ComputeBrittlePieces::ComputeBrittlePieces(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), mode(GROUPS), g1bit(0), g2bit(0), line{0.0, 0.0, 0.0, 0.0},
    result{0.0, 0.0, 0.0}
{
  scalar_flag = vector_flag = 1;
  size_vector = 3;
  extscalar = extvector = 0;
  comm_forward = 1;
  if (narg == 6 && strcmp(arg[3], "groups") == 0) {
    mode = GROUPS;
    for (int k = 0; k < 2; k++) {
      const int igroup = group->find(arg[4 + k]);
      if (igroup < 0)
        BrittleHost::all(error, FLERR, "Compute brittle/pieces: group {} does not exist", arg[4 + k]);
      (k ? g2bit : g1bit) = group->bitmask[igroup];
    }
  } else if (narg == 8 && strcmp(arg[3], "line") == 0) {
    mode = LINE;
    for (int k = 0; k < 4; k++) {
      line[k] = utils::numeric(FLERR, arg[4 + k], false, lmp);
      if (!std::isfinite(line[k]))
        BrittleHost::all(error, FLERR, "Compute brittle/pieces: line coordinate {} is not finite", arg[4 + k]);
    }
    if (line[0] == line[2] && line[1] == line[3])
      BrittleHost::all(error, FLERR, "Compute brittle/pieces: the line's two points coincide");
  } else
    BrittleHost::all(error, FLERR, "Illegal compute brittle/pieces command: expected 'compute ID group "
                      "brittle/pieces groups G1 G2' or '... line x1 y1 x2 y2'");
  if (atom->molecular != BrittleHost::MOLECULAR)
    BrittleHost::all(error, FLERR, "Compute brittle/pieces requires an atom style with bonds");
  vector = result;
}

ComputeBrittlePieces::~ComputeBrittlePieces() = default;

double ComputeBrittlePieces::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = result[0];
  return scalar;
}

int ComputeBrittlePieces::side(int i) const
{
  if (mode == GROUPS) {
    const int m = atom->mask[i];
    return (m & g1bit) ? 1 : ((m & g2bit) ? -1 : 0);
  }
  const double *x = atom->x[i];
  const double c = (line[2] - line[0]) * (x[1] - line[1]) - (line[3] - line[1]) * (x[0] - line[0]);
  return c > 0.0 ? 1 : (c < 0.0 ? -1 : 0);
}

// the intact bonds between disks of the group, as local or ghost indices
void ComputeBrittlePieces::intact_bonds()
{
  BrittleState state;
  const bool have_state = state.bind(lmp);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  start.assign(nlocal + 1, 0);
  partners.clear();
  for (int i = 0; i < nlocal; i++) {
    start[i] = (int) partners.size();
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      const tagint p = atom->bond_atom[i][m];
      if (have_state) {
        const int s = state.find(i, p);
        if (s >= 0 && (state.flags(i, s) & BrittleState::BROKEN)) continue;
      }
      const int j = atom->map(p);
      if (j < 0 || !(mask[j] & groupbit)) continue;
      partners.push_back(j);
    }
  }
  start[nlocal] = (int) partners.size();
}

// the pieces within this rank: a union-find over the bonds between local atoms
void ComputeBrittlePieces::local_pieces()
{
  const int nlocal = atom->nlocal;
  root.resize(nlocal);
  for (int i = 0; i < nlocal; i++) root[i] = i;
  for (int i = 0; i < nlocal; i++)
    for (int k = start[i]; k < start[i + 1]; k++)
      if (partners[k] < nlocal) {
        const int a = find_root(i), b = find_root(partners[k]);
        if (a != b) root[std::max(a, b)] = std::min(a, b);
      }
  for (int i = 0; i < nlocal; i++) root[i] = find_root(i);
}

int ComputeBrittlePieces::find_root(int i)
{
  while (root[i] != i) {
    root[i] = root[root[i]];
    i = root[i];
  }
  return i;
}

// spread the labels over the intact bonds until no label changes on any
// rank: each local piece takes the minimum (piece labels) or the maximum
// (reach flags) of its own labels and of its ghost partners' labels
void ComputeBrittlePieces::flood(bool minimum)
{
  const int nlocal = atom->nlocal;
  auto better = [minimum](double a, double b) { return minimum ? a < b : a > b; };
  int changed_anywhere = 1;
  while (changed_anywhere) {
    comm->forward_comm_compute(this);
    int changed = 0;
    for (int i = 0; i < nlocal; i++) {
      double &best = label[root[i]];
      if (better(label[i], best)) {
        best = label[i];
        changed = 1;
      }
      for (int k = start[i]; k < start[i + 1]; k++)
        if (partners[k] >= nlocal && better(label[partners[k]], best)) {
          best = label[partners[k]];
          changed = 1;
        }
    }
    for (int i = 0; i < nlocal; i++) label[i] = label[root[i]];
    MPI_Allreduce(&changed, &changed_anywhere, 1, MPI_INT, MPI_MAX, world);
  }
}

void ComputeBrittlePieces::compute_vector()
{
  invoked_vector = update->ntimestep;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const int *mask = atom->mask;
  intact_bonds();
  local_pieces();
  label.assign(nall, 0.0);

  // pieces: every disk takes the smallest ID of its piece
  for (int i = 0; i < nlocal; i++) label[i] = (mask[i] & groupbit) ? (double) atom->tag[i] : INFINITY;
  flood(true);
  double mine[2] = {0.0, 0.0}, all[2];
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && label[i] == (double) atom->tag[i]) {
      mine[0] += 1.0;
      if (start[i + 1] > start[i]) mine[1] += 1.0;
    }
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);

  // separation: the disks of one side reach those of the other?
  int have[2] = {0, 0}, have_all[2];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) {
      label[i] = 0.0;
      continue;
    }
    const int s = side(i);
    label[i] = s > 0 ? 1.0 : 0.0;
    if (s > 0) have[0] = 1;
    if (s < 0) have[1] = 1;
  }
  MPI_Allreduce(have, have_all, 2, MPI_INT, MPI_MAX, world);
  flood(false);
  int reached = 0, reached_all = 0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && side(i) < 0 && label[i] > 0.0) reached = 1;
  MPI_Allreduce(&reached, &reached_all, 1, MPI_INT, MPI_MAX, world);

  result[0] = (have_all[0] && have_all[1] && !reached_all) ? 1.0 : 0.0;
  result[1] = all[0];
  result[2] = all[1];
}

int ComputeBrittlePieces::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                            int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = label[list[k]];
  return n;
}

void ComputeBrittlePieces::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) label[first + k] = buf[k];
}
