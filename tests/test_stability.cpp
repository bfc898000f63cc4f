// Stability suite (ctest label "stability"): hard cases at the guarded
// time step, the sharpness of the critical time-step estimate, energy
// accounting through sudden fracture, rigid motion of a cracked body,
// and a fragment flying free. Each case prints its measured figure.
#include "lammps_session.h"

#include "atom.h"
#include "bond_brittle.h"
#include "brittle_state.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "lammps.h"
#include "update.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using namespace LAMMPS_NS;

namespace {
constexpr double PI = 3.14159265358979323846;

BondBrittle::TimestepEstimate estimate(LammpsSession &s)
{
  auto *b = BondBrittle::of(s.lmp);
  if (!b) throw std::runtime_error("bond style is not brittle");
  return b->critical_timestep();
}

std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// a periodic lattice in a long-wave vibration with a tiny random part, so
// every mode is present but the energy sits in slow modes: the energy the
// integrator reports then moves only if the run is unstable or the account
// is wrong (a fast mode's reported energy oscillates by (w dt)^2 / 4)
void vibrate(LammpsSession &s, double amplitude)
{
  s.cmd("run 0");
  s.cmd("velocity all create 1.0e-12 7 mom yes rot no\n"
        "variable vx0 atom vx\nvariable vy0 atom vy\n"
        "variable lx equal lx\nvariable ly equal ly\n"
        "variable vxn atom v_vx0+" + num(amplitude) + "*sin(2*PI*y/${ly})\n"
        "variable vyn atom v_vy0+" + num(amplitude) + "*sin(2*PI*x/${lx})\n"
        "velocity all set v_vxn v_vyn NULL units box");
}

// total energy of the account (compute brittle/energy), current after a run
double energy(LammpsSession &s)
{
  return s.equal_variable("etot");
}

void account(LammpsSession &s, int every)
{
  s.cmd("compute E all brittle/energy\nvariable etot equal c_E\n"
        "thermo_style custom step c_E c_E[1] c_E[2] c_E[3] c_E[4] c_E[5] c_E[6]\n"
        "thermo_modify norm no\nthermo " + std::to_string(every));
}

struct Drift {
  double max_dev;    // largest |<E> - <E>_0| / <E>_0 of the block averages
  double drift;      // the same for the last block
  double spread;     // largest |E - E0| / E0 of the reported (instantaneous) energy
};

// Undamped NVE in blocks. Velocity Verlet reports the energy of a mode of
// frequency w with an oscillation of relative size (w dt)^2 / 4 about a
// constant: the block averages (fix ave/time over every step) show whether
// it stays constant.
Drift run_nve(LammpsSession &s, double dt, long nsteps, int block)
{
  s.cmd("fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep " + num(dt));
  account(s, block);
  s.cmd("run 0");
  const double e0 = energy(s);
  s.cmd("fix eavg all ave/time 1 " + std::to_string(block) + " " + std::to_string(block) +
        " c_E\nvariable eavg equal f_eavg");
  double dev = 0.0, spread = 0.0, first = 0.0, avg = 0.0;
  for (long n = 0; n < nsteps; n += block) {
    // a fix defined since the last run needs a run with setup
    s.cmd("run " + std::to_string(block) + (n ? " pre no post no" : " post no"));
    avg = s.equal_variable("eavg");
    if (!std::isfinite(avg)) return {INFINITY, INFINITY, INFINITY};
    if (n == 0) first = avg;
    dev = std::max(dev, std::fabs(avg - first) / first);
    spread = std::max(spread, std::fabs(energy(s) - e0) / e0);
  }
  return {dev, std::fabs(avg - first) / first, spread};
}

LatticeSpec periodic(double nu)
{
  LatticeSpec spec;
  spec.nx = 8;
  spec.ny = 6;
  spec.nu = nu;
  return spec;
}
}    // namespace

// Poisson's ratio at both ends of the lattice's range: nu = 1/3 (kt = 0,
// spins carry no stiffness) and nu = -0.9 (kt = 37 kn, the spin mode is
// 26 times stiffer than translation) at the guarded time step
class PoissonLimit : public ::testing::TestWithParam<double> {};

TEST_P(PoissonLimit, RunsStablyAtTheGuardedTimeStep)
{
  const double nu = GetParam();
  LammpsSession s;
  s.cmd(lattice_deck(periodic(nu)));
  vibrate(s, 0.01);
  const auto t = estimate(s);
  const double dt = 0.5 * t.dt;    // the default guard fraction
  const Drift d = run_nve(s, dt, 20000, 1000);
  std::printf("nu = %.4g: critical dt %.5g (%s mode), run at %.5g: "
              "2e4 steps, block-average energy within %.2e (drift %.2e); reported energy within %.2e\n",
              nu, t.dt, t.rotation ? "rotation" : "translation", dt, d.max_dev, d.drift, d.spread);
  EXPECT_LT(d.max_dev, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Limits, PoissonLimit, ::testing::Values(1.0 / 3.0, -0.9));

// two bond types 1e4 times apart in stiffness, left and right halves: the
// guard follows the stiff half
TEST(Stability, StiffnessContrastOfTenThousand)
{
  LammpsSession s;
  std::string deck = lattice_deck(periodic(1.0 / 7.0));
  deck.replace(deck.find("bond/types 1"), 12, "bond/types 2");
  deck.insert(deck.find("create_bonds"), "bond_coeff 2 1.0 " + num(1.0 / 7.0) + "\n");
  s.cmd(deck);
  s.cmd("region right block 4 INF INF INF INF INF\ngroup right region right\n"
        "set group right bond 2");
  vibrate(s, 0.01);
  const auto t = estimate(s);
  const double dt = 0.5 * t.dt;
  const Drift d = run_nve(s, dt, 20000, 1000);
  std::printf("stiffness contrast 1e4: critical dt %.5g, run at %.5g: 2e4 steps, block-average "
              "energy within %.2e; reported energy within %.2e\n",
              t.dt, dt, d.max_dev, d.spread);
  EXPECT_LT(d.max_dev, 1e-3);
}

// at 0.9 of the estimate an undamped run stays bounded for 1e5 steps; at
// 1.05 it diverges (the estimate is sharp: the lattice's own critical
// step lies between); 1.5x is the deck test stability_guard_warns
TEST(Stability, NinetyPercentOfTheEstimateStaysBounded)
{
  LammpsSession s;
  s.cmd(lattice_deck(periodic(1.0 / 7.0)));
  vibrate(s, 0.01);
  const auto t = estimate(s);
  const Drift d = run_nve(s, 0.9 * t.dt, 100000, 5000);
  std::printf("dt = 0.9 x %.5g: 1e5 undamped steps, block-average energy within %.2e, drift "
              "%.2e; reported energy within %.2e\n",
              t.dt, d.max_dev, d.drift, d.spread);
  EXPECT_LT(d.drift, 1e-3);
  EXPECT_LT(d.max_dev, 1e-3);
}

// sudden release: a panel stretched 1% in both directions, K_IC far below
// the pair K, so hundreds of bonds break at the first check. Damped, free
// edges: the account must keep the initial elastic energy.
TEST(Stability, SuddenReleaseClosesTheEnergyBalance)
{
  LammpsSession s;
  LatticeSpec spec = free_patch(20, 12);
  spec.bond_extra = "damp 0.05";
  s.cmd(lattice_deck(spec));
  s.cmd("run 0\n"
        "variable xs atom 1.01*x\nvariable ys atom 1.01*y\n"
        "set group all x v_xs\nset group all y v_ys\n"
        "fix break all brittle/break 1 kic 60\n"
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.002");
  account(s, 50);
  s.cmd("thermo_style custom step atoms f_break[2] f_break[3] c_E c_E[1] c_E[2] c_E[3] c_E[4] "
        "c_E[5]\nrun 0");
  const double e0 = energy(s);
  const double natoms = s.lmp->atom->natoms;
  s.cmd("run 1 pre no post no\nvariable broke equal f_break[3]");
  const double first_check = s.equal_variable("broke");
  double worst = std::fabs(energy(s) - e0) / e0;
  for (int block = 0; block < 40; block++) {
    s.cmd("run 50 pre no post no");
    worst = std::max(worst, std::fabs(energy(s) - e0) / e0);
  }
  s.cmd("variable broken equal f_break[2]\nvariable released equal c_E[5]\n"
        "variable damped equal c_E[4]");
  std::printf("sudden release: %.0f bonds broken in the first check (%.0f at the end), released "
              "%.4g, damped %.4g of E0 = %.4g; max |balance - E0|/E0 = %.2e; atoms %.0f of "
              "%.0f\n",
              first_check, s.equal_variable("broken"), s.equal_variable("released"),
              s.equal_variable("damped"), e0, worst, (double) s.lmp->atom->natoms, natoms);
  // the account continues across a restart: dissipated and released energy
  // are kept by the bond style and the fix
  const double damped = s.equal_variable("damped"), released = s.equal_variable("released");
  s.cmd("write_restart release_test.restart\nclear\nread_restart release_test.restart\n"
        "fix break all brittle/break 1 kic 60\nfix nve all nve/sphere disc\n"
        "fix 2d all enforce2d\ncompute E all brittle/energy\n"
        "thermo_style custom step c_E c_E[4] c_E[5]\nrun 0\n"
        "variable released equal c_E[5]\nvariable damped equal c_E[4]");
  std::remove("release_test.restart");
  std::printf("after restart: damped %.10g (was %.10g), released %.10g (was %.10g)\n",
              s.equal_variable("damped"), damped, s.equal_variable("released"), released);
  EXPECT_EQ(s.equal_variable("damped"), damped);
  EXPECT_EQ(s.equal_variable("released"), released);
  EXPECT_GT(first_check, 200.0);
  EXPECT_TRUE(std::isfinite(energy(s)));
  EXPECT_EQ((double) s.lmp->atom->natoms, natoms);
  EXPECT_LT(worst, 0.01);
}

// the tension panel (examples/tension-panel, L/d 11) pulled by its
// displacement-controlled edges until it breaks through: the boundaries'
// work equals bond + kinetic + damped + released energy
TEST(Stability, PulledPanelBalancesTheBoundaryWork)
{
  LammpsSession s;
  s.cmd("variable Ld index 11\nvariable transits index 10\nvariable scene index mt");
  s.lmp->input->file(BRITTLE_SOURCE_DIR "/examples/tension-panel/in.panel");
  const double balance = s.equal_variable("balance");
  s.cmd("variable work equal c_E[6]");    // the deck's W is its loaded width
  std::printf("pulled panel: boundary work %.6g, balance error %.2e of it, broken through %g\n",
              s.equal_variable("work"), balance, s.equal_variable("through"));
  EXPECT_EQ(s.equal_variable("through"), 1.0);
  EXPECT_LT(std::fabs(balance), 0.01);
}

// a cracked body turned by 400 degrees about an outside point (a rotation
// and a translation of its centre) by prescribed rigid motion: no stress,
// no rupture
TEST(Stability, LargeRigidRotationOfACrackedBody)
{
  LammpsSession s;
  LatticeSpec spec = free_patch(10, 6);
  s.cmd(lattice_deck(spec));
  s.cmd("run 0\nbrittle/crack 2.2 2.9 7.7 3.3");
  s.cmd("fix break all brittle/break 10 kic 1.0\n"
        "variable broken equal f_break[2]\nthermo_style custom step ebond f_break[2] f_break[4]\n"
        "run 0");
  const double cracked = s.equal_variable("broken");
  const double period = 2.0;    // time for one turn
  const int nsteps = (int) std::lround(400.0 / 360.0 * period / 0.001);
  s.cmd("timestep 0.001\nfix spin all move rotate -6.0 -4.0 0 0 0 1 " + num(period) +
        "\nrun " + std::to_string(nsteps));
  double fmax = 0.0, tmax = 0.0;
  for (int i = 0; i < s.lmp->atom->nlocal; i++) {
    fmax = std::max({fmax, std::fabs(s.lmp->atom->f[i][0]), std::fabs(s.lmp->atom->f[i][1])});
    tmax = std::max(tmax, std::fabs(s.lmp->atom->torque[i][2]));
  }
  s.cmd("variable kmax equal f_break[4]");
  std::printf("cracked body (%.0f broken bonds) turned 400 deg about an outside point: max |f| "
              "= %.2e, max |torque| = %.2e (kn d = 6.7e3), ebond = %.2e, max K/K_IC = %.2e, "
              "broken %.0f\n",
              cracked, fmax, tmax, s.thermo("ebond"), s.equal_variable("kmax"),
              s.equal_variable("broken"));
  EXPECT_GT(cracked, 3.0);
  EXPECT_EQ(s.equal_variable("broken"), cracked);
  EXPECT_LT(fmax, 1e-7);
  EXPECT_LT(tmax, 1e-7);
  EXPECT_LT(s.equal_variable("kmax"), 1e-8);
}

// a disk of the top edge whose four bonds are cut flies off: its bonds leave the topology
// once the crack has opened, it keeps its velocity and spin exactly, and
// no atom or bond atom is lost
TEST(Stability, FreeFragmentFliesOff)
{
  LammpsSession s;
  LatticeSpec spec = free_patch(8, 5);
  s.cmd(lattice_deck(spec));
  s.cmd("run 0");
  // the top-row disk at (4, 5 sqrt3), cut out by a hexagon of radius 0.55
  const double cx = 4.0, cy = 5.0 * std::sqrt(3.0);
  s.cmd("region core sphere " + num(cx) + " " + num(cy) + " 0 0.1 units box\n"
        "group core region core");
  for (int k = 0; k < 6; k++) {
    const double a = PI / 6 + k * PI / 3, b = a + PI / 3, r = 0.55;
    s.cmd("brittle/crack " + num(cx + r * std::cos(a)) + " " + num(cy + r * std::sin(a)) + " " +
          num(cx + r * std::cos(b)) + " " + num(cy + r * std::sin(b)));
  }
  s.cmd("fix break all brittle/break 1 kic 1.0\n"
        "velocity core set 0.0 40.0 0 units box\nset group core omega 0 0 5.0\n"
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.001\n"
        "variable broken equal f_break[2]\n"
        "thermo_style custom step atoms bonds f_break[2]\nthermo 100\nrun 0");
  const double broken0 = s.equal_variable("broken");
  const double bonds0 = (double) s.lmp->atom->nbonds;
  s.cmd("run 2000");    // 80 d upwards
  // the fragment's state
  double vx = 0, vy = 0, w = 0, fx = 0, y = 0;
  int found = 0;
  for (int i = 0; i < s.lmp->atom->nlocal; i++)
    if (s.lmp->atom->mask[i] & s.lmp->group->bitmask[s.lmp->group->find("core")]) {
      vx = s.lmp->atom->v[i][0];
      vy = s.lmp->atom->v[i][1];
      w = s.lmp->atom->omega[i][2];
      fx = std::fabs(s.lmp->atom->f[i][0]) + std::fabs(s.lmp->atom->f[i][1]) +
          std::fabs(s.lmp->atom->torque[i][2]);
      y = s.lmp->atom->x[i][1];
      found++;
    }
  std::printf("free fragment: %.0f bonds cut, y = %.3f after 2000 steps, v = (%.15g, %.15g), "
              "spin %.15g, |f|+|torque| = %.2e; bonds %.0f -> %lld, broken count %.0f\n",
              broken0, y, vx, vy, w, fx, bonds0, (long long) s.lmp->atom->nbonds,
              s.equal_variable("broken"));
  ASSERT_EQ(found, 1);
  EXPECT_EQ(broken0, 4.0);
  EXPECT_GT(y, 80.0);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(vy, 40.0);
  EXPECT_EQ(w, 5.0);
  EXPECT_EQ(fx, 0.0);
  EXPECT_EQ((double) s.lmp->atom->nbonds, bonds0 - 4.0);    // dropped from the topology
  EXPECT_EQ(s.equal_variable("broken"), 4.0);               // and still counted as broken
}

// 1e6 undamped steps of a small system at the guarded time step
TEST(Stability, LongRunHasBoundedDrift)
{
  LammpsSession s;
  LatticeSpec spec;
  spec.nx = 4;
  spec.ny = 2;
  s.cmd(lattice_deck(spec));
  vibrate(s, 0.01);
  const auto t = estimate(s);
  const Drift d = run_nve(s, 0.5 * t.dt, 1000000, 50000);
  std::printf("long run: 1e6 steps at 0.5 x %.5g, %lld disks: block-average energy within "
              "%.2e, drift %.2e; reported energy within %.2e\n",
              t.dt, (long long) s.lmp->atom->natoms, d.max_dev, d.drift, d.spread);
  EXPECT_LT(d.drift, 1e-3);
  EXPECT_LT(d.max_dev, 1e-3);
}
