// Test helpers: a LAMMPS instance with the BRITTLE-DEM styles, and decks
// for small disk lattices.
#ifndef BRITTLE_TEST_LAMMPS_SESSION_H
#define BRITTLE_TEST_LAMMPS_SESSION_H

#include <mpi.h>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;
}

class LammpsSession {
 public:
  explicit LammpsSession(MPI_Comm comm = MPI_COMM_WORLD);
  ~LammpsSession();
  LammpsSession(const LammpsSession &) = delete;
  LammpsSession &operator=(const LammpsSession &) = delete;

  void cmd(const std::string &lines);    // one or more commands, one per line
  double thermo(const char *keyword);
  double equal_variable(const char *name);
  // per-atom property ("x", "v", "omega", "torque", "f"), ordered by atom ID, on every rank
  std::vector<double> gather(const char *name, int count);
  std::vector<double> gather_theta();
  LAMMPS_NS::LAMMPS *lmp;
};

// the dynamic state of every atom, ordered by atom ID
struct Snapshot {
  std::vector<double> x, v, omega, theta;
  double lx = 0.0, ly = 0.0;    // periodic lengths, for image-free comparison
};
Snapshot snapshot(LammpsSession &s);

// largest differences of two snapshots (positions up to periodic images)
struct SnapshotDifference {
  double x, v, omega, theta;
  double max() const;
};
SnapshotDifference difference(const Snapshot &a, const Snapshot &b);

struct LatticeSpec {
  int nx = 6, ny = 4;           // cells of the rectangular hex cell
  double phi = 0.0;             // lattice angle: 0 or pi/6
  std::string boundary = "p p p";
  double E = 1.0e4, nu = 1.0 / 7.0;
  std::string bond_extra;       // extra bond_coeff keywords, e.g. "damp 0.01"
  double margin = 0.0;          // empty space around a free patch, in lattice units
};

// a patch with free edges (shrink-wrapped), nx by ny cells
LatticeSpec free_patch(int nx, int ny);

// commands that build a bonded hexagonal disk lattice (d = 1, m = 1) in lj units
std::string lattice_deck(const LatticeSpec &spec);

#endif
