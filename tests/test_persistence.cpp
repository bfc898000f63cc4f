// Nothing is lost across restart files, data files and "clear": the
// trajectory continues as if the run had never stopped.
#include "lammps_session.h"


#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>

namespace {
const char *MOTION = "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.0005";

// a lattice set in motion, with rotations and a pre-strain; face: with a
// 30-degree pre-crack whose faces are frictionless face contacts, which the
// random motion closes and opens
void start_scene(LammpsSession &s, bool damped, bool face = false)
{
  LatticeSpec spec;
  if (damped) spec.bond_extra = "damp 0.01";
  s.cmd(lattice_deck(spec));
  s.cmd("run 0");    // reference state
  if (face) s.cmd("brittle/crack 0.6 1.2 4.6 3.5094 contact face");
  s.cmd("displace_atoms all random 0.02 0.02 0 31 units box\n"
        "velocity all create 0.5 4 mom no rot no\n"
        "set group all omega 0 0 2.0");
  s.cmd(MOTION);
}

void compare(const Snapshot &a, const Snapshot &b, const char *what, double tol)
{
  const SnapshotDifference d = difference(a, b);
  const double dx = d.x, dv = d.v, dw = d.omega, dth = d.theta;
  std::printf("%s: max |dx| %.2e |dv| %.2e |domega| %.2e |dtheta| %.2e\n", what, dx, dv, dw, dth);
  EXPECT_LT(dx, tol);
  EXPECT_LT(dv, 1e3 * tol);
  EXPECT_LT(dw, 1e3 * tol);
  EXPECT_LT(dth, tol);
}

const int N = 2000;

Snapshot straight_run(bool damped, bool face = false)
{
  LammpsSession s;
  start_scene(s, damped, face);
  s.cmd("run " + std::to_string(N));
  return snapshot(s);
}

// With damping, forces depend on velocities: a new run's setup evaluates
// them with full-step velocities where the running integrator uses
// half-step ones (as for LAMMPS's granular pair styles), so a damped run
// split in two differs from the unsplit one. Restart and data files carry
// the last step's forces (fix brittle/continue), so a run continued from
// either follows the unsplit run; the split run shows that the comparison
// can tell.
Snapshot split_run()
{
  LammpsSession s;
  start_scene(s, true);
  s.cmd("run " + std::to_string(N / 2));
  s.cmd("run " + std::to_string(N / 2));
  return snapshot(s);
}

Snapshot restarted_run(bool damped, bool face = false)
{
  const std::string file = "persistence_test.restart";
  LammpsSession s;
  start_scene(s, damped, face);
  s.cmd("run " + std::to_string(N / 2) + "\nwrite_restart " + file + "\nclear");
  s.cmd("dimension 2\nread_restart " + file);
  s.cmd(MOTION);
  s.cmd("run " + std::to_string(N / 2));
  std::remove(file.c_str());
  return snapshot(s);
}

Snapshot data_file_run(bool damped, bool face = false, const std::string &before = "")
{
  const std::string file = "persistence_test.data";
  LammpsSession s;
  start_scene(s, damped, face);
  s.cmd("run " + std::to_string(N / 2) + "\nwrite_data " + file + "\nclear");
  s.cmd("units lj\ndimension 2\nboundary p p p\natom_style hybrid sphere bond\n"
        "newton on off\ncomm_modify vel yes\n"
        "bond_style brittle\npair_style zero 1.5\n"
        "read_data " + file + " fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS\n"
        "special_bonds lj 0 1 1 coul 0 1 1");
  s.cmd(MOTION);
  if (!before.empty()) s.cmd(before);
  s.cmd("run " + std::to_string(N / 2));
  std::remove(file.c_str());
  return snapshot(s);
}
}    // namespace

TEST(Persistence, RestartRoundTripContinuesTheTrajectory)
{
  compare(straight_run(false), restarted_run(false), "undamped, N vs N/2 + restart + N/2", 1e-10);
  const Snapshot damped = straight_run(true);
  EXPECT_GT(difference(damped, split_run()).x, 1e-10) << "a damped run split in two differs";
  compare(damped, restarted_run(true), "damped, N vs N/2 + restart + N/2", 1e-10);
}

TEST(Persistence, DataFileRoundTripContinuesTheTrajectory)
{
  compare(straight_run(false), data_file_run(false), "undamped, N vs N/2 + data file + N/2",
          1e-10);
  const Snapshot damped = straight_run(true);
  compare(damped, data_file_run(true), "damped, N vs N/2 + data file + N/2", 1e-10);
  // a run of no steps between keeps the file's forces for the next run
  compare(damped, data_file_run(true, false, "run 0"), "damped, N vs N/2 + data file + run 0 + N/2",
          1e-10);
}

// (a data file of this scene was refused while the state was written as one
// row per atom: its face flags made rows longer than read_data's 255
// characters; the BRITTLE_BONDS section has no such limit)
TEST(Persistence, FaceContactsSurviveRestartAndDataFile)
{
  const Snapshot straight = straight_run(false, true);
  const Snapshot plain = straight_run(false, false);
  // the face contacts act (the trajectory is not that of the intact lattice)
  EXPECT_GT(difference(straight, plain).x, 1e-6);
  compare(straight, restarted_run(false, true), "face crack, N vs N/2 + restart + N/2", 1e-10);
  compare(straight, data_file_run(false, true), "face crack, N vs N/2 + data file + N/2", 1e-10);
}

// A restart or data file's forces belong to the state it was written with:
// moved after read_restart or read_data, the disks start from forces
// computed at setup, as in the same run that moved them without a file
// (the restart's first format knew its step only, and put them back).
namespace {
// (displace_atoms refuses to run while a restart's per-atom data wait for their fix)
const char *NUDGE = "variable nudge equal x[7]+0.001\nset atom 7 x ${nudge}";
const char *DATA_READ = "units lj\ndimension 2\nboundary p p p\natom_style hybrid sphere bond\n"
                        "newton on off\ncomm_modify vel yes\nbond_style brittle\npair_style zero 1.5\n"
                        "read_data persistence_nudge.data fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS\n"
                        "special_bonds lj 0 1 1 coul 0 1 1";
}    // namespace

TEST(Persistence, ForcesOfAnotherStateAreNotPutBack)
{
  Snapshot nudged, restarted, from_data;
  {
    LammpsSession s;
    start_scene(s, false);
    s.cmd("run " + std::to_string(N / 2) + "\n" + NUDGE + "\nrun " + std::to_string(N / 2));
    nudged = snapshot(s);
  }
  {
    LammpsSession s;
    start_scene(s, false);
    s.cmd("run " + std::to_string(N / 2) +
          "\nwrite_restart persistence_nudge.restart\nwrite_data persistence_nudge.data\nclear");
    s.cmd("dimension 2\nread_restart persistence_nudge.restart\n" + std::string(NUDGE));
    s.cmd(MOTION);
    s.cmd("run " + std::to_string(N / 2));
    restarted = snapshot(s);
  }
  {
    LammpsSession s;
    s.cmd(DATA_READ);
    s.cmd(std::string(NUDGE) + "\n" + MOTION + "\nrun " + std::to_string(N / 2));
    from_data = snapshot(s);
  }
  std::remove("persistence_nudge.restart");
  std::remove("persistence_nudge.data");
  compare(nudged, restarted, "undamped, N/2 + nudge + N/2 vs N/2 + restart + nudge + N/2", 1e-10);
  compare(nudged, from_data, "undamped, N/2 + nudge + N/2 vs N/2 + data file + nudge + N/2", 1e-10);
}

// the documented route to a data file of atoms and bonds only (issue 13,
// item 13): read_data cannot skip a BRITTLE_BONDS section, write_data nofix
// leaves it out; the bonds are then intact and take a new reference state
TEST(Persistence, DataFileWithoutTheStateKeepsAtomsAndBonds)
{
  const std::string file = "persistence_nofix.data";
  LammpsSession s;
  start_scene(s, false);
  s.cmd("brittle/crack 0.2 2.1 5.3 2.1\nrun 10\nwrite_data " + file + " nofix\nclear");
  s.cmd("units lj\ndimension 2\nboundary p p p\natom_style hybrid sphere bond\n"
        "newton on off\ncomm_modify vel yes\npair_style zero 1.5\nbond_style brittle\n"
        "read_data " + file + "\nspecial_bonds lj 0 1 1 coul 0 1 1\n"
        "fix break all brittle/break 1 kic 100\nrun 0");
  std::remove(file.c_str());
  s.cmd("variable nb equal f_break[1]\nvariable nbroken equal f_break[2]");
  std::printf("data file written with nofix: %g intact bonds, %g broken\n", s.equal_variable("nb"),
              s.equal_variable("nbroken"));
  EXPECT_EQ(s.equal_variable("nb"), 3.0 * 6 * 4 * 2);    // 48 disks, 3 bonds each, periodic
  EXPECT_EQ(s.equal_variable("nbroken"), 0.0);
  EXPECT_LT(std::fabs(s.thermo("ebond")), 1e-20) << "a new reference state: no strain";
}

TEST(Persistence, StylesSurviveClear)
{
  LammpsSession s;
  start_scene(s, true);
  s.cmd("clear");
  start_scene(s, true);    // bond_style brittle again, after clear
  s.cmd("run 10");
  EXPECT_GT(s.thermo("ebond"), 0.0);
}
