/* ----------------------------------------------------------------------
   BRITTLE-DEM: storage of the per-atom lattice state (see brittle_state.h)
------------------------------------------------------------------------- */

#include "brittle_state.h"

#include "atom.h"
#include "brittle_host.h"
#include "error.h"
#include "fix_brittle_state.h"
#include "fmt/format.h"
#include "lammps.h"
#include "modify.h"

#include <vector>

using namespace LAMMPS_NS;

int BrittleState::slots_of(LAMMPS *lmp)
{
  int flag = 0, cols = 0;
  const int idx = BrittleHost::find_int_array(lmp, ARRAY_NAME, flag, cols);
  if (idx < 0) return 0;
  if (flag != 0 || cols < columns(1) || (cols - 2) % 6 != 0)
    BrittleHost::all(lmp->error, FLERR, "Per-atom array {} exists but is not BRITTLE-DEM's state", ARRAY_NAME);
  return (cols - 2) / 6;
}

int BrittleState::ensure(LAMMPS *lmp, int nslots)
{
  const int have = slots_of(lmp);
  if (have >= nslots) return have;

  const std::string cmd = fmt::format("{} all property/atom i2_{} {} ghost no", FIX_ID,
                                      ARRAY_NAME, columns(nslots));
  if (have == 0) {
    FixBrittleState::add(lmp, cmd);
    return nslots;
  }

  // grow: keep the rows of owned atoms, re-create the array wider
  Atom *atom = lmp->atom;
  const int nlocal = atom->nlocal;
  const int oldcols = columns(have);
  std::vector<int> keep((size_t) nlocal * oldcols);
  BrittleState old;
  old.bind(lmp);
  for (int i = 0; i < nlocal; i++)
    for (int c = 0; c < oldcols; c++) keep[(size_t) i * oldcols + c] = old.rows[i][c];

  lmp->modify->delete_fix(FIX_ID);
  FixBrittleState::add(lmp, cmd);
  BrittleState now;
  now.bind(lmp);
  for (int i = 0; i < nlocal; i++) {
    for (int c = 0; c < columns(nslots); c++) now.rows[i][c] = 0;
    for (int c = 0; c < oldcols; c++) now.rows[i][c] = keep[(size_t) i * oldcols + c];
  }
  return nslots;
}

bool BrittleState::bind(LAMMPS *lmp)
{
  int flag = 0, cols = 0;
  const int idx = BrittleHost::find_int_array(lmp, ARRAY_NAME, flag, cols);
  if (idx < 0 || flag != 0) {
    rows = nullptr;
    nslots = 0;
    return false;
  }
  rows = BrittleHost::int_array(lmp, idx);
  nslots = (cols - 2) / 6;
  return true;
}
