// The energy account against exact answers: a bond stretched by held
// disks stores exactly the work of its boundaries (with the kinetic energy
// of the disk they set moving, and take again when they stop it), a damped bond opening at
// a constant rate dissipates exactly c v^2 t, and a spinning disc has the
// kinetic energy of a disc.
#include "lammps_session.h"

#include "input.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double E = 1.0e4, NU = 1.0 / 7.0;

std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// two unit disks one diameter apart, bonded; disk 2 pulled along x at v
void two_disks(LammpsSession &s, double v, double damp)
{
  s.cmd("units lj\ndimension 2\nboundary f f p\natom_style hybrid sphere bond\nnewton on off\n"
        "comm_modify vel yes\nregion box block -2 10 -2 2 -0.5 0.5\n"
        "create_box 1 box bond/types 1 extra/bond/per/atom 6\n"
        "create_atoms 1 single 0 0 0\ncreate_atoms 1 single 1 0 0\n"
        "set type 1 diameter 1.0\nset type 1 density/disc " + num(4.0 / PI) + "\n"
        "mass * 1.0\npair_style zero 1.5\npair_coeff * *\nspecial_bonds lj 0 1 1 coul 0 1 1\n"
        "bond_style brittle\nbond_coeff 1 " + num(E) + " " + num(NU) +
        " damp " + num(damp) + "\n"
        "create_bonds single/bond 1 1 2\n"
        "group one id 1\ngroup two id 2\n"
        "fix hold one brittle/boundary 0.0 0.0\n"
        "fix pull two brittle/boundary " + num(v) + " 0.0\n"
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.001\n"
        "compute E all brittle/energy\n"
        "variable ebond equal c_E[1]\nvariable damped equal c_E[4]\nvariable work equal c_E[6]\n"
        "variable ke equal c_E[2]\nvariable E equal c_E\n"
        "variable fx equal f_pull[1]\n"
        "thermo_style custom step c_E c_E[1] c_E[4] c_E[6] f_pull[1]\nthermo 100");
}

double kn()
{
  return E / (std::sqrt(3.0) * (1.0 - NU));
}
}    // namespace

TEST(EnergyAccount, BoundaryWorkOfAStretchedBondIsItsEnergy)
{
  LammpsSession s;
  const double v = 0.01;
  two_disks(s, v, 0.0);
  s.cmd("run 1000");
  const double stretch = v * 1000 * 0.001;
  const double exact = 0.5 * kn() * stretch * stretch;
  const double kick = 0.5 * 1.0 * v * v;    // disk 2 (m = 1) set moving at v by its boundary
  std::printf("stretched bond: work %.12g, bond energy %.12g + kick %.12g, exact %.12g; reaction %.10g vs "
              "-kn u = %.10g\n",
              s.equal_variable("work"), s.equal_variable("ebond"), kick, exact, s.equal_variable("fx"),
              -kn() * stretch);
  EXPECT_NEAR(s.equal_variable("work") / (exact + kick), 1.0, 1e-9);    // trapezoid rule is exact here
  EXPECT_NEAR(s.equal_variable("ebond") / exact, 1.0, 1e-9);
  EXPECT_NEAR(s.equal_variable("fx") / (-kn() * stretch), 1.0, 1e-9);

  // the work continues across a restart, in the fix of the same ID
  const double work = s.equal_variable("work");
  s.cmd("write_restart boundary_test.restart\nclear\nread_restart boundary_test.restart\n"
        "fix hold one brittle/boundary 0.0 0.0\nfix pull two brittle/boundary " + num(v) +
        " 0.0\nfix nve all nve/sphere disc\nfix 2d all enforce2d\ncompute E all brittle/energy\n"
        "variable work equal c_E[6]\nthermo_style custom step c_E[6]\nrun 0");
  std::remove("boundary_test.restart");
  EXPECT_EQ(s.equal_variable("work"), work);
  s.cmd("run 1000");
  EXPECT_NEAR(s.equal_variable("work") / (4.0 * exact + kick), 1.0, 1e-9);    // twice the stretch
}

// fix_modify velocity stops the pulled disk and starts it again: the account
// goes on, each change of velocity booked as the kinetic energy it gives
TEST(EnergyAccount, BoundaryVelocityChangeKeepsTheAccount)
{
  LammpsSession s;
  const double v = 0.01;
  two_disks(s, v, 0.0);
  s.cmd("run 0");
  const double e0 = s.equal_variable("E");
  s.cmd("run 1000\nfix_modify pull velocity 0.0 0.0\nrun 1000");
  const double stretch = v * 1000 * 0.001, kick = 0.5 * v * v;
  const double stored = 0.5 * kn() * stretch * stretch;
  std::printf("stopped: work %.12g, bond energy %.12g (exact %.12g), kinetic %.3g\n", s.equal_variable("work"),
              s.equal_variable("ebond"), stored, s.equal_variable("ke"));
  EXPECT_NEAR(s.equal_variable("work") / stored, 1.0, 1e-9);    // the kick is taken back
  EXPECT_NEAR(s.equal_variable("ebond") / stored, 1.0, 1e-9);   // held at rest: nothing moves
  EXPECT_NEAR(s.equal_variable("fx") / (-kn() * stretch), 1.0, 1e-9);
  // pulled back the other way at 2v over 500 steps: unstretched, moving at -2v
  s.cmd("fix_modify pull velocity " + num(-2.0 * v) + " 0.0\nrun 500");
  // (the energy given back cancels the stored one: round-off on its scale)
  EXPECT_NEAR(s.equal_variable("ebond"), 0.0, 1e-9 * stored);
  EXPECT_NEAR(s.equal_variable("work"), 4.0 * kick, 1e-9 * stored);
  EXPECT_NEAR(s.equal_variable("E") - e0, 0.0, 1e-9 * stored);    // the balance holds
}

TEST(EnergyAccount, DampedBondOpeningSteadilyDissipatesCVSquaredT)
{
  LammpsSession s;
  const double v = 0.01, zeta = 0.3;
  two_disks(s, v, zeta);
  s.cmd("run 1000");
  const double t = 1000 * 0.001, mred = 0.5;
  const double dissipated = 2.0 * zeta * std::sqrt(mred * kn()) * v * v * t;
  const double stored = 0.5 * kn() * (v * t) * (v * t);
  std::printf("damped bond: dissipated %.12g, exact %.12g; work %.12g = stored + dissipated "
              "%.12g\n",
              s.equal_variable("damped"), dissipated, s.equal_variable("work"),
              stored + dissipated);
  EXPECT_NEAR(s.equal_variable("damped") / dissipated, 1.0, 1e-9);
  // the damping force is constant, the elastic one linear: trapezoid-exact
  EXPECT_NEAR(s.equal_variable("work") / (stored + dissipated + 0.5 * v * v), 1.0, 1e-9);    // + the kick
}

TEST(EnergyAccount, SpinningDiscHasDiscKineticEnergy)
{
  LammpsSession s;
  two_disks(s, 0.0, 0.0);
  s.cmd("thermo_style custom step c_E\nunfix hold\nunfix pull\ndelete_bonds all bond 1 remove\n"
        "set group one omega 0 0 3.0\nvelocity two set 0.5 -0.25 0 units box\n"
        "variable rot equal c_E[3]\nvariable trans equal c_E[2]\nrun 0");
  const double I = 0.5 * 1.0 * 0.25;    // m r^2 / 2
  EXPECT_NEAR(s.equal_variable("rot"), 0.5 * I * 9.0, 1e-14);
  EXPECT_NEAR(s.equal_variable("trans"), 0.5 * (0.25 + 0.0625), 1e-14);
}

// Through fracture: the tension panel (examples/tension-panel, L/d 11) pulled
// until it breaks through, at 0.3, 0.15 and 0.075 of the critical step.
// Velocity Verlet conserves, for a linear lattice, the modified energy
// E - dt^2/8 sum |f|^2/m (compute brittle/energy's 7th term is the
// difference), and a rupture is booked so that it jumps by exactly the
// energy the bond takes out (its force still acts in the half kick after the
// check). So: the scalar balance (account - initial) / boundary work is at
// the level of the contact law's nonlinearity and the dampers, far below
// the integrator's O(dt^2); the six physical terms alone balance to O(dt^2)
// (their order, undamped, is the least squares slope of log|error| on log
// dt). Booked as before this issue both were first order (damped: -4.6e-3,
// -2.8e-3, -1.3e-3 of the work).
namespace {
struct PanelBalance {
  double balance;     // the scalar's
  double physical;    // terms 1 to 6 only (the initial 7th term is nil: no strain, no load)
  double ruptures, through;
};

PanelBalance panel_balance(double factor, double damp)
{
  LammpsSession s;
  s.cmd("variable Ld index 11\nvariable transits index 10\nvariable scene index mt\n"
        "variable dtfactor index " + num(factor) + "\nvariable damp index " + num(damp));
  s.lmp->input->file(BRITTLE_SOURCE_DIR "/examples/tension-panel/in.panel");
  s.cmd("variable broke equal f_break[2]-${nprecut}\n"
        "variable physical equal v_balance-c_E[7]/c_E[6]");
  return {s.equal_variable("balance"), s.equal_variable("physical"), s.equal_variable("broke"),
          s.equal_variable("through")};
}

double fitted_order(const double *dt, const double *err, int n)
{
  double mx = 0.0, my = 0.0;
  for (int k = 0; k < n; k++) {
    mx += std::log(dt[k]) / n;
    my += std::log(std::fabs(err[k])) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (int k = 0; k < n; k++) {
    sxy += (std::log(dt[k]) - mx) * (std::log(std::fabs(err[k])) - my);
    sxx += (std::log(dt[k]) - mx) * (std::log(dt[k]) - mx);
  }
  return sxy / sxx;
}
}    // namespace

TEST(EnergyAccount, BalanceThroughRuptureIsSecondOrderInTheTimeStep)
{
  const double factors[3] = {0.3, 0.15, 0.075};
  for (double damp : {0.05, 0.0}) {
    double physical[3];
    for (int k = 0; k < 3; k++) {
      const PanelBalance b = panel_balance(factors[k], damp);
      physical[k] = b.physical;
      std::printf("damp %g, dt = %g of the critical step: %.0f ruptures, broken through %g; balance "
                  "of the account %.3e, of its six terms %.3e, of the boundary work\n",
                  damp, factors[k], b.ruptures, b.through, b.balance, b.physical);
      EXPECT_EQ(b.through, 1.0);
      EXPECT_GT(b.ruptures, 10.0);
      EXPECT_LT(std::fabs(b.balance), 1e-5) << "damp " << damp << ", dt factor " << factors[k];
    }
    EXPECT_LT(std::fabs(physical[0]), 2e-3) << "damp " << damp;    // the decks' step, 0.3
    if (damp == 0.0) {
      const double p = fitted_order(factors, physical, 3);
      std::printf("undamped: fitted order of the six terms' balance %.2f\n", p);
      EXPECT_NEAR(p, 2.0, 0.3);
    }
  }
}

// A run that ends at a check that broke bonds: the next run's setup
// recomputes the forces without them, so the half kick with their forces
// that a single run gives does not come, and their release is booked anew
// at that setup (fix brittle/break rebook_at_run_start). The panel's hold
// protocol ends a run at every rupture and stops and restarts the top
// (fix_modify velocity): the account must close as a single run's does
// (it was off by 1.7% of the work before).
TEST(EnergyAccount, BalanceHoldsAcrossRunsEndedByRuptures)
{
  LammpsSession s;
  s.cmd("variable Ld index 11\nvariable scene index mt\nvariable hold index 1\nvariable rule index worst\n"
        "variable every index 700");
  s.lmp->input->file(BRITTLE_SOURCE_DIR "/examples/tension-panel/in.panel");
  s.cmd("variable broke equal f_break[2]-${nprecut}");
  const double balance = s.equal_variable("balance"), broke = s.equal_variable("broke");
  std::printf("hold protocol, L/d 11: %.0f ruptures, each ending a run; balance %.3e of the boundary work\n",
              broke, balance);
  EXPECT_GT(broke, 10.0);
  EXPECT_LT(std::fabs(balance), 1e-5);
}
