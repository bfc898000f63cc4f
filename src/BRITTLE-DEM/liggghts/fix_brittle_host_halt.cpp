/* ----------------------------------------------------------------------
   BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8: fix halt (see fix_brittle_host_halt.h)
------------------------------------------------------------------------- */

#include "fix_brittle_host_halt.h"

#include "brittle_host.h"
#include "comm.h"
#include "input.h"
#include "modify.h"
#include "signal_handling.h"
#include "update.h"
#include "variable.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
enum { LT, LE, GT, GE, EQ, NEQ };
}

FixBrittleHostHalt::FixBrittleHostHalt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ivar(-1), op(LT), value(0.0), halted(false)
{
  if (narg < 7) BrittleHost::all(error, FLERR, "Illegal fix halt command");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery <= 0) BrittleHost::all(error, FLERR, "Illegal fix halt command");
  if (std::strncmp(arg[4], "v_", 2) != 0)
    BrittleHost::all(error, FLERR, "Fix halt in this host (BRITTLE-DEM's) takes an equal-style "
                                   "variable v_NAME, not {}", arg[4]);
  name = arg[4] + 2;
  const std::string o = arg[5];
  if (o == "<") op = LT;
  else if (o == "<=") op = LE;
  else if (o == ">") op = GT;
  else if (o == ">=") op = GE;
  else if (o == "==") op = EQ;
  else if (o == "!=") op = NEQ;
  else BrittleHost::all(error, FLERR, "Invalid fix halt operator {}", o);
  value = utils::numeric(FLERR, arg[6], false, lmp);
  for (int iarg = 7; iarg < narg; iarg += 2) {
    if (iarg + 2 > narg) BrittleHost::all(error, FLERR, "Illegal fix halt command");
    if (std::strcmp(arg[iarg], "error") == 0 && std::strcmp(arg[iarg + 1], "continue") == 0) continue;
    BrittleHost::all(error, FLERR, "Fix halt in this host (BRITTLE-DEM's) knows only 'error "
                                   "continue', not {} {}", arg[iarg], arg[iarg + 1]);
  }
}

int FixBrittleHostHalt::setmask()
{
  return END_OF_STEP | POST_RUN;
}

void FixBrittleHostHalt::init()
{
  ivar = BrittleHost::find_variable(input->variable, name);
  if (ivar < 0) BrittleHost::all(error, FLERR, "Could not find fix halt variable name {}", name);
  if (!input->variable->equalstyle(ivar))
    BrittleHost::all(error, FLERR, "Fix halt variable {} is not equal-style variable", name);
  halted = false;
}

void FixBrittleHostHalt::end_of_step()
{
  modify->clearstep_compute();
  const double a = input->variable->compute_equal(ivar);
  modify->addstep_compute(update->ntimestep + nevery);
  bool met = false;
  switch (op) {
    case LT: met = a < value; break;
    case LE: met = a <= value; break;
    case GT: met = a > value; break;
    case GE: met = a >= value; break;
    case EQ: met = a == value; break;
    case NEQ: met = a != value; break;
  }
  if (!met) return;
  if (comm->me == 0)
    BrittleHost::warning(error, FLERR, "Fix halt condition for fix-id {} met on step {} with value {}",
                         id, (bigint) update->ntimestep, a);
  // LIGGGHTS's time-step loop ends after a step in which a quit is requested
  halted = true;
  SignalHandler::request_quit = true;
}

void FixBrittleHostHalt::post_run()
{
  // the run is over: withdraw the request, so that the input goes on
  if (halted) SignalHandler::request_quit = false;
  halted = false;
}
