// The counters and the lattice state under commands that change the
// topology or the atom IDs: two fracture fixes, delete_bonds (turned off
// or removed), delete_atoms + reset_atom_ids (issue 13, items 7 and 12).
#include "lammps_session.h"

#include "atom.h"
#include "brittle_state.h"
#include "lammps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace LAMMPS_NS;

namespace {
constexpr double PI = 3.14159265358979323846;

double value(LammpsSession &s, const std::string &expr)
{
  s.cmd("variable probe equal " + expr);
  return s.equal_variable("probe");
}

std::string number(double v)
{
  char text[32];
  snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// a periodic lattice pulled along x by eps after its reference state, with
// a fracture toughness just below what that strain gives: every bond along
// x breaks at the first check
void pulled_lattice(LammpsSession &s, int nfix)
{
  const double E = 1.0e4, nu = 1.0 / 7.0, eps = 1e-4;
  const double sigma = E / (1 - nu * nu) * eps;    // sigma_xx of uniaxial strain
  const std::string kic = number(0.999 * sigma * std::sqrt(PI / 2));
  s.cmd(lattice_deck(LatticeSpec()));
  s.cmd("run 0\nchange_box all x scale " + number(1 + eps) + " remap");
  for (int f = 0; f < nfix; f++)
    s.cmd("fix break" + std::to_string(f) + " all brittle/break 1 kic " + kic + " lattice_factor none");
  s.cmd("compute E all brittle/energy\nfix nve all nve/sphere disc\nfix 2d all enforce2d\n"
        "thermo_style custom step c_E[5]\ntimestep 0.0005\nrun 2");
}

// (intact bonds, turned-off bonds) from the topology, once each; one rank
std::pair<long, long> topology_counts(LammpsSession &s)
{
  long on = 0, off = 0;
  Atom *atom = s.lmp->atom;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) (atom->bond_type[i][m] > 0 ? on : off)++;
  return {on / 2, off / 2};    // newton_bond off: each bond on both atoms
}

// broken bonds still in the topology, once each; one rank
long broken_in_topology(LammpsSession &s)
{
  BrittleState state;
  state.bind(s.lmp);
  Atom *atom = s.lmp->atom;
  long n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int q = state.find(i, atom->bond_atom[i][m]);
      n += atom->bond_type[i][m] > 0 && q >= 0 && (state.flags(i, q) & BrittleState::BROKEN);
    }
  return n / 2;
}

// the patch with a pre-crack and motion, optionally with a corner deleted
// and the IDs compacted; returns (bond energy, kinetic energy, broken)
struct Outcome {
  double ebond, ke, broken, intact;
};
// a 10 x 6 periodic patch with a pre-crack along y = 5.1
void precracked_patch(LammpsSession &s)
{
  LatticeSpec spec;
  spec.nx = 10;
  spec.ny = 6;
  s.cmd(lattice_deck(spec));
  s.cmd("run 0\nbrittle/crack 1.2 5.1 7.3 5.1");
}

Outcome cracked_patch(bool delete_corner, bool reset_ids)
{
  LammpsSession s;
  precracked_patch(s);
  if (delete_corner)
    s.cmd("region corner block INF 2.5 INF 3.0 INF INF\ndelete_atoms region corner bond yes");
  if (reset_ids) s.cmd("reset_atom_ids");
  s.cmd("velocity all create 0.01 4 mom yes rot no loop geom\n"
        "fix break all brittle/break 1 kic 100\nfix nve all nve/sphere disc\n"
        "fix 2d all enforce2d\ntimestep 0.0005\nrun 500");
  return {s.thermo("ebond"), s.thermo("ke"), value(s, "f_break[2]"), value(s, "f_break[1]")};
}
}    // namespace

TEST(Bookkeeping, TwoFractureFixesCountEachRuptureOnce)
{
  LammpsSession one, two;
  pulled_lattice(one, 1);
  pulled_lattice(two, 2);
  const double broken = value(one, "f_break0[2]");
  const double released_one = value(one, "c_E[5]"), released_two = value(two, "c_E[5]");
  std::printf("one fix: %g broken, released %.10g; two fixes: %g and %g broken, released %.10g\n",
              broken, released_one, value(two, "f_break0[2]"), value(two, "f_break1[2]"),
              released_two);
  ASSERT_GT(broken, 0.0);
  ASSERT_GT(released_one, 0.0);
  EXPECT_EQ(value(two, "f_break0[2]"), broken);
  EXPECT_EQ(value(two, "f_break1[2]"), broken);
  EXPECT_NEAR(released_two, released_one, 1e-12 * released_one);
}

TEST(Bookkeeping, TurnedOffBondsAreNotCountedIntact)
{
  LammpsSession s;
  s.cmd(lattice_deck(LatticeSpec()));
  s.cmd("run 0\nregion left block INF 3 INF INF INF INF\ngroup left region left\n"
        "delete_bonds left multi\nfix break all brittle/break 1 kic 100\nrun 0");
  const auto counts = topology_counts(s);
  std::printf("delete_bonds multi: %ld bonds on, %ld turned off; the fix counts %g intact, %g broken\n",
              counts.first, counts.second, value(s, "f_break[1]"), value(s, "f_break[2]"));
  ASSERT_GT(counts.second, 0);
  EXPECT_EQ(value(s, "f_break[1]"), (double) counts.first);
  EXPECT_EQ(value(s, "f_break[2]"), 0.0);
}

TEST(Bookkeeping, RemovedBrokenBondsStayCountedBroken)
{
  LammpsSession s;
  s.cmd(lattice_deck(LatticeSpec()));
  s.cmd("run 0\nbrittle/crack 0.2 2.1 5.3 2.1\nfix break all brittle/break 1 kic 100\nrun 0");
  const double broken = value(s, "f_break[2]"), intact = value(s, "f_break[1]");
  // remove every bond among the disks near the crack, broken or not
  s.cmd("region band block INF INF 1.4 2.8 INF INF units box\ngroup band region band\n"
        "delete_bonds band multi remove\nrun 0");
  const auto counts = topology_counts(s);
  std::printf("brittle/crack cut %g bonds; after delete_bonds remove: %g broken, %g intact "
              "(%ld bonds left in the topology)\n",
              broken, value(s, "f_break[2]"), value(s, "f_break[1]"), counts.first);
  ASSERT_GT(broken, 0.0);
  EXPECT_EQ(value(s, "f_break[2]"), broken);
  EXPECT_LT(value(s, "f_break[1]"), intact);
  // intact: the bonds still in the topology less the broken ones among them
  EXPECT_EQ(value(s, "f_break[1]"), (double) (counts.first - broken_in_topology(s)));
}

TEST(Bookkeeping, ResetAtomIdsKeepsTheLatticeState)
{
  const Outcome gaps = cracked_patch(true, false), compact = cracked_patch(true, true);
  std::printf("after delete_atoms, 500 steps: ebond %.12g ke %.12g broken %g intact %g; after "
              "reset_atom_ids too: ebond %.12g ke %.12g broken %g intact %g\n",
              gaps.ebond, gaps.ke, gaps.broken, gaps.intact, compact.ebond, compact.ke,
              compact.broken, compact.intact);
  EXPECT_GT(gaps.broken, 0.0);
  EXPECT_EQ(compact.broken, gaps.broken);
  EXPECT_EQ(compact.intact, gaps.intact);
  EXPECT_NEAR(compact.ebond, gaps.ebond, 1e-9 * gaps.ebond);
  EXPECT_NEAR(compact.ke, gaps.ke, 1e-9 * gaps.ke);
}

// ruptures dropped from the topology (delete_bonds remove) keep their
// partner IDs in the state: after delete_atoms they still count once, and
// after reset_atom_ids every such slot names its partner's new ID, or
// GONE_PARTNER where the partner was deleted (one rank)
namespace {
struct DroppedSlots {
  double broken = 0.0;
  long dropped = 0, gone = 0, unpaired = 0;
};
DroppedSlots dropped_slots(LammpsSession &s)
{
  BrittleState state;
  state.bind(s.lmp);
  Atom *atom = s.lmp->atom;
  DroppedSlots out;
  out.broken = value(s, "f_break[2]");
  for (int i = 0; i < atom->nlocal; i++)
    for (int q = 0; q < state.nslots; q++) {
      if (!(state.flags(i, q) & BrittleState::DROPPED)) continue;
      const tagint p = state.partner(i, q);
      out.dropped++;
      if (p == BrittleState::GONE_PARTNER) {
        out.gone++;
        continue;
      }
      const int j = atom->map(p);
      const int r = j >= 0 ? state.find(j, atom->tag[i]) : -1;
      if (r < 0 || !(state.flags(j, r) & BrittleState::DROPPED)) out.unpaired++;
    }
  return out;
}

DroppedSlots after_deletions(bool reset_ids)
{
  LammpsSession s;
  precracked_patch(s);
  s.cmd("fix break all brittle/break 1 kic 100\nrun 0");
  const double cut = value(s, "f_break[2]");
  s.cmd("region band block INF INF 4.0 5.8 INF INF units box\ngroup band region band\n"
        "delete_bonds band multi remove\nrun 0");
  EXPECT_EQ(value(s, "f_break[2]"), cut);
  // the corner takes the lower ends of the crack's left half: their
  // partners above survive
  s.cmd("region corner block INF 4.0 INF 5.1 INF INF units box\n"
        "delete_atoms region corner bond yes");
  if (reset_ids) s.cmd("reset_atom_ids");
  s.cmd("run 0");
  DroppedSlots d = dropped_slots(s);
  std::printf("%s: %g cut, %g broken after the deletion; %ld dropped slots, %ld with a deleted "
              "partner, %ld without their partner's slot\n",
              reset_ids ? "delete_atoms + reset_atom_ids" : "delete_atoms", cut, d.broken, d.dropped,
              d.gone, d.unpaired);
  EXPECT_EQ(d.broken, cut);    // no rupture had both ends in the corner
  return d;
}
}    // namespace

TEST(Bookkeeping, DroppedRupturesFollowDeletionsAndNewIds)
{
  const DroppedSlots kept = after_deletions(false), renamed = after_deletions(true);
  EXPECT_GT(kept.gone, 0);
  EXPECT_EQ(kept.unpaired, 0);
  EXPECT_EQ(renamed.unpaired, 0);
  EXPECT_EQ(renamed.gone, kept.gone);
  EXPECT_EQ(renamed.dropped, kept.dropped);
}

// fix brittle/peak defined off a multiple of N, on a variable of a
// compute that is only current when asked for (pe): the first sample has it
TEST(Bookkeeping, FixPeakAsksForItsComputesOffAMultipleOfN)
{
  LammpsSession s;
  s.cmd(lattice_deck(LatticeSpec()));
  s.cmd("fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.0005\n"
        "velocity all create 0.01 4 loop geom\nthermo 100\nrun 5\n"
        "variable e equal pe\nfix p all brittle/peak 10 v_e\nrun 15");    // to step 20: sampled at 10 and 20
  std::printf("defined at step 5: peak %.12g at step %g, last %.12g\n", value(s, "f_p[2]"),
              value(s, "f_p[4]"), value(s, "f_p[1]"));
  EXPECT_NEAR(value(s, "f_p[1]"), value(s, "pe"), 1e-12 * std::fabs(value(s, "pe")));
  EXPECT_TRUE(value(s, "f_p[4]") == 10.0 || value(s, "f_p[4]") == 20.0);
}

// fix brittle/peak: the running peak of a variable, its step, the ratio
// of the last value to it, and the peak kept across a restart file
TEST(Bookkeeping, FixPeakFollowsTheRunningPeakAcrossARestart)
{
  LammpsSession s;
  s.cmd(lattice_deck(LatticeSpec()));
  s.cmd("fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.0005\n"
        "variable f equal sin(2*PI*step/400)\nfix p all brittle/peak 10 v_f\nrun 300");
  std::printf("after 300 steps: last %.12g peak %.12g ratio %.12g at step %g\n",
              value(s, "f_p[1]"), value(s, "f_p[2]"), value(s, "f_p[3]"), value(s, "f_p[4]"));
  EXPECT_NEAR(value(s, "f_p[1]"), -1.0, 1e-12);
  EXPECT_NEAR(value(s, "f_p[2]"), 1.0, 1e-12);
  EXPECT_NEAR(value(s, "f_p[3]"), -1.0, 1e-12);
  EXPECT_EQ(value(s, "f_p[4]"), 100.0);
  s.cmd("write_restart peak_test.restart\nclear\ndimension 2\nread_restart peak_test.restart\n"
        "fix nve all nve/sphere disc\nvariable f equal 0.5\nfix p all brittle/peak 10 v_f\nrun 10");
  std::remove("peak_test.restart");
  EXPECT_NEAR(value(s, "f_p[2]"), 1.0, 1e-12);
  EXPECT_EQ(value(s, "f_p[4]"), 100.0);
  EXPECT_NEAR(value(s, "f_p[3]"), 0.5, 1e-12);
}
