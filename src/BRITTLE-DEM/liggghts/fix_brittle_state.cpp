/* ----------------------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: the lattice state's fix (see
   fix_brittle_state.h) and the host layer's access to its array
   (BrittleHost::find_int_array, int_array in ../brittle_host.h)
------------------------------------------------------------------------- */

#include "fix_brittle_state.h"

#include "brittle_state.h"

#include "atom.h"
#include "brittle_host.h"
#include "error.h"
#include "memory.h"
#include "modify.h"

#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

void FixBrittleState::add(LAMMPS *lmp, const std::string &command)
{
  // LAMMPS's "ID group property/atom i2_NAME N ghost no", with this fix's style
  std::string line = command;
  const std::string stock = " property/atom ";
  const size_t at = line.find(stock);
  if (at == std::string::npos)
    BrittleHost::all(lmp->error, FLERR, "Brittle state: unexpected fix command '{}'", command);
  line.replace(at, stock.size(), " BRITTLE/STATE ");
  BrittleHost::add_fix(lmp->modify, line);
}

std::string FixBrittleState::read_command()
{
  return "(none: in LIGGGHTS no data file carries the lattice state)";
}

FixBrittleState *FixBrittleState::of(LAMMPS *lmp)
{
  const int ifix = lmp->modify->find_fix(BrittleState::FIX_ID);
  return ifix >= 0 ? dynamic_cast<FixBrittleState *>(lmp->modify->fix[ifix]) : nullptr;
}

FixBrittleState::FixBrittleState(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rows(nullptr), ncols(0)
{
  // ID group BRITTLE/STATE i2_NAME N [ghost no]
  if (narg < 5 || std::strncmp(arg[3], "i2_", 3) != 0)
    BrittleHost::all(error, FLERR, "Illegal fix BRITTLE/STATE command");
  name = arg[3] + 3;
  ncols = utils::inumeric(FLERR, arg[4], false, lmp);
  if (ncols < 1) BrittleHost::all(error, FLERR, "Fix BRITTLE/STATE: columns {} < 1", ncols);
  grow_arrays(atom->nmax);
  atom->add_callback(BrittleHost::GROW);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixBrittleState::~FixBrittleState()
{
  atom->delete_callback(id, BrittleHost::GROW);
  memory->destroy(rows);
}

int FixBrittleState::setmask()
{
  return 0;
}

void FixBrittleState::grow_arrays(int nmax)
{
  memory->grow(rows, nmax, ncols, "brittle/state:rows");
}

void FixBrittleState::copy_arrays(int i, int j, int)
{
  std::memcpy(rows[j], rows[i], sizeof(int) * ncols);
}

void FixBrittleState::set_arrays(int i)
{
  std::memset(rows[i], 0, sizeof(int) * ncols);
}

int FixBrittleState::pack_exchange(int i, double *buf)
{
  for (int c = 0; c < ncols; c++) buf[c] = (double) rows[i][c];    // exact: |int| < 2^53
  return ncols;
}

int FixBrittleState::unpack_exchange(int nlocal, double *buf)
{
  for (int c = 0; c < ncols; c++) rows[nlocal][c] = (int) buf[c];
  return ncols;
}

double FixBrittleState::memory_usage()
{
  return (double) atom->nmax * ncols * sizeof(int);
}

/* ---------------------------------------------------------------------- */

int BrittleHost::find_int_array(LAMMPS *lmp, const char *name, int &flag, int &cols)
{
  for (int k = 0; k < lmp->modify->nfix; k++) {
    auto *fix = dynamic_cast<FixBrittleState *>(lmp->modify->fix[k]);
    if (fix && fix->array_name() == name) {
      flag = 0;
      cols = fix->columns();
      return k;
    }
  }
  return -1;
}

int **BrittleHost::int_array(LAMMPS *lmp, int index)
{
  return static_cast<FixBrittleState *>(lmp->modify->fix[index])->rows;
}
