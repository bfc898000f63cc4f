/* ----------------------------------------------------------------------
   BRITTLE-DEM: atom IDs looked up on every rank (see brittle_id_lookup.h)
------------------------------------------------------------------------- */

#include "brittle_id_lookup.h"

#include "atom.h"
#include "comm.h"
#include "lammps.h"

#include <algorithm>
#include <mpi.h>

using namespace LAMMPS_NS;

std::vector<tagint> LAMMPS_NS::lookup_owned_atoms(LAMMPS *lmp, const std::vector<tagint> &asked,
                                                  const tagint *key, const tagint *value)
{
  MPI_Comm world = lmp->world;
  const int nprocs = lmp->comm->nprocs;
  int nmine = (int) asked.size(), nall = 0;
  std::vector<int> counts(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 0; p < nprocs; p++) {
    offsets[p] = nall;
    nall += counts[p];
  }
  std::vector<tagint> answers(asked.size(), 0);
  if (nall == 0) return answers;
  std::vector<tagint> wanted(nall);
  MPI_Allgatherv(asked.data(), nmine, MPI_LMP_TAGINT, wanted.data(), counts.data(),
                 offsets.data(), MPI_LMP_TAGINT, world);
  std::sort(wanted.begin(), wanted.end());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  std::vector<tagint> found(wanted.size(), 0), all(wanted.size(), 0);
  for (int i = 0; i < lmp->atom->nlocal; i++) {
    const auto it = std::lower_bound(wanted.begin(), wanted.end(), key[i]);
    if (it != wanted.end() && *it == key[i]) found[it - wanted.begin()] = value[i];
  }
  MPI_Allreduce(found.data(), all.data(), (int) found.size(), MPI_LMP_TAGINT, MPI_MAX, world);
  for (size_t q = 0; q < asked.size(); q++)
    answers[q] = all[std::lower_bound(wanted.begin(), wanted.end(), asked[q]) - wanted.begin()];
  return answers;
}
