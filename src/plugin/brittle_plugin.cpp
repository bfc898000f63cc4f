/* ----------------------------------------------------------------------
   BRITTLE-DEM as a LAMMPS plugin: `plugin load libbrittledem_plugin.so` in a
   LAMMPS built with the PLUGIN package (of the version the plugin was
   compiled against) registers every style of the package. The lists of
   styles are the ones CMake generates from the package's headers.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "brittle_styles_bond.h"
#include "brittle_styles_command.h"
#include "brittle_styles_compute.h"
#include "brittle_styles_fix.h"

using namespace LAMMPS_NS;

namespace {
template <typename T> void *make1(void *lmp)
{
  return new T(static_cast<LAMMPS *>(lmp));
}
template <typename T> void *make2(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

struct Registrar {
  void *lmp, *handle;
  lammpsplugin_regfunc add;
  void one(const char *style, const char *name, lammpsplugin_factory1 *v1,
           lammpsplugin_factory2 *v2)
  {
    lammpsplugin_t p;
    p.version = LAMMPS_VERSION;
    p.style = style;
    p.name = name;
    p.info = "BRITTLE-DEM: brittle fracture of bonded disk lattices from E, nu and K_IC";
    p.author = "BRITTLE-DEM developers";
    if (v1) p.creator.v1 = v1;
    else p.creator.v2 = v2;
    p.handle = handle;
    add(&p, lmp);
  }
};
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  Registrar r{lmp, handle, (lammpsplugin_regfunc) regfunc};
#define BOND_CLASS
#define BondStyle(key, Class) r.one("bond", #key, &make1<Class>, nullptr);
#include "brittle_styles_bond.h"
#undef BondStyle
#undef BOND_CLASS

#define FIX_CLASS
#define FixStyle(key, Class) r.one("fix", #key, nullptr, &make2<Class>);
#include "brittle_styles_fix.h"
#undef FixStyle
#undef FIX_CLASS

#define COMPUTE_CLASS
#define ComputeStyle(key, Class) r.one("compute", #key, nullptr, &make2<Class>);
#include "brittle_styles_compute.h"
#undef ComputeStyle
#undef COMPUTE_CLASS

#define COMMAND_CLASS
#define CommandStyle(key, Class) r.one("command", #key, &make1<Class>, nullptr);
#include "brittle_styles_command.h"
#undef CommandStyle
#undef COMMAND_CLASS
}
