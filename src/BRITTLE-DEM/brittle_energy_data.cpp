/* ----------------------------------------------------------------------
   BRITTLE-DEM: the energy accounts in data files (see brittle_energy_data.h)
------------------------------------------------------------------------- */

#include "brittle_energy_data.h"

#include "brittle_data_line.h"

#include "bond_brittle.h"
#include "error.h"
#include "fix_brittle_boundary.h"
#include "fix_brittle_break.h"
#include "fmt/format.h"
#include "lammps.h"
#include "modify.h"
#include "utils.h"

using namespace LAMMPS_NS;
using BrittleDEM::id_and_numbers;
using BrittleDEM::numbers_after;
using BrittleDEM::starts_with;

void BrittleEnergyData::capture(LAMMPS *lmp)
{
  reset();
  if (BondBrittle *b = BondBrittle::of(lmp)) {
    has_bond = true;
    bond = b->dissipation_account();
  }
  Modify *modify = lmp->modify;
  for (int f = 0; f < modify->nfix; f++) {
    if (auto *b = dynamic_cast<FixBrittleBreak *>(modify->fix[f])) released[b->id] = b->released_account();
    if (auto *w = dynamic_cast<FixBrittleBoundary *>(modify->fix[f])) boundary[w->id] = w->account();
  }
}

bigint BrittleEnergyData::extra_lines() const
{
  return (has_bond ? 1 : 0) + (bigint) released.size() + (bigint) boundary.size();
}

void BrittleEnergyData::write_global(FILE *fp) const
{
  if (has_bond) fmt::print(fp, "dissipated {:.17g} {:.17g} {}\n", bond[0], bond[1], (bigint) bond[2]);
  for (const auto &r : released) fmt::print(fp, "released {} {:.17g}\n", r.first, r.second);
  for (const auto &w : boundary)
    fmt::print(fp, "boundary {} {:.17g} {:.17g} {:.17g} {:.17g}\n", w.first, w.second[0], w.second[1],
               w.second[2], w.second[3]);
}

void BrittleEnergyData::reset()
{
  has_bond = false;
  bond = {0.0, 0.0, -1.0};
  released.clear();
  boundary.clear();
  lines_read = 0;
}

bool BrittleEnergyData::read_global(const char *line, Error *error, const char *section)
{
  std::string id;
  double v[4];
  if (starts_with(line, "dissipated")) {
    if (!numbers_after(line, v, 3) || v[2] != (double) (bigint) v[2])
      error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not 'dissipated D P STEP'",
                 utils::trim(line), section);
    has_bond = true;
    bond = {v[0], v[1], v[2]};
  } else if (starts_with(line, "released")) {
    if (!id_and_numbers(line, id, v, 1))
      error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not 'released FIX-ID R'",
                 utils::trim(line), section);
    released[id] = v[0];
  } else if (starts_with(line, "boundary")) {
    if (!id_and_numbers(line, id, v, 4))
      error->all(FLERR, "Bond brittle: line '{}' of the data file's {} section is not 'boundary FIX-ID W P RX RY'",
                 utils::trim(line), section);
    boundary[id] = {v[0], v[1], v[2], v[3]};
  } else {
    return false;
  }
  lines_read++;
  return true;
}

void BrittleEnergyData::hand_over_bond(LAMMPS *lmp)
{
  if (!has_bond) return;
  if (BondBrittle *b = BondBrittle::of(lmp)) b->restore_dissipation(bond);
  has_bond = false;
}

bool BrittleEnergyData::take_released(const std::string &id, double &value)
{
  const auto it = released.find(id);
  if (it == released.end()) return false;
  value = it->second;
  released.erase(it);
  return true;
}

bool BrittleEnergyData::take_boundary(const std::string &id, std::array<double, 4> &account)
{
  const auto it = boundary.find(id);
  if (it == boundary.end()) return false;
  account = it->second;
  boundary.erase(it);
  return true;
}
