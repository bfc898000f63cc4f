// fix brittle/break inside LAMMPS: K_tt of homogeneous strains, which bonds
// break and how many, broken bonds as contacts, persistence of the broken state.
#include "lammps_session.h"

#include "atom.h"
#include "brittle_lattice_factor.h"
#include "brittle_state.h"
#include "domain.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>

using namespace LAMMPS_NS;
using BrittleDEM::lattice_factor;

namespace {
constexpr double PI = 3.14159265358979323846;

// largest principal plane-stress of eps, in units of E (h = d = 1)
double sigma1(double exx, double eyy, double E, double nu)
{
  const double f = E / (1 - nu * nu);
  const double sxx = f * (exx + nu * eyy), syy = f * (eyy + nu * exx);
  return std::max(sxx, syy);
}

// element n of fix break's global vector
double fix_value(LammpsSession &s, int n)
{
  s.cmd("variable fixvalue equal f_break[" + std::to_string(n) + "]");
  return s.equal_variable("fixvalue");
}

std::string number(double v)
{
  char text[32];
  snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// a periodic lattice strained affinely by (exx, eyy) after its reference state
void strained_lattice(LammpsSession &s, double phi, double exx, double eyy, const std::string &fix)
{
  LatticeSpec spec;
  spec.phi = phi;
  s.cmd(lattice_deck(spec));
  s.cmd("run 0");
  char line[128];
  snprintf(line, sizeof line, "change_box all x scale %.17g y scale %.17g remap", 1 + exx, 1 + eyy);
  s.cmd(line);
  s.cmd(fix + "\nfix nve all nve/sphere disc\nfix 2d all enforce2d");
}
}    // namespace

TEST(FixBrittleBreak, KttOfAHomogeneousStrainIsTheContinuumValue)
{
  const double E = 1.0e4, nu = 1.0 / 7.0, eps = 1e-6;
  for (double phi : {0.0, PI / 6})
    for (auto e : {std::pair<double, double>{eps, 0}, {0, eps}, {eps, -0.5 * eps}, {0.3 * eps, eps}}) {
      LammpsSession s;
      strained_lattice(s, phi, e.first, e.second, "fix break all brittle/break 1 kic 1.0e9 lattice_factor none");
      s.cmd("variable kmax equal f_break[4]*1.0e9\nrun 0");
      const double expect = sigma1(e.first, e.second, E, nu) * std::sqrt(PI / 2);
      const double kmax = s.equal_variable("kmax");
      // per-disk output: the largest K_tt/K_IC of each disk's pairs
      Fix *fix = s.lmp->modify->fix[s.lmp->modify->find_fix("break")];
      double kmin = 1e300;
      for (int i = 0; i < s.lmp->atom->nlocal; i++) kmin = std::min(kmin, fix->array_atom[i][0] * 1.0e9);
      std::printf("phi %.4f eps (%+.1e, %+.1e): max K_tt %.9e, continuum %.9e (%+.2e), "
                  "smallest per-disk max %+.2e\n",
                  phi, e.first, e.second, kmax, expect, kmax / expect - 1, kmin / expect - 1);
      EXPECT_NEAR(kmax / expect, 1.0, 1e-5);
      EXPECT_NEAR(kmin / expect, 1.0, 1e-5);    // every disk sees the same field
      EXPECT_EQ(fix_value(s, 3), 0.0);
    }
}

TEST(FixBrittleBreak, UniaxialTensionBreaksEveryBondAlongTheLoad)
{
  // phi = 0, tension along x: pairs whose bisector is 30 degrees from x reach
  // sigma_xx; of each such pair the bond along x is the more tensioned
  const double E = 1.0e4, nu = 1.0 / 7.0, eps = 1e-4;
  const double K = sigma1(eps, 0, E, nu) * std::sqrt(PI / 2);
  for (const char *rule : {"all", "worst"})
    for (double margin : {0.999, 1.001}) {
      LammpsSession s;
      strained_lattice(s, 0.0, eps, 0.0,
                       "fix break all brittle/break 1 kic " + number(K * margin) +
                           " lattice_factor none rule " + rule);
      s.cmd("run 1");
      const double broken = fix_value(s, 2), last = fix_value(s, 3);
      const double natoms = s.lmp->atom->natoms;
      std::printf("rule %s, K_IC = %.3f K_tt: %g bonds broken (%g atoms)\n", rule, margin, broken,
                  natoms);
      const double expect = margin > 1 ? 0.0 : std::string(rule) == "all" ? natoms : 1.0;
      EXPECT_EQ(broken, expect);
      EXPECT_EQ(last, expect);
      EXPECT_EQ(fix_value(s, 1) + broken, 3 * natoms);    // 3 bonds per disk
      // and the broken ones lie along x
      BrittleState state;
      ASSERT_TRUE(state.bind(s.lmp));
      Atom *atom = s.lmp->atom;
      for (int i = 0; i < atom->nlocal; i++)
        for (int k = 0; k < state.nslots; k++)
          if (state.partner(i, k) && (state.flags(i, k) & BrittleState::BROKEN)) {
            const int j = s.lmp->domain->closest_image(i, atom->map(state.partner(i, k)));
            EXPECT_NEAR(atom->x[j][1], atom->x[i][1], 1e-9) << "a broken bond not along x";
          }
    }
}

// lattice_factor: the criterion is K_tt / alpha >= K_IC. Under uniaxial
// tension K_tt = 0.95 K_IC breaks nothing, and breaks the bonds along the
// load with alpha = 0.9 (0.95 / 0.9 > 1); auto takes the table's alpha of
// the bond type's nu, which the ratio output shows
TEST(FixBrittleBreak, LatticeFactorDividesKtt)
{
  const double E = 1.0e4, nu = 1.0 / 7.0, eps = 1e-4;
  const double Ktt = sigma1(eps, 0, E, nu) * std::sqrt(PI / 2);
  const std::string kic = number(Ktt / 0.95);
  double broken[2], ratio[3];
  const char *factors[3] = {"none", "0.9", "auto"};
  for (int f = 0; f < 3; f++) {
    LammpsSession s;
    strained_lattice(s, 0.0, eps, 0.0,
                     std::string("fix break all brittle/break 1 kic ") + kic + " lattice_factor " + factors[f]);
    s.cmd("run 0");
    ratio[f] = fix_value(s, 4);
    s.cmd("run 1");
    if (f < 2) broken[f] = fix_value(s, 2);
  }
  std::printf("K_tt = 0.95 K_IC: largest ratio %.12f (none), %.12f (alpha 0.9), %.12f (auto, alpha "
              "%.6f at nu 1/7); broken %g and %g\n",
              ratio[0], ratio[1], ratio[2], lattice_factor(nu), broken[0], broken[1]);
  EXPECT_NEAR(ratio[0], 0.95, 1e-5);    // the strained lattice's K_tt: the continuum's to 1e-5
  EXPECT_NEAR(ratio[1], ratio[0] / 0.9, 1e-12);
  EXPECT_NEAR(ratio[2], ratio[0] / lattice_factor(nu), 1e-12);
  EXPECT_EQ(broken[0], 0.0);
  EXPECT_GT(broken[1], 0.0);
}

TEST(FixBrittleBreak, BrokenBondIsACompressionOnlyContact)
{
  for (const char *contact : {"yes", "no"}) {
    LammpsSession s;
    s.cmd("units lj\ndimension 2\nboundary f f p\natom_style hybrid sphere bond\nnewton on off\n"
          "region box block -2 3 -2 2 -0.5 0.5\n"
          "create_box 1 box bond/types 1 extra/bond/per/atom 6\n"
          "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1.0 0 0\n"
          "set type 1 diameter 1.0\nset type 1 density/disc 1.27\nmass * 1.0\n"
          "bond_style brittle\nbond_coeff 1 1.0e4 0.142857142857\n"
          "create_bonds single/bond 1 1 2\nthermo_style custom step ebond\nrun 0");
    s.cmd(std::string("brittle/crack 0.5 -1 0.5 1 contact ") + contact);
    double fx[2];
    for (int side = 0; side < 2; side++) {
      s.cmd(std::string("set atom 2 x ") + (side ? "1.01" : "0.99") + "\nset atom 2 y 0.02\nrun 0");
      const int j = s.lmp->atom->map(2);
      fx[side] = s.lmp->atom->f[j][0];
      // the force is along the line of centres, and there is no torque
      const double *x = s.lmp->atom->x[j], *f = s.lmp->atom->f[j];
      EXPECT_NEAR(x[0] * f[1] - x[1] * f[0], 0.0, 1e-12) << "a broken bond carries no shear";
      EXPECT_EQ(s.lmp->atom->torque[j][2], 0.0);
    }
    const double kn = 1.0e4 / (std::sqrt(3.0) * (1 - 0.142857142857));
    std::printf("broken bond, contact %s: force on disk 2 compressed %.4f (kn dn = %.4f), "
                "opened %.4f\n",
                contact, fx[0], kn * (1.0 - std::hypot(0.99, 0.02)), fx[1]);
    EXPECT_EQ(fx[1], 0.0) << "no tension";
    if (std::string(contact) == "yes")
      EXPECT_NEAR(fx[0], kn * (1.0 - std::hypot(0.99, 0.02)) * 0.99 / std::hypot(0.99, 0.02), 1e-9);
    else
      EXPECT_EQ(fx[0], 0.0);
  }
}

TEST(FixBrittleBreak, BrokenBondsSurviveDataFilesAndRestarts)
{
  const double E = 1.0e4, nu = 1.0 / 7.0, eps = 1e-4;
  const double K = 0.999 * sigma1(eps, 0, E, nu) * std::sqrt(PI / 2);
  const std::string fix = "fix break all brittle/break 1 kic " + number(K) + " lattice_factor none";
  LammpsSession s;
  strained_lattice(s, 0.0, eps, 0.0, fix);
  s.cmd("run 1");
  const double broken = fix_value(s, 2);
  ASSERT_GT(broken, 0.0);
  s.cmd("write_data brk_test.data\nwrite_restart brk_test.restart\nclear");
  s.cmd("units lj\ndimension 2\nboundary p p p\natom_style hybrid sphere bond\nnewton on off\n"
        "comm_modify vel yes\nbond_style brittle\npair_style zero 1.5\n"
        "read_data brk_test.data fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS\n" + fix +
        " rule worst\nthermo_style custom step f_break[2]\nrun 0");
  EXPECT_EQ(fix_value(s, 2), broken) << "data file";
  s.cmd("clear\ndimension 2\nread_restart brk_test.restart\n" + fix + "\nrun 0");
  EXPECT_EQ(fix_value(s, 2), broken) << "restart file";
  std::printf("%g broken bonds after a data file and after a restart file\n", broken);
  std::remove("brk_test.data");
  std::remove("brk_test.restart");
}
