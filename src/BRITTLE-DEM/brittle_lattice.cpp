/* ----------------------------------------------------------------------
   BRITTLE-DEM: brittle/lattice (see brittle_lattice.h)
------------------------------------------------------------------------- */

#include "brittle_lattice.h"

#include "atom.h"
#include "atom_vec.h"
#include "bond_brittle.h"
#include "brittle_hex_lattice.h"
#include "comm.h"
#include "domain.h"
#include "brittle_host.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "math_const.h"
#include "group.h"
#include "lattice.h"
#include "region.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using BrittleDEM::HexLattice;

namespace {
double finite_arg(const char *keyword, const char *text, LAMMPS *lmp)
{
  const double v = utils::numeric(FLERR, text, false, lmp);
  if (!std::isfinite(v))
    BrittleHost::all(lmp->error, FLERR, "Brittle/lattice: {} = {} is not finite", keyword, text);
  return v;
}

// the lattice command's words for the disk lattice L at angle phi (LAMMPS's
// lattice: in lj units the scale is a reduced density, else the spacing).
// phi = 0 and pi/6 take the rectangular cells that the decks used, hex and
// a custom one (the same positions to the last bit), shifted by origin, in
// units of the cell; any other angle the primitive cell e1, e2 with its one
// basis disk at the fractional position of L's disk (0, 0).
std::vector<std::string> lattice_words(const HexLattice &L, double phi, double d, bool lj)
{
  const double s3 = std::sqrt(3.0);
  auto num = [](double v) { return fmt::format("{:.17g}", v); };
  auto frac = [](double v) {
    double f = v - std::floor(v);
    return f >= 1.0 ? 0.0 : f;
  };
  std::vector<std::string> w;
  const bool zero = std::fabs(phi) < 1.0e-12;
  const bool sixth = std::fabs(phi - MathConst::MY_PI / 6.0) < 1.0e-12;
  if (zero || sixth) {
    // rectangular cells of 2 disks: d x sqrt3 d (phi 0), sqrt3 d x d (pi/6)
    const double cx = zero ? 1.0 : s3, cy = zero ? s3 : 1.0;
    const double scale = lj ? 2.0 / (cx * cy) / (d * d) : d;
    if (zero) w = {"hex", num(scale)};
    else
      w = {"custom", num(scale), "a1", num(s3), "0", "0", "a2", "0", "1", "0", "a3", "0", "0", "1",
           "basis", "0", "0", "0", "basis", "0.5", "0.5", "0"};
    w.insert(w.end(), {"origin", num(frac(L.ox / (cx * d))), num(frac(L.oy / (cy * d))), "0"});
    return w;
  }
  double u, v;
  HexLattice at_zero = L;
  at_zero.ox = at_zero.oy = 0.0;
  at_zero.coordinates(L.ox, L.oy, u, v);
  // LAMMPS's cell volume, a1 . (a2 x a3) with a3 = z
  const double volume = L.e1x * L.e2y + L.e1y * (-L.e2x);
  const double scale = lj ? 1.0 / volume / (d * d) : d;
  return {"custom", num(scale), "a1", num(L.e1x), num(L.e1y), "0", "a2", num(L.e2x), num(L.e2y), "0",
          "a3", "0", "0", "1", "basis", num(frac(u)), num(frac(v)), "0"};
}
}    // namespace

// the box, atom style and styles the lattice needs, each refusal naming the fix
void BrittleLattice::check_setup()
{
  if (!domain->box_exist)
    BrittleHost::all(error, FLERR, "Brittle/lattice: no simulation box yet: create it first "
                      "(create_box N REGION bond/types 1 extra/bond/per/atom 6)");
  if (domain->dimension != 2)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the lattice is 2D: it requires 'dimension 2'");
  if (domain->triclinic)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the box must be orthogonal, not triclinic");
  if (domain->xperiodic || domain->yperiodic)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the box is periodic in x or y; a lattice at any angle "
                      "does not fit a periodic box: use boundary s s p (or f f p)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the atom style has no disk diameter, mass, spin or "
                      "torque: use atom_style hybrid sphere bond");
  if (atom->molecular != BrittleHost::MOLECULAR || !atom->avec->bonds_allow)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the atom style has no bonds: use atom_style hybrid "
                      "sphere bond");
  if (force->newton_bond)
    BrittleHost::all(error, FLERR, "Brittle/lattice: bond style brittle requires newton_bond off: use "
                      "'newton on off' before the box is created");
  if (!BondBrittle::of(lmp))
    BrittleHost::all(error, FLERR, "Brittle/lattice requires bond_style brittle: define it before "
                      "brittle/lattice");
  if (atom->bond_per_atom < 6)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the box holds {} bonds per atom, a disk has 6: create "
                      "the box with 'extra/bond/per/atom 6'", atom->bond_per_atom);
}

Region *BrittleLattice::region_arg(const char *keyword, const char *name)
{
  const int iregion = domain->find_region(name);
  if (iregion < 0) BrittleHost::all(error, FLERR, "Brittle/lattice: {} region {} does not exist", keyword, name);
  Region *r = domain->regions[iregion];
  r->prematch();
  return r;
}

void BrittleLattice::command(int narg, char **arg)
{
  if (narg < 1)
    BrittleHost::all(error, FLERR, "Illegal brittle/lattice command: expected 'brittle/lattice REGION d D "
                      "material E NU RHO [keyword value ...]'");
  check_setup();
  region_arg("the", arg[0]);    // exists (create_atoms uses it)
  const std::string region_id = arg[0];    // input->one() below reuses arg's storage
  Region *exclude = nullptr;
  double d = 0.0, E = 0.0, nu = 0.0, rho = 0.0, phi = 0.0, px = 0.0, py = 0.0, h = 0.0,
         damp = 0.0;
  bool centroid = false, have_d = false, have_material = false, placed = false;
  int type = 1, btype = 1;
  int iarg = 1;
  auto need = [&](int n) {
    if (iarg + n >= narg)
      BrittleHost::all(error, FLERR, "Brittle/lattice: keyword {} needs {} value(s)", arg[iarg], n);
  };
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "d") == 0) {
      need(1);
      d = finite_arg("d", arg[iarg + 1], lmp);
      if (!(d > 0.0)) BrittleHost::all(error, FLERR, "Brittle/lattice: d = {} must be > 0", arg[iarg + 1]);
      have_d = true;
      iarg += 2;
    } else if (strcmp(key, "material") == 0) {
      need(3);
      E = finite_arg("E", arg[iarg + 1], lmp);
      nu = finite_arg("nu", arg[iarg + 2], lmp);
      rho = finite_arg("density", arg[iarg + 3], lmp);
      if (!(rho > 0.0))
        BrittleHost::all(error, FLERR, "Brittle/lattice: density = {} must be > 0", arg[iarg + 3]);
      have_material = true;
      iarg += 4;
    } else if (strcmp(key, "phi") == 0) {
      need(1);
      phi = finite_arg("phi", arg[iarg + 1], lmp);
      iarg += 2;
    } else if (strcmp(key, "disk") == 0 || strcmp(key, "centroid") == 0) {
      need(2);
      if (placed)
        BrittleHost::all(error, FLERR, "Brittle/lattice: give one of disk X Y or centroid X Y, not both");
      centroid = key[0] == 'c';
      px = finite_arg(key, arg[iarg + 1], lmp);
      py = finite_arg(key, arg[iarg + 2], lmp);
      placed = true;
      iarg += 3;
    } else if (strcmp(key, "exclude") == 0) {
      need(1);
      exclude = region_arg("exclude", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "type") == 0) {
      need(1);
      type = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (type < 1 || type > atom->ntypes)
        BrittleHost::all(error, FLERR, "Brittle/lattice: type = {} must be in [1, {}] (the box's atom types)",
                   arg[iarg + 1], atom->ntypes);
      iarg += 2;
    } else if (strcmp(key, "bondtype") == 0) {
      need(1);
      btype = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (btype < 1 || btype > atom->nbondtypes)
        BrittleHost::all(error, FLERR, "Brittle/lattice: bondtype = {} must be in [1, {}] (the box's bond "
                          "types)", arg[iarg + 1], atom->nbondtypes);
      iarg += 2;
    } else if (strcmp(key, "h") == 0) {
      need(1);
      h = finite_arg("h", arg[iarg + 1], lmp);
      if (!(h > 0.0)) BrittleHost::all(error, FLERR, "Brittle/lattice: h = {} must be > 0", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(key, "damp") == 0) {
      need(1);
      damp = finite_arg("damp", arg[iarg + 1], lmp);
      iarg += 2;
    } else
      BrittleHost::all(error, FLERR, "Brittle/lattice: unknown keyword {}", key);
  }
  if (!have_d) BrittleHost::all(error, FLERR, "Brittle/lattice: the disk diameter is missing: d D");
  if (!have_material)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the material is missing: material E NU RHO");
  if (!(h > 0.0)) h = d;    // the paper's thickness h = d
  if (atom->nbondtypes < 1)
    BrittleHost::all(error, FLERR, "Brittle/lattice: the box has no bond types: create it with "
                      "'bond/types 1'");

  // the bonds' material first: bond_coeff checks E and nu
  auto *bond = BondBrittle::of(lmp);
  BrittleHost::command(input, fmt::format("bond_coeff {} {:.17g} {:.17g} h {:.17g} damp {:.17g}", btype, E, nu, h,
                         damp));
  // dampers act on relative velocities, ghosts' too
  if (damp > 0.0 && !comm->ghost_velocity) BrittleHost::command(input, "comm_modify vel yes");
  // per-atom masses rule; a per-type mass keeps write_data's file readable
  if (atom->mass && !atom->mass_setflag[type]) BrittleHost::command(input, fmt::format("mass {} 1.0", type));

  if (!(domain->boxlo[2] > -d && domain->boxhi[2] <= d))
    BrittleHost::all(error, FLERR, "Brittle/lattice: the box's z range [{}, {}] must lie within (-d, d] = "
                      "(-{}, {}]: one layer of disks at z = 0 (e.g. z from -0.5 d to 0.5 d)",
               domain->boxlo[2], domain->boxhi[2], d, d);
  // create_bonds needs a pair cutoff beyond the bonds: a pair style that computes nothing
  if (!force->pair) {
    BrittleHost::pair_zero(input, 1.5 * d);
  }

  // the disks: create_atoms on a lattice of this command's own, so the
  // deck's lattice stays as it was
  tagint maxtag = 0, tag0 = 0;
  for (int i = 0; i < atom->nlocal; i++) maxtag = std::max(maxtag, atom->tag[i]);
  MPI_Allreduce(&maxtag, &tag0, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  const bigint natoms_before = atom->natoms;
  {
    const HexLattice L = centroid ? HexLattice::with_centroid_at(d, phi, px, py)
                                  : HexLattice::with_disk_at(d, phi, px, py);
    std::vector<std::string> words = lattice_words(L, phi, d, strcmp(update->unit_style, "lj") == 0);
    std::vector<char *> argv;
    for (auto &w : words) argv.push_back(&w[0]);
    Lattice *mine = new Lattice(lmp, (int) argv.size(), argv.data());
    std::swap(domain->lattice, mine);
    BrittleHost::command(input, fmt::format("create_atoms {} region {}", type, region_id));
    std::swap(domain->lattice, mine);
    delete mine;
  }

  // diameters and masses (as set diameter and set density/disc), and the
  // holes: the disks in the exclude region go, the rest keep their order
  // and take consecutive IDs as if they had been created alone
  const double r = 0.5 * d, mass = MathConst::MY_PI * r * r * (rho * h);
  int kept = 0, dropped = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->tag[i] <= tag0) {
      if (kept < i) atom->avec->copy(i, kept, 0);
      kept++;
      continue;
    }
    if (exclude && exclude->match(atom->x[i][0], atom->x[i][1], atom->x[i][2])) {
      dropped++;
      continue;
    }
    if (kept < i) atom->avec->copy(i, kept, 0);
    atom->radius[kept] = r;
    atom->rmass[kept] = mass;
    atom->tag[kept] = 0;
    kept++;
  }
  atom->nlocal = kept;
  bigint ndropped = dropped, nall_dropped = 0;
  MPI_Allreduce(&ndropped, &nall_dropped, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  atom->natoms -= nall_dropped;
  atom->tag_extend();
  BrittleHost::tag_check(atom);
  if (atom->map_style != BrittleHost::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  const bigint ndisks = atom->natoms - natoms_before;
  if (ndisks == 0)
    BrittleHost::all(error, FLERR, "Brittle/lattice: no disk centre of the lattice lies in region {}{}", region_id,
               exclude ? " outside the exclude region" : "");

  // the bonds: every pair of touching new disks
  const bigint nbonds_before = atom->nbonds;
  const std::string gname = "brittle_lattice_new";
  if (group->find(gname.c_str()) >= 0)
    BrittleHost::all(error, FLERR, "Brittle/lattice: group {} is in use: it is this command's own", gname);
  BrittleHost::command(input, fmt::format("group {} id > {}", gname, tag0));
  BrittleHost::command(input, fmt::format("create_bonds many {} {} {} {:.17g} {:.17g}", gname, gname, btype,
                         0.9 * d, 1.1 * d));
  BrittleHost::command(input, fmt::format("group {} delete", gname));
  const bigint nbonds = atom->nbonds - nbonds_before;

  const BrittleDEM::ContactStiffness k = bond->bond_stiffness(btype, d);
  const BondBrittle::TimestepEstimate t = bond->critical_timestep();
  if (comm->me == 0) {
    utils::logmesg(lmp,
                   "Brittle/lattice: {} disks of type {} (d = {:.6g}, phi = {:.6g} rad, mass "
                   "{:.6g}), {} bonds of type {}\n",
                   ndisks, type, d, phi, mass, nbonds, btype);
    utils::logmesg(lmp, "Brittle/lattice: E = {:.6g}, nu = {:.6g}, h = {:.6g}: kn = {:.6g}, kt = "
                        "{:.6g}\n", E, nu, h, k.kn, k.kt);
    if (std::isfinite(t.dt))
      utils::logmesg(lmp, "Brittle/lattice: critical time step {:.6g} ({} mode of disk {}){}\n",
                     t.dt, t.rotation ? "rotation" : "translation", t.atom,
                     comm->nprocs > 1 ? "; before the first run, on several ranks, a lower "
                                        "bound (bonds across ranks count in every direction)"
                                      : "");
  }
}
