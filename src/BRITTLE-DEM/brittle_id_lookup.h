/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: ask every rank about atom IDs that may be owned anywhere
   (the partner of a bond dropped from the topology is not a ghost).
------------------------------------------------------------------------- */

#ifndef LMP_BRITTLE_ID_LOOKUP_H
#define LMP_BRITTLE_ID_LOOKUP_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

// For each ID in `asked` (this rank's questions; every rank calls): the
// value[i] of the owned atom i, on whichever rank, whose key[i] equals it;
// 0 where no atom has that key. key and value have nlocal entries.
std::vector<tagint> lookup_owned_atoms(class LAMMPS *lmp, const std::vector<tagint> &asked,
                                       const tagint *key, const tagint *value);

}    // namespace LAMMPS_NS

#endif
