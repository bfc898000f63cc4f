/* ----------------------------------------------------------------------
   BRITTLE-DEM: brittle/result FILE key value [key value ...]
   Values written as JSON numbers (-?(0|[1-9]d*)(.d+)?([eE][+-]?d+)?) are
   numbers, anything else a string; keys and strings are escaped. "ranks"
   and "wall_s" (since LAMMPS started) are added.
   FILE "none" writes nothing, so a deck may pass -var result through.
------------------------------------------------------------------------- */

#include "brittle_result.h"

#include "comm.h"
#include "brittle_host.h"
#include "error.h"
#include "fmt/format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mpi.h>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {
// a JSON number exactly as JSON writes one: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
// and finite as a double; anything else ("0x10", "1.", ".5", "+1", "007",
// "inf", "1e400") is kept as the text the deck gave, a string
bool is_json_number(const char *t)
{
  const char *c = t;
  auto digits = [&c]() {
    const char *start = c;
    while (*c >= '0' && *c <= '9') c++;
    return c - start;
  };
  if (*c == '-') c++;
  if (*c == '0') c++;
  else if (*c >= '1' && *c <= '9') digits();
  else return false;
  if (*c == '.') {
    c++;
    if (digits() == 0) return false;
  }
  if (*c == 'e' || *c == 'E') {
    c++;
    if (*c == '+' || *c == '-') c++;
    if (digits() == 0) return false;
  }
  return *c == '\0' && std::isfinite(strtod(t, nullptr));
}

// a JSON string: quotes, backslashes and control characters escaped
std::string json_string(const char *text)
{
  std::string out = "\"";
  for (const unsigned char *c = (const unsigned char *) text; *c; c++) {
    switch (*c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (*c < 0x20) out += fmt::format("\\u{:04x}", (unsigned) *c);
        else out += (char) *c;
    }
  }
  return out + "\"";
}

std::string json_value(const char *text)
{
  return is_json_number(text) ? std::string(text) : json_string(text);
}
}    // namespace

void BrittleResult::command(int narg, char **arg)
{
  if (narg < 1 || narg % 2 != 1)
    BrittleHost::all(error, FLERR, "Illegal brittle/result command: expected 'brittle/result FILE key value ...'");
  for (int k = 1; k < narg; k += 2)
    if (strcmp(arg[k], "ranks") == 0 || strcmp(arg[k], "wall_s") == 0)
      BrittleHost::all(error, FLERR, "Brittle/result: key {} is added by the command itself; use another name",
                 arg[k]);
  if (comm->me != 0 || strcmp(arg[0], "none") == 0) return;
  std::string line = "{";
  for (int k = 1; k < narg; k += 2)
    line += fmt::format("{}: {}, ", json_string(arg[k]), json_value(arg[k + 1]));
  line += fmt::format("\"ranks\": {}, \"wall_s\": {:.3f}}}\n", comm->nprocs,
                      MPI_Wtime() - lmp->initclock);
  FILE *fp = fopen(arg[0], "a");
  if (!fp) BrittleHost::one(error, FLERR, "Brittle/result: cannot open {}", arg[0]);
  fputs(line.c_str(), fp);
  fclose(fp);
}
