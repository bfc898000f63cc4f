/* ----------------------------------------------------------------------
   BRITTLE-DEM: fix brittle/peak (see fix_brittle_peak.h)
------------------------------------------------------------------------- */

#include "fix_brittle_peak.h"

#include "comm.h"
#include "brittle_host.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group brittle/peak N v_name
------------------------------------------------------------------------- */

FixBrittlePeak::FixBrittlePeak(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ivariable(-1), last(0.0), peak(0.0), peak_step(-1), sampled(0)
{
  if (narg != 5)
    BrittleHost::all(error, FLERR, "Illegal fix brittle/peak command: expected 'fix ID group brittle/peak N v_name'");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 1) BrittleHost::all(error, FLERR, "Fix brittle/peak: N = {} must be >= 1", arg[3]);
  if (strncmp(arg[4], "v_", 2) != 0 || arg[4][2] == '\0')
    BrittleHost::all(error, FLERR, "Fix brittle/peak: the value must be an equal-style variable v_name, got {}",
               arg[4]);
  name = arg[4] + 2;
  vector_flag = 1;
  size_vector = 4;
  global_freq = nevery;
  extvector = 0;
  restart_global = 1;
}

int FixBrittlePeak::setmask()
{
  return END_OF_STEP;
}

void FixBrittlePeak::init()
{
  ivariable = BrittleHost::find_variable(input->variable, name);
  if (ivariable < 0) BrittleHost::all(error, FLERR, "Fix brittle/peak: variable {} does not exist", name);
  if (!input->variable->equalstyle(ivariable))
    BrittleHost::all(error, FLERR, "Fix brittle/peak: variable {} is not equal-style", name);
}

// the setup's value counts: a run that starts at its peak has it. Off a
// multiple of N, the computes the variable uses are asked for the next one
void FixBrittlePeak::setup(int)
{
  if (update->ntimestep % nevery == 0) sample();
  else modify->addstep_compute(next_sample());
}

bigint FixBrittlePeak::next_sample() const
{
  return (update->ntimestep / nevery + 1) * nevery;
}

void FixBrittlePeak::end_of_step()
{
  sample();
}

void FixBrittlePeak::sample()
{
  modify->clearstep_compute();
  last = input->variable->compute_equal(ivariable);
  modify->addstep_compute(next_sample());
  if (!std::isfinite(last))
    BrittleHost::all(error, FLERR, "Fix brittle/peak: variable {} is {} at step {}", name, last,
               update->ntimestep);
  if (!sampled || last > peak) {
    peak = last;
    peak_step = update->ntimestep;
  }
  sampled = 1;
}

// 1: the last value, 2: the peak, 3: last / peak (0 before a positive
// peak), 4: the step of the peak (-1 before any sample)
double FixBrittlePeak::compute_vector(int n)
{
  if (n == 0) return last;
  if (n == 1) return peak;
  if (n == 2) return sampled && peak > 0.0 ? last / peak : 0.0;
  return (double) peak_step;
}

// (called on every rank; only rank 0 holds the file)
void FixBrittlePeak::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const double list[4] = {last, peak, (double) peak_step, (double) sampled};
  const int size = sizeof(list);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 4, fp);
}

void FixBrittlePeak::restart(char *buf)
{
  double list[4];
  std::memcpy(list, buf, sizeof(list));
  last = list[0];
  peak = list[1];
  peak_step = (bigint) list[2];
  sampled = (int) list[3];
}
