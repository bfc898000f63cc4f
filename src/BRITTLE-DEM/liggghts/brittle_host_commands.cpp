/* ----------------------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: LAMMPS 2021 input commands that
   LIGGGHTS lacks (see brittle_host_commands.h)
------------------------------------------------------------------------- */

#include "brittle_host_commands.h"

#include "atom.h"
#include "atom_vec.h"
#include "brittle_host.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neighbor.h"
#include "special.h"

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   create_bonds many G1 G2 BTYPE RMIN RMAX: a bond of type BTYPE between
   every atom of G1 and every atom of G2 at a distance in [RMIN, RMAX], as
   LAMMPS 2021's create_bonds many (each bond once; with newton_bond off
   both atoms store it). The pairs are found among the owned and ghost
   atoms, so the ghost cutoff must exceed RMAX.
------------------------------------------------------------------------- */

void BrittleHostCreateBonds::command(int narg, char **arg)
{
  if (narg < 6 || std::strcmp(arg[0], "many") != 0)
    BrittleHost::all(error, FLERR, "Illegal create_bonds command: this host's create_bonds "
                                   "(BRITTLE-DEM) knows 'create_bonds many G1 G2 BTYPE RMIN RMAX'");
  if (!domain->box_exist) BrittleHost::all(error, FLERR, "Create_bonds command before simulation box is defined");
  if (atom->molecular != BrittleHost::MOLECULAR) BrittleHost::all(error, FLERR, "Cannot use create_bonds with non-molecular system");
  const int g1 = group->find(arg[1]), g2 = group->find(arg[2]);
  if (g1 < 0 || g2 < 0) BrittleHost::all(error, FLERR, "Cannot find create_bonds group ID");
  const int b1 = group->bitmask[g1], b2 = group->bitmask[g2];
  const int btype = utils::inumeric(FLERR, arg[3], false, lmp);
  const double rmin = utils::numeric(FLERR, arg[4], false, lmp);
  const double rmax = utils::numeric(FLERR, arg[5], false, lmp);
  if (btype <= 0 || btype > atom->nbondtypes) BrittleHost::all(error, FLERR, "Invalid bond type in create_bonds command");
  if (rmin > rmax) BrittleHost::all(error, FLERR, "Illegal create_bonds command");

  // the ghosts, as a run's setup makes them
  lmp->init();
  domain->pbc();
  domain->reset_box();
  comm->setup();
  if (neighbor->style) neighbor->setup_bins();
  comm->exchange();
  comm->borders();
  const double cutghost = std::max(comm->cutghost[0], comm->cutghost[1]);
  if (rmax > cutghost)
    BrittleHost::all(error, FLERR, "Create_bonds max distance {} > ghost cutoff {}: set a larger "
                                   "comm_modify cutoff", rmax, cutghost);

  // bins of rmax over all atoms, owned and ghost
  double **x = atom->x;
  int *mask = atom->mask;
  int *tag = atom->tag;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  std::map<std::pair<long, long>, std::vector<int>> bins;
  auto bin_of = [&](int i) {
    return std::make_pair((long) std::floor(x[i][0] / rmax), (long) std::floor(x[i][1] / rmax));
  };
  for (int j = 0; j < nall; j++)
    if (mask[j] & (b1 | b2)) bins[bin_of(j)].push_back(j);

  const int newton_bond = force->newton_bond;
  bigint added = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & (b1 | b2))) continue;
    const auto b = bin_of(i);
    for (long dx = -1; dx <= 1; dx++)
      for (long dy = -1; dy <= 1; dy++) {
        const auto it = bins.find(std::make_pair(b.first + dx, b.second + dy));
        if (it == bins.end()) continue;
        for (const int j : it->second) {
          if (tag[j] == tag[i]) continue;
          // (i in G1 and j in G2) or (i in G2 and j in G1)
          if (!((mask[i] & b1) && (mask[j] & b2)) && !((mask[i] & b2) && (mask[j] & b1))) continue;
          const double ddx = x[i][0] - x[j][0], ddy = x[i][1] - x[j][1], ddz = x[i][2] - x[j][2];
          const double r = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
          if (r < rmin || r > rmax) continue;
          if (newton_bond && tag[i] > tag[j]) continue;    // stored once, by the lower ID
          if (atom->num_bond[i] == atom->bond_per_atom)
            BrittleHost::one(error, FLERR, "New bond exceeded bonds per atom in create_bonds");
          const int m = atom->num_bond[i]++;
          atom->bond_type[i][m] = btype;
          atom->bond_atom[i][m] = tag[j];
          if (newton_bond || tag[i] < tag[j]) added++;
        }
      }
  }
  bigint all = 0;
  MPI_Allreduce(&added, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->nbonds += all;
  if (comm->me == 0) utils::logmesg(lmp, "Added {} bonds, new total = {}\n", all, atom->nbonds);

  // the special lists for the new bonds
  Special special(lmp);
  special.build();
}

/* ----------------------------------------------------------------------
   comm_modify [vel yes|no] [cutoff C]: LIGGGHTS's communicate single ...
------------------------------------------------------------------------- */

void BrittleHostCommModify::command(int narg, char **arg)
{
  std::vector<char *> argv;
  char single[] = "single";
  argv.push_back(single);
  for (int i = 0; i < narg; i++) argv.push_back(arg[i]);
  comm->set((int) argv.size(), argv.data());
}

/* ----------------------------------------------------------------------
   brittle/host/create_box N REGION [bond/types N] [extra/bond/per/atom N]
------------------------------------------------------------------------- */

void BrittleHostCreateBox::command(int narg, char **arg)
{
  if (narg < 2) BrittleHost::all(error, FLERR, "Illegal brittle/host/create_box command");
  int nbondtypes = 0, extra = 0;
  for (int iarg = 2; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) BrittleHost::all(error, FLERR, "Illegal brittle/host/create_box command");
    if (std::strcmp(arg[iarg], "bond/types") == 0)
      nbondtypes = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    else if (std::strcmp(arg[iarg], "extra/bond/per/atom") == 0)
      extra = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    else
      BrittleHost::all(error, FLERR, "brittle/host/create_box: unknown keyword {}", arg[iarg]);
  }
  BrittleHost::command(input, fmt::format("create_box {} {}", arg[0], arg[1]));
  if (nbondtypes > 0 || extra > 0) {
    if (atom->molecular != BrittleHost::MOLECULAR)
      BrittleHost::all(error, FLERR, "brittle/host/create_box: bond keywords with an atom style without bonds");
    atom->nbondtypes = nbondtypes;
    atom->extra_bond_per_atom = extra;
    atom->bond_per_atom = extra;
    atom->avec->grow(atom->nmax > 0 ? atom->nmax : 0);
  }
}

/* ----------------------------------------------------------------------
   brittle/host/pair_zero CUTOFF: LAMMPS's pair_style zero CUTOFF makes the
   ghost cutoff CUTOFF + skin and the atom sort bins half of that; here
   there is no pair style, and both are set to those
------------------------------------------------------------------------- */

void BrittleHostPairZero::command(int narg, char **arg)
{
  if (narg < 1) BrittleHost::all(error, FLERR, "Illegal brittle/host/pair_zero command");
  const double cut = utils::numeric(FLERR, arg[0], false, lmp);
  comm->cutghostuser = std::max(comm->cutghostuser, cut + neighbor->skin);
  // the sort bins: LAMMPS takes half the neighbor cutoff (CUTOFF + skin);
  // LIGGGHTS, with no pair style, would take 0 and stop
  // (Atom's bin size is private: atom_modify sets it, at the same frequency)
  if (atom->sortfreq > 0)
    BrittleHost::command(input, fmt::format("atom_modify sort {} {:.17g}", atom->sortfreq,
                                            0.5 * (cut + neighbor->skin)));
}

/* ----------------------------------------------------------------------
   brittle/host/thermo_style STYLE keywords: LIGGGHTS's thermo has no
   ebond, pxx, pyy, pzz, pxy, pxz, pyz; they become computes pe bond and
   pressure (of a compute temp), made once
------------------------------------------------------------------------- */

void BrittleHostThermoStyle::command(int narg, char **arg)
{
  static const char *const PRESSURE[] = {"pxx", "pyy", "pzz", "pxy", "pxz", "pyz"};
  // (the commands below reuse the storage of arg)
  const std::vector<std::string> words(arg, arg + narg);
  std::string line = "thermo_style";
  for (std::string word : words) {
    if (word == "ebond") {
      if (modify->find_compute((char *) "brittle_host_ebond") < 0)
        BrittleHost::command(input, "compute brittle_host_ebond all pe bond");
      word = "c_brittle_host_ebond";
    }
    for (int k = 0; k < 6; k++)
      if (word == PRESSURE[k]) {
        if (modify->find_compute((char *) "brittle_host_press") < 0) {
          BrittleHost::command(input, "compute brittle_host_temp all temp");
          BrittleHost::command(input, "compute brittle_host_press all pressure brittle_host_temp");
        }
        word = fmt::format("c_brittle_host_press[{}]", k + 1);
      }
    line += " " + word;
  }
  BrittleHost::command(input, line);
}
