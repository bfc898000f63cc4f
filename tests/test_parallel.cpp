// Two MPI ranks give the trajectory of one, and a restart file written by
// two ranks continues on one. Run with mpirun -np 2.
#include "lammps_session.h"

#include "atom.h"
#include "brittle_state.h"
#include "domain.h"
#include "input.h"
#include "lammps.h"

#include <algorithm>
#include <utility>


#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <functional>

namespace {
const int N = 2000;

void start_scene(LammpsSession &s)
{
  LatticeSpec spec;
  spec.nx = 12;
  spec.ny = 8;
  spec.bond_extra = "damp 0.01";
  s.cmd(lattice_deck(spec));
  s.cmd("run 0");
  s.cmd("displace_atoms all random 0.02 0.02 0 31 units box\n"
        "velocity all create 0.5 4 mom no rot no\n"
        "set group all omega 0 0 2.0\n"
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.0005");
}

// every broken (atom, partner) copy of the state, by atom IDs, on every rank
std::vector<std::pair<long, long>> broken_copies(LammpsSession &s)
{
  LAMMPS_NS::BrittleState state;
  std::vector<long> mine;
  if (state.bind(s.lmp))
    for (int i = 0; i < s.lmp->atom->nlocal; i++)
      for (int k = 0; k < state.nslots; k++)
        if (state.partner(i, k) && (state.flags(i, k) & LAMMPS_NS::BrittleState::BROKEN)) {
          mine.push_back(s.lmp->atom->tag[i]);
          mine.push_back(state.partner(i, k));
        }
  int n = (int) mine.size(), nprocs;
  MPI_Comm_size(s.lmp->world, &nprocs);
  std::vector<int> sizes(nprocs), offsets(nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, s.lmp->world);
  for (int p = 1; p < nprocs; p++) offsets[p] = offsets[p - 1] + sizes[p - 1];
  std::vector<long> all(offsets.back() + sizes.back());
  MPI_Allgatherv(mine.data(), n, MPI_LONG, all.data(), sizes.data(), offsets.data(), MPI_LONG,
                 s.lmp->world);
  std::vector<std::pair<long, long>> out;
  for (size_t k = 0; k < all.size(); k += 2) out.emplace_back(all[k], all[k + 1]);
  std::sort(out.begin(), out.end());
  return out;
}

// the middle-crack tension panel at L/d = 11, loaded until it breaks through
void run_panel(LammpsSession &s)
{
  s.cmd("variable Ld index 11\nvariable transits index 10\nvariable scene index mt");
  s.lmp->input->file(BRITTLE_SOURCE_DIR "/examples/tension-panel/in.panel");
}

int rank()
{
  int r;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int nranks()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// the unsplit run: a scene set up by start, run N steps on the ranks of comm
Snapshot straight_run(void (*start)(LammpsSession &), MPI_Comm comm = MPI_COMM_WORLD)
{
  LammpsSession s(comm);
  start(s);
  s.cmd("run " + std::to_string(N));
  return snapshot(s);
}

// run on rank 0 alone, share the answer with every rank
double on_rank0(const std::function<double()> &work)
{
  double v = 0.0;
  if (rank() == 0) v = work();
  MPI_Bcast(&v, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return v;
}
}    // namespace

TEST(Parallel, TwoRanksGiveTheTrajectoryOfOne)
{
  ASSERT_GE(nranks(), 2) << "run this test with mpirun -np 2";
  const Snapshot many = straight_run(start_scene);
  const double diff = on_rank0([&] {
    LammpsSession s(MPI_COMM_SELF);
    start_scene(s);
    s.cmd("run " + std::to_string(N));
    return difference(many, snapshot(s)).max();
  });
  if (rank() == 0)
    std::printf("%d ranks vs 1 rank, 192 disks, %d damped steps: max difference of x, v, omega, "
                "theta = %.3e\n",
                nranks(), N, diff);
  EXPECT_LT(diff, 1e-10);
}

TEST(Parallel, RestartFromTwoRanksContinuesOnOne)
{
  const std::string file = "parallel_test.restart";
  {
    LammpsSession s(MPI_COMM_WORLD);
    start_scene(s);
    s.cmd("run " + std::to_string(N / 2) + "\nwrite_restart " + file);
  }
  // the file carries the last step's forces (fix brittle/continue): the
  // damped run continues as the unsplit one, not as a run split in two
  const double diff = on_rank0([&] {
    const Snapshot straight = straight_run(start_scene, MPI_COMM_SELF);
    LammpsSession s(MPI_COMM_SELF);
    s.cmd("dimension 2\nread_restart " + file +
          "\nfix nve all nve/sphere disc\nfix 2d all enforce2d\nrun " + std::to_string(N / 2));
    std::remove(file.c_str());
    return difference(straight, snapshot(s)).max();
  });
  if (rank() == 0)
    std::printf("restart written by %d ranks, continued on 1: max difference %.3e\n", nranks(),
                diff);
  EXPECT_LT(diff, 1e-10);
}

// A patch drifting across the subdomain boundary, not re-neighbored during
// the run, so that write_restart and write_data move atoms to the other
// rank before they write: the last step's forces must move with them
// (atom->f does not), or the continued damped run starts from other
// atoms' forces.
namespace {
const char *DRIFT_MOTION = "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.0005\n"
                           "neigh_modify every 100000 delay 0 check no";
void start_drift(LammpsSession &s)
{
  LatticeSpec spec = free_patch(12, 4);
  spec.bond_extra = "damp 0.05";
  s.cmd("processors * 1 1\n" + lattice_deck(spec) + "run 0");
  s.cmd("displace_atoms all random 0.02 0.02 0 31 units box\n"
        "velocity all create 0.5 4 mom no rot no\n"
        "velocity all set 0.8 NULL NULL sum yes\n");
  s.cmd(DRIFT_MOTION);
}
}    // namespace

TEST(Parallel, ForcesFollowTheAtomsToTheFile)
{
  ASSERT_GE(nranks(), 2) << "run this test with mpirun -np 2";
  const Snapshot straight = straight_run(start_drift);
  const std::string restart = "parallel_drift.restart", data = "parallel_drift.data";
  Snapshot restarted, from_data;
  double crossed = 0.0;
  {
    LammpsSession s(MPI_COMM_WORLD);
    start_drift(s);
    s.cmd("run " + std::to_string(N / 2));
    // owned atoms outside their rank's subdomain: write_restart moves them
    const LAMMPS_NS::Domain *domain = s.lmp->domain;
    double outside = 0.0;
    for (int i = 0; i < s.lmp->atom->nlocal; i++) {
      const double x = s.lmp->atom->x[i][0];
      outside += x < domain->sublo[0] || x >= domain->subhi[0];
    }
    MPI_Allreduce(&outside, &crossed, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    s.cmd("write_restart " + restart + "\nwrite_data " + data);
  }
  {
    LammpsSession s(MPI_COMM_WORLD);
    s.cmd("dimension 2\nprocessors * 1 1\nread_restart " + restart);
    s.cmd(DRIFT_MOTION);
    s.cmd("run " + std::to_string(N / 2));
    restarted = snapshot(s);
  }
  {
    LammpsSession s(MPI_COMM_WORLD);
    s.cmd("units lj\ndimension 2\nboundary s s p\natom_style hybrid sphere bond\nnewton on off\n"
          "comm_modify vel yes\nprocessors * 1 1\nbond_style brittle\npair_style zero 1.5\n"
          "read_data " + data + " fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS\n"
          "special_bonds lj 0 1 1 coul 0 1 1");
    s.cmd(DRIFT_MOTION);
    s.cmd("run " + std::to_string(N / 2));
    from_data = snapshot(s);
  }
  if (rank() == 0) {
    std::remove(restart.c_str());
    std::remove(data.c_str());
    std::printf("drifting patch, %g atoms in another rank's subdomain at the split; "
                "continued from restart: %.3e, from data file: %.3e\n",
                crossed, difference(straight, restarted).max(), difference(straight, from_data).max());
  }
  EXPECT_GT(crossed, 0.0) << "the scene must move atoms to the other rank";
  EXPECT_LT(difference(straight, restarted).max(), 1e-10);
  EXPECT_LT(difference(straight, from_data).max(), 1e-10);
}

TEST(Parallel, CracksGrowTheSameOnTwoRanksAsOnOne)
{
  std::vector<std::pair<long, long>> many;
  double value_many;
  {
    LammpsSession s(MPI_COMM_WORLD);
    run_panel(s);
    many = broken_copies(s);
    value_many = s.equal_variable("value");
  }
  // a bond seen by two ranks is broken on both: its two copies are flagged
  size_t unpaired = 0;
  for (const auto &p : many)
    unpaired += !std::binary_search(many.begin(), many.end(), std::make_pair(p.second, p.first));
  const double mismatch = on_rank0([&] {
    LammpsSession s(MPI_COMM_SELF);
    run_panel(s);
    const auto one = broken_copies(s);
    if (rank() == 0)
      std::printf("cracked panel: %zu broken bond copies on %d ranks, %zu on 1 rank, "
                  "%zu unpaired copies; Sigma_max sqrt(L) %.6f vs %.6f\n",
                  many.size(), nranks(), one.size(), unpaired, value_many,
                  s.equal_variable("value"));
    return (one == many) ? std::fabs(s.equal_variable("value") - value_many) : 1e300;
  });
  EXPECT_GT(many.size(), 20u);
  EXPECT_EQ(unpaired, 0u);
  EXPECT_LT(mismatch, 1e-9) << "different broken sets or peak loads";
}

// a pre-crack across a periodic boundary (issue 13, item 4): the two owned
// copies of every cut bond agree, on 1 and 2 ranks, and with no external
// force the momentum stays zero
namespace {
struct PeriodicCrack {
  std::vector<std::pair<long, long>> broken;
  size_t unpaired;
  double momentum;
};

PeriodicCrack periodic_crack(MPI_Comm comm)
{
  LammpsSession s(comm);
  LatticeSpec spec;
  spec.nx = 8;
  spec.ny = 6;
  spec.boundary = "p s p";
  spec.bond_extra = "damp 0.05";
  s.cmd(lattice_deck(spec));
  s.cmd("run 0\nbrittle/crack -3 5.1 3 5.1\n"
        "velocity all create 0.01 4 mom yes rot no loop geom\n"
        "fix nve all nve/sphere disc\nfix 2d all enforce2d\ntimestep 0.001\n"
        "fix break all brittle/break 1 kic 100\nrun 1000");
  PeriodicCrack out;
  out.broken = broken_copies(s);
  out.unpaired = 0;
  for (const auto &p : out.broken)
    out.unpaired +=
        !std::binary_search(out.broken.begin(), out.broken.end(), std::make_pair(p.second, p.first));
  const std::vector<double> v = s.gather("v", 3);
  double px = 0.0, py = 0.0;
  for (size_t k = 0; k < v.size(); k += 3) px += v[k], py += v[k + 1];    // m = 1
  out.momentum = std::hypot(px, py);
  return out;
}
}    // namespace

TEST(Parallel, PrecrackAcrossAPeriodicBoundaryCutsBothCopies)
{
  const PeriodicCrack many = periodic_crack(MPI_COMM_WORLD);
  const double mismatch = on_rank0([&] {
    const PeriodicCrack one = periodic_crack(MPI_COMM_SELF);
    std::printf("periodic pre-crack: %zu broken copies on %d ranks (%zu unpaired, momentum "
                "%.2e after 1000 steps), %zu on 1 rank (%zu unpaired, momentum %.2e)\n",
                many.broken.size(), nranks(), many.unpaired, many.momentum, one.broken.size(),
                one.unpaired, one.momentum);
    // (atom IDs depend on the decomposition: compare counts)
    return (one.broken.size() != many.broken.size()) + 2.0 * (one.unpaired != 0) +
        4.0 * !(one.momentum < 1e-12);
  });
  EXPECT_EQ(many.broken.size(), 2u * 12u);    // the segment spans 6 of the 8 periodic columns
  EXPECT_EQ(many.unpaired, 0u);
  EXPECT_LT(many.momentum, 1e-12);
  EXPECT_EQ(mismatch, 0.0) << "1 rank: other bonds, unpaired copies or momentum";
}

// the double-edge-notch panel on a 1 x 2 processor grid: the sub-domain
// boundary lies on the crack line, so the crack runs along it, with the
// disks of the row below the line on the boundary itself
TEST(Parallel, CrackAlongTheSubdomainBoundaryBreaksTheSameBonds)
{
  auto run = [](LammpsSession &s) {
    s.cmd("processors 1 * 1\nvariable Ld index 11\nvariable transits index 10\n"
          "variable scene index dent");
    s.lmp->input->file(BRITTLE_SOURCE_DIR "/examples/tension-panel/in.panel");
  };
  std::vector<std::pair<long, long>> many;
  double value_many, gap = 0.0;
  {
    LammpsSession s(MPI_COMM_WORLD);
    run(s);
    many = broken_copies(s);
    value_many = s.equal_variable("value");
    // distance of the inner sub-domain boundary from the crack line
    double lo = s.lmp->domain->sublo[1], hi = s.lmp->domain->subhi[1];
    const double yc = s.equal_variable("yc");
    double mine = rank() == 0 ? std::fabs(hi - yc) : std::fabs(lo - yc), all;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    gap = all;
  }
  const double mismatch = on_rank0([&] {
    LammpsSession s(MPI_COMM_SELF);
    run(s);
    const auto one = broken_copies(s);
    std::printf("crack along the sub-domain boundary (%.3f d from the crack line): %zu broken "
                "bond copies on %d ranks, %zu on 1; Sigma_max sqrt(L) %.6f vs %.6f\n",
                gap, many.size(), nranks(), one.size(), value_many, s.equal_variable("value"));
    return (one == many) ? std::fabs(s.equal_variable("value") - value_many) : 1e300;
  });
  EXPECT_LT(gap, 0.5 * std::sqrt(3.0) / 2.0) << "the sub-domain boundary is not on the crack line";
  EXPECT_GT(many.size(), 20u);
  EXPECT_LT(mismatch, 1e-9) << "different broken sets or peak loads";
}
