#include "lammps_session.h"

#include "brittle_register.h"
#include "brittle_state.h"
#include "atom.h"
#include "domain.h"
#include "input.h"
#include "lammps.h"
#include "library.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

using namespace LAMMPS_NS;

LammpsSession::LammpsSession(MPI_Comm comm)
{
  // BRITTLE_TEST_SCREEN=1 shows LAMMPS's output, for debugging a test
  const bool screen = getenv("BRITTLE_TEST_SCREEN") != nullptr;
  const char *args[] = {"brittle_test", "-log", "none", "-nocite", "-screen", "none"};
  lmp = new LAMMPS(screen ? 4 : 6, const_cast<char **>(args), comm);
  if (!brittle_dem_registered(lmp)) throw std::runtime_error("styles are not registered");
}

LammpsSession::~LammpsSession()
{
  delete lmp;
}

void LammpsSession::cmd(const std::string &lines)
{
  std::istringstream in(lines);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lmp->input->one(line);
}

double LammpsSession::thermo(const char *keyword)
{
  return lammps_get_thermo(lmp, keyword);
}

double LammpsSession::equal_variable(const char *name)
{
  auto *p = static_cast<double *>(lammps_extract_variable(lmp, name, nullptr));
  if (!p) throw std::runtime_error(std::string("no variable ") + name);
  const double v = *p;
  lammps_free(p);
  return v;
}

std::vector<double> LammpsSession::gather(const char *name, int count)
{
  std::vector<double> out((size_t) lammps_get_natoms(lmp) * count);
  lammps_gather_atoms(lmp, const_cast<char *>(name), 1, count, out.data());
  return out;
}

std::vector<double> LammpsSession::gather_theta()
{
  const int natoms = (int) lammps_get_natoms(lmp);
  std::vector<double> mine(natoms, 0.0), all(natoms, 0.0);
  BrittleState state;
  if (state.bind(lmp))
    for (int i = 0; i < lmp->atom->nlocal; i++) mine[lmp->atom->tag[i] - 1] = state.theta(i);
  MPI_Allreduce(mine.data(), all.data(), natoms, MPI_DOUBLE, MPI_SUM, lmp->world);
  return all;
}

Snapshot snapshot(LammpsSession &s)
{
  return {s.gather("x", 3),  s.gather("v", 3),         s.gather("omega", 3),
          s.gather_theta(), s.lmp->domain->xprd, s.lmp->domain->yprd};
}

double SnapshotDifference::max() const
{
  return std::max(std::max(x, v), std::max(omega, theta));
}

SnapshotDifference difference(const Snapshot &a, const Snapshot &b)
{
  SnapshotDifference d{0.0, 0.0, 0.0, 0.0};
  for (size_t k = 0; k < a.x.size(); k++) {
    const double len = k % 3 == 0 ? a.lx : k % 3 == 1 ? a.ly : 0.0;
    double e = a.x[k] - b.x[k];
    if (len > 0.0) e -= len * std::round(e / len);
    d.x = std::max(d.x, std::fabs(e));
    d.v = std::max(d.v, std::fabs(a.v[k] - b.v[k]));
    d.omega = std::max(d.omega, std::fabs(a.omega[k] - b.omega[k]));
  }
  for (size_t k = 0; k < a.theta.size(); k++)
    d.theta = std::max(d.theta, std::fabs(a.theta[k] - b.theta[k]));
  return d;
}

LatticeSpec free_patch(int nx, int ny)
{
  LatticeSpec spec;
  spec.nx = nx;
  spec.ny = ny;
  spec.boundary = "s s p";
  return spec;
}

std::string lattice_deck(const LatticeSpec &s)
{
  std::ostringstream d;
  d.precision(17);
  d << "units lj\n"
    << "dimension 2\n"
    << "boundary " << s.boundary << "\n"
    << "atom_style hybrid sphere bond\n"
    << "newton on off\n"
    << "comm_modify vel yes\n";
  // reduced density 2/sqrt(3) makes the nearest-neighbour distance 1
  if (s.phi == 0.0)
    d << "lattice hex 1.1547005383792515\n";
  else    // pi/6: the hex lattice turned by 90 degrees, same as 30
    d << "lattice custom 1.1547005383792515 a1 1.7320508075688772 0 0 a2 0 1 0 "
         "a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0\n";
  d << "region box block " << -s.margin << " " << s.nx + s.margin << " " << -s.margin << " "
    << s.ny + s.margin << " -0.5 0.5\n"
    << "create_box 1 box bond/types 1 extra/bond/per/atom 6\n";
  if (s.margin > 0.0)
    d << "region patch block 0 " << s.nx - 0.01 << " 0 " << s.ny - 0.01 << " -0.5 0.5\n"
      << "create_atoms 1 region patch\n";
  else
    d << "create_atoms 1 box\n";
  d << "set type 1 diameter 1.0\n"
    << "set type 1 density/disc " << 4.0 / M_PI << "\n"    // m = 1
    << "mass * 1.0\n"
    << "pair_style zero 1.5\n"
    << "pair_coeff * *\n"
    << "special_bonds lj 0 1 1 coul 0 1 1\n"
    << "bond_style brittle\n"
    << "bond_coeff 1 " << s.E << " " << s.nu << " " << s.bond_extra << "\n"
    << "create_bonds many all all 1 0.9 1.1\n"
    << "thermo_style custom step pe ke ebond pxx pyy pxy\n"
    << "thermo_modify norm no\n";
  return d.str();
}
