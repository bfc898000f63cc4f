/* ----------------------------------------------------------------------
   lmp_brittle: Debian's LAMMPS plus the BRITTLE-DEM styles. It takes
   every command-line option of lmp (the LAMMPS constructor parses them)
   and runs under mpirun like lmp.
------------------------------------------------------------------------- */

#include "bond_brittle.h"
#include "brittle_register.h"
#include "force.h"
#include "input.h"
#include "lammps.h"

#include <cstring>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {
// -restart2data / -r2data rfile [remap] dfile [write_data keywords]
struct RestartToData {
  bool asked = false;
  std::string read, write;
};

// take the conversion out of argv: LAMMPS would run it inside its
// constructor, before bond brittle can bring back its per-atom state
RestartToData take_restart2data(std::vector<char *> &args)
{
  RestartToData r;
  for (size_t k = 1; k < args.size(); k++) {
    if (strcmp(args[k], "-r2data") != 0 && strcmp(args[k], "-restart2data") != 0) continue;
    size_t end = k + 1;
    if (end >= args.size()) break;    // let LAMMPS report the bad option
    r.read = std::string("read_restart ") + args[end++];
    if (end < args.size() && strcmp(args[end], "remap") == 0) r.read += std::string(" ") + args[end++];
    r.write = "write_data";
    while (end < args.size() && args[end][0] != '-') r.write += std::string(" ") + args[end++];
    if (r.write == "write_data") break;
    r.write += " noinit";
    r.asked = true;
    args.erase(args.begin() + k, args.begin() + end);
    break;
  }
  return r;
}
}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  std::vector<char *> args(argv, argv + argc);
  const RestartToData convert = take_restart2data(args);

  auto *lammps = new LAMMPS((int) args.size(), args.data(), MPI_COMM_WORLD);
  // registered by post_create_hook.cpp; this also keeps the library linked
  if (!brittle_dem_registered(lammps)) brittle_dem_register(lammps);

  if (convert.asked) {
    lammps->input->one(convert.read);
    if (auto *bond = BondBrittle::of(lammps)) bond->restore_for_writing();
    lammps->input->one(convert.write);
  } else {
    lammps->input->file();
  }
  delete lammps;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
