/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: internal fix that makes a restart a continuation. Velocity
   Verlet starts each step with a half kick by the forces of the step
   before; a run read from a restart file would use forces recomputed at
   setup instead, which differ where a bond broke at the checkpointed step
   (the straight run still used its intact force) and wherever damping acts
   (setup sees full-step velocities, the straight run half-step ones). This
   fix writes every atom's force and torque to restart files and, at the
   setup of the first run after read_restart at the same step, puts them
   back: the run then continues bit for bit. Created by bond brittle after
   the user's fixes, so its setup runs last.
   Data files carry the same forces (fix BRITTLE_STATE's section, with the
   digest of the state they belong to): after read_data they are put back
   at the setup of the first run that finds that digest. Between runs the
   forces are kept per atom at the end of each run, so they follow the
   atoms through the exchange that write_restart and write_data make.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(BRITTLE/CONTINUE,FixBrittleContinue);
// clang-format on
#else

#ifndef LMP_FIX_BRITTLE_CONTINUE_H
#define LMP_FIX_BRITTLE_CONTINUE_H

#include "fix.h"

#include <cstdint>

namespace LAMMPS_NS {

class FixBrittleContinue : public Fix {
 public:
  static constexpr const char *FIX_ID = "BRITTLE_CONTINUE";
  static constexpr int NVALUES = 6;    // fx fy fz tx ty tz

  FixBrittleContinue(class LAMMPS *, int, char **);
  ~FixBrittleContinue() override;
  int setmask() override;
  void setup(int) override;
  void post_run() override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return NVALUES + 1; }
  int maxsize_restart() override { return NVALUES + 1; }

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  // the setup of this run will put back the checkpointed forces: the fixes
  // that book reactions keep theirs from the restart file instead of
  // reading them from the setup's forces
  static bool continues_restart(class LAMMPS *);

  // (on every rank) whether the forces kept at the end of the last run, or
  // read from a restart file and not yet used, belong to the present state:
  // no command has moved anything since
  bool forces_current() const;
  // owned atom i's forces and torque: at the end of the last run, or read
  // from a restart or data file
  const double *forces_of(int i) const { return saved[i]; }
  // (on every rank) a digest of positions, velocities and spins,
  // independent of the atoms' order and ranks, and of the wrap into a
  // periodic box that write_restart and write_data make before they write
  uint64_t digest() const;
  // a data file's forces: set each owned atom's, then arm them for the
  // setup of the first run that finds the digest they were written with
  void set_forces(int i, const double *six);
  void arm_from_data(uint64_t state_digest);

 private:
  double **saved;      // per atom: the forces and torque of the checkpointed step
  bool pending;        // restored from a restart or data file, not yet put back
  bool applied;        // this run's setup put them back
  bool rearmed;        // kept over a run of no steps
  bool from_data;      // read from a data file: its digest decides, not the step
  bool restored_digest_known;    // the restart file holds its state's digest (second format)
  // the first value of the second restart format (the first began with a flag, 0 or 1)
  static constexpr double RESTART_FORMAT = -2.0;
  bigint saved_step;   // the step the forces belong to
  uint64_t data_digest;    // of the state the data file's forces belong to
  uint64_t restored_digest;    // of the state a restart file's forces belong to
  // after a run: its last step and a digest of the state the forces belong to
  bigint run_end_step;
  uint64_t run_end_digest;
};

}    // namespace LAMMPS_NS

#endif
#endif
