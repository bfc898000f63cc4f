/* -*- c++ -*- ----------------------------------------------------------
   BRITTLE-DEM: the host compatibility layer. The package's sources are the
   same for both hosts it builds in:

     LAMMPS 29Sep2021 (Debian's), the reference host: everything here is a
       direct forward to its API, so that the LAMMPS build behaves exactly
       as if the package called that API itself;
     LIGGGHTS-PUBLIC 3.8.0 (Debian's liggghts source, a LAMMPS of 2013):
       scripts/build-liggghts-from-source.sh compiles the package into it
       with -D BRITTLE_HOST_LIGGGHTS, and this header supplies what that
       older API lacks (utils::, fmt-formatted messages, forward-comm
       names, ...) on top of what it has. doc/liggghts.rst lists every
       difference.

   The only host #if of the package is in this header and in the files of
   src/BRITTLE-DEM/liggghts/ (the LIGGGHTS build's replacements).
------------------------------------------------------------------------- */

#ifndef BRITTLE_HOST_H
#define BRITTLE_HOST_H

#include "atom.h"
#include "bond.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_nve_sphere.h"
#include "fmt/format.h"
#include "input.h"
#include "lmptype.h"
#include "modify.h"
#include "variable.h"

#include <cstdio>
#include <string>
#include <vector>

#ifndef BRITTLE_HOST_LIGGGHTS

#include "utils.h"

#else    // LIGGGHTS-PUBLIC 3.8

#include "force.h"
#include "lammps.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

// Bond::ev_init of LAMMPS 2021 (a protected member there), as LIGGGHTS's
// bond styles begin compute()
#define ev_init(eflag, vflag) \
  ((eflag) || (vflag) ? ev_setup(eflag, vflag) : (void) (evflag = 0))

#endif

// on a virtual that LAMMPS 2021's base class has and LIGGGHTS's lacks
// (Bond::write_restart_settings, ...): there it overrides, here it is an
// ordinary member that LIGGGHTS never calls
#ifndef BRITTLE_HOST_LIGGGHTS
#define BRITTLE_HOST_OVERRIDE override
#else
#define BRITTLE_HOST_OVERRIDE
#endif

// Forward communication of a fix or compute: LAMMPS 2021 calls its
// pack_forward_comm/unpack_forward_comm, and takes from pack_forward_comm
// the number of values it packed in all. LIGGGHTS calls pack_comm/
// unpack_comm, and takes from pack_comm the number per atom (it sends
// that times the atoms). A class declares BRITTLE_HOST_FORWARD_COMM after
// its two LAMMPS members (marked BRITTLE_HOST_OVERRIDE): nothing in
// LAMMPS; in LIGGGHTS the two members of LIGGGHTS's names, which call them
// and give comm_forward per atom (what the package's classes pack).
#ifndef BRITTLE_HOST_LIGGGHTS
#define BRITTLE_HOST_FORWARD_COMM
#else
#define BRITTLE_HOST_FORWARD_COMM                                          \
  int pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)     \
  {                                                                        \
    pack_forward_comm(n, list, buf, pbc_flag, pbc);                        \
    return comm_forward;                                                   \
  }                                                                        \
  void unpack_comm(int n, int first, double *buf) { unpack_forward_comm(n, first, buf); }
#endif

namespace BrittleHost {

// An error or warning message from a fmt format and its arguments, as
// LAMMPS 2021's Error::all(FLERR, format, args...) makes it (a format given
// as a std::string without arguments is taken as it is, as there)
template <typename... Args> std::string message(const char *format, const Args &...args)
{
  return fmt::vformat(format, fmt::make_format_args(args...));
}
inline const std::string &message(const std::string &text)
{
  return text;
}
template <typename A, typename... Args>
std::string message(const std::string &format, const A &a, const Args &...args)
{
  return fmt::vformat(format, fmt::make_format_args(a, args...));
}

// error->all/one/warning(FLERR, format, args...) of LAMMPS 2021, in either
// host: BrittleHost::all(error, FLERR, format, args...)
#ifndef BRITTLE_HOST_LIGGGHTS
template <typename... Args>
[[noreturn]] void all(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->all(file, line, message(args...));
}
template <typename... Args>
[[noreturn]] void one(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->one(file, line, message(args...));
}
template <typename... Args>
void warning(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->warning(file, line, message(args...));
}
#else
// LIGGGHTS: Error::all/one/warning(const char *file, int line, const char *)
// (all and one end the run but are not declared [[noreturn]])
template <typename... Args>
[[noreturn]] void all(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->all(file, line, message(args...).c_str());
  std::abort();
}
template <typename... Args>
[[noreturn]] void one(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->one(file, line, message(args...).c_str());
  std::abort();
}
template <typename... Args>
void warning(LAMMPS_NS::Error *error, const char *file, int line, const Args &...args)
{
  error->warning(file, line, message(args...).c_str());
}
#endif

// ---- Atom's named constants (LAMMPS 2021: enums of class Atom; LIGGGHTS:
// the numbers of the older API)
#ifndef BRITTLE_HOST_LIGGGHTS
constexpr int GROW = LAMMPS_NS::Atom::GROW;          // add_callback: grow_arrays
constexpr int RESTART = LAMMPS_NS::Atom::RESTART;    // add_callback: restart
constexpr int MOLECULAR = LAMMPS_NS::Atom::MOLECULAR;
constexpr int MAP_NONE = LAMMPS_NS::Atom::MAP_NONE;
#else
constexpr int GROW = 0;
constexpr int RESTART = 1;
constexpr int MOLECULAR = 1;
constexpr int MAP_NONE = 0;
#endif

// ---- a base class for computes: LIGGGHTS's Compute is made with
// (LAMMPS *, int &iarg, int narg, char **arg) and sets iarg to the first
// argument after the style; LAMMPS 2021's with (LAMMPS *, int narg, char **arg)
#ifndef BRITTLE_HOST_LIGGGHTS
using Compute = LAMMPS_NS::Compute;
#else
class Compute : public LAMMPS_NS::Compute {
 public:
  Compute(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg) : LAMMPS_NS::Compute(lmp, first_arg(), narg, arg)
  {
  }

 private:
  static int &first_arg()
  {
    static int iarg;
    iarg = 3;    // (LIGGGHTS's Compute reads from it and advances it)
    return iarg;
  }
};
// the style a LIGGGHTS build registers: T made as LIGGGHTS makes computes
template <class T> class ComputeStyleOf : public T {
 public:
  ComputeStyleOf(LAMMPS_NS::LAMMPS *lmp, int &iarg, int narg, char **arg) : T(lmp, narg, arg)
  {
    iarg = narg;
  }
};
#endif

// ---- input commands from a string (LAMMPS 2021: Input::one(const
// std::string &); LIGGGHTS: Input::one(const char *))
inline void command(LAMMPS_NS::Input *input, const std::string &line)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  input->one(line);
#else
  input->one(line.c_str());
#endif
}

// a fix from a "ID group style args" line (LAMMPS 2021:
// Modify::add_fix(const std::string &); LIGGGHTS: add_fix(narg, arg) only)
inline void add_fix(LAMMPS_NS::Modify *modify, const std::string &line)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  modify->add_fix(line);
#else
  std::vector<std::string> words;
  size_t p = 0;
  while (true) {
    p = line.find_first_not_of(" \t", p);
    if (p == std::string::npos) break;
    const size_t e = line.find_first_of(" \t", p);
    words.push_back(line.substr(p, e == std::string::npos ? std::string::npos : e - p));
    if (e == std::string::npos) break;
    p = e;
  }
  std::vector<char *> argv;
  for (auto &w : words) argv.push_back(&w[0]);
  modify->add_fix((int) argv.size(), argv.data());
#endif
}

// a pair style that computes nothing, of cutoff CUT (LAMMPS: pair_style
// zero; LIGGGHTS has none: no pair style, the ghost cutoff and sort bins
// that pair zero would make, src/BRITTLE-DEM/liggghts/brittle_host_commands.h)
inline void pair_zero(LAMMPS_NS::Input *input, double cut)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  command(input, fmt::format("pair_style zero {:.17g}", cut));
  command(input, "pair_coeff * *");
#else
  command(input, fmt::format("brittle/host/pair_zero {:.17g}", cut));
#endif
}

// the index of a variable, -1 if none (LIGGGHTS: Variable::find(char *))
inline int find_variable(LAMMPS_NS::Variable *variable, const std::string &name)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  return variable->find(name.c_str());
#else
  return variable->find(const_cast<char *>(name.c_str()));
#endif
}

// a variable set to a number by the package: LAMMPS 2021 has internal-style
// variables for it; LIGGGHTS has none, the variable is an equal-style one
// of the number in full precision
inline void set_internal_variable(LAMMPS_NS::Input *input, const std::string &name, double value)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  const int ivar = find_variable(input->variable, name);
  if (ivar >= 0 && input->variable->internalstyle(ivar)) {
    input->variable->internal_set(ivar, value);
    return;
  }
  command(input, fmt::format("variable {} internal {:.17g}", name, value));
#else
  if (find_variable(input->variable, name) >= 0) command(input, fmt::format("variable {} delete", name));
  command(input, fmt::format("variable {} equal {:.17g}", name, value));
#endif
}

// a bond style that fix adapt may not change (LIGGGHTS: no such flag)
template <class B> void no_reinit(B *bond)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  bond->reinitflag = 0;
#else
  (void) bond;
#endif
}

// the values per atom a fix sends with a migrating atom (LAMMPS 2021 sizes
// Comm's buffers by it; LIGGGHTS grows them as atoms are packed)
template <class F> void set_maxexchange(F *fix, int n)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  fix->maxexchange = n;
#else
  (void) fix;
  (void) n;
#endif
}

// fix nve/sphere's moment-of-inertia prefactor (0.4 sphere, 0.5 disc).
// LAMMPS 2021: its protected member, read the one legal way, via a class
// derived from it (its disc keyword sets it). LIGGGHTS's fix nve/sphere
// has no disc keyword: it takes the disc's 0.5 in a 2D box, 0.4 in 3D.
#ifndef BRITTLE_HOST_LIGGGHTS
struct InertiaOf : LAMMPS_NS::FixNVESphere {
  static double of(LAMMPS_NS::Fix *fix)
  {
    constexpr double LAMMPS_NS::FixNVESphere::*member = &InertiaOf::inertia;
    return static_cast<LAMMPS_NS::FixNVESphere *>(fix)->*member;
  }
};
#endif
inline double nve_sphere_inertia(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::Fix *fix)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  (void) lmp;
  return InertiaOf::of(fix);
#else
  (void) fix;
  return lmp->domain->dimension == 2 ? 0.5 : 0.4;
#endif
}

// atom IDs checked after the package made atoms (LIGGGHTS: no tag_check;
// its tag_extend, which the caller has run, is the check there is)
inline void tag_check(LAMMPS_NS::Atom *atom)
{
#ifndef BRITTLE_HOST_LIGGGHTS
  atom->tag_check();
#else
  (void) atom;
#endif
}

// ---- the per-atom integer array of the lattice state. LAMMPS 2021: the
// custom array i2_NAME of a fix property/atom (Atom::find_custom, iarray);
// LIGGGHTS has no custom arrays: the array is fix BRITTLE/STATE's own
// (src/BRITTLE-DEM/liggghts/fix_brittle_state.cpp). find_int_array gives
// its index (-1 if none), flag 0 (integer) and its columns.
#ifndef BRITTLE_HOST_LIGGGHTS
inline int find_int_array(LAMMPS_NS::LAMMPS *lmp, const char *name, int &flag, int &cols)
{
  return lmp->atom->find_custom(name, flag, cols);
}
inline int **int_array(LAMMPS_NS::LAMMPS *lmp, int index)
{
  return lmp->atom->iarray[index];
}
#else
int find_int_array(LAMMPS_NS::LAMMPS *lmp, const char *name, int &flag, int &cols);
int **int_array(LAMMPS_NS::LAMMPS *lmp, int index);
#endif

}    // namespace BrittleHost

#ifdef BRITTLE_HOST_LIGGGHTS

// LAMMPS 2021's utils:: functions that the package calls, on top of
// LIGGGHTS's API (LIGGGHTS has a utils.h of its own, namespace
// LIGGGHTS::Utils, with none of them)
namespace LAMMPS_NS {
namespace utils {

inline void logmesg(LAMMPS *lmp, const std::string &mesg)
{
  if (lmp->screen) fputs(mesg.c_str(), lmp->screen);
  if (lmp->logfile) fputs(mesg.c_str(), lmp->logfile);
}
template <typename... Args> void logmesg(LAMMPS *lmp, const char *format, const Args &...args)
{
  logmesg(lmp, BrittleHost::message(format, args...));
}

inline std::string trim(const std::string &line)
{
  size_t b = 0, e = line.size();
  while (b < e && std::isspace((unsigned char) line[b])) b++;
  while (e > b && std::isspace((unsigned char) line[e - 1])) e--;
  return line.substr(b, e - b);
}

// numbers as utils:: checks them: the whole word, finite
namespace detail {
  inline bool is_double(const char *str)
  {
    if (!str || !*str) return false;
    errno = 0;
    char *end = nullptr;
    std::strtod(str, &end);
    return end != str && *end == '\0';
  }
  inline bool is_integer(const char *str)
  {
    if (!str || !*str) return false;
    const char *p = str;
    if (*p == '-' || *p == '+') p++;
    if (!*p) return false;
    for (; *p; p++)
      if (!std::isdigit((unsigned char) *p)) return false;
    return true;
  }
  [[noreturn]] inline void bad(const char *file, int line, const char *what, const char *str,
                               bool do_abort, LAMMPS *lmp)
  {
    const std::string msg = fmt::format("Expected {} parameter instead of '{}' in input script or "
                                        "data file", what, str ? str : "(null)");
    if (do_abort)
      lmp->error->one(file, line, msg.c_str());
    else
      lmp->error->all(file, line, msg.c_str());
    std::abort();
  }
}    // namespace detail

inline double numeric(const char *file, int line, const char *str, bool do_abort, LAMMPS *lmp)
{
  if (!detail::is_double(str)) detail::bad(file, line, "floating point", str, do_abort, lmp);
  return std::strtod(str, nullptr);
}
inline double numeric(const char *file, int line, const std::string &str, bool do_abort,
                      LAMMPS *lmp)
{
  return numeric(file, line, str.c_str(), do_abort, lmp);
}
inline int inumeric(const char *file, int line, const char *str, bool do_abort, LAMMPS *lmp)
{
  if (!detail::is_integer(str)) detail::bad(file, line, "integer", str, do_abort, lmp);
  return (int) std::strtol(str, nullptr, 10);
}
inline int inumeric(const char *file, int line, const std::string &str, bool do_abort, LAMMPS *lmp)
{
  return inumeric(file, line, str.c_str(), do_abort, lmp);
}
inline bigint bnumeric(const char *file, int line, const char *str, bool do_abort, LAMMPS *lmp)
{
  if (!detail::is_integer(str)) detail::bad(file, line, "integer", str, do_abort, lmp);
  return (bigint) std::strtoll(str, nullptr, 10);
}
inline bigint bnumeric(const char *file, int line, const std::string &str, bool do_abort,
                       LAMMPS *lmp)
{
  return bnumeric(file, line, str.c_str(), do_abort, lmp);
}
inline tagint tnumeric(const char *file, int line, const char *str, bool do_abort, LAMMPS *lmp)
{
  return (tagint) bnumeric(file, line, str, do_abort, lmp);
}

// "N", "*", "N*", "*N", "M*N" within [nmin, nmax]
template <typename T>
void bounds(const char *file, int line, const std::string &str, bigint nmin, bigint nmax, T &nlo,
            T &nhi, Error *error)
{
  const size_t star = str.find('*');
  bigint lo, hi;
  if (star == std::string::npos) {
    lo = hi = std::strtoll(str.c_str(), nullptr, 10);
  } else {
    lo = star == 0 ? nmin : std::strtoll(str.substr(0, star).c_str(), nullptr, 10);
    hi = star + 1 == str.size() ? nmax : std::strtoll(str.substr(star + 1).c_str(), nullptr, 10);
  }
  if (lo < nmin || hi > nmax || hi < lo)
    BrittleHost::all(error, file, line, "Numeric index {} is out of bounds ({}-{})", str, nmin,
                     nmax);
  nlo = (T) lo;
  nhi = (T) hi;
}

inline void sfread(const char *srcname, int srcline, void *s, size_t size, size_t num, FILE *fp,
                   const char *filename, Error *error)
{
  if (std::fread(s, size, num, fp) != num)
    BrittleHost::one(error, srcname, srcline, "Unexpected end of file {} while reading",
                     filename ? filename : "(restart)");
}

}    // namespace utils
}    // namespace LAMMPS_NS

#endif    // BRITTLE_HOST_LIGGGHTS

#endif
