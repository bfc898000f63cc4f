"""BRITTLE-DEM styles in a python3-lammps instance.

    from lammps import lammps
    import brittle_dem
    lmp = lammps()
    brittle_dem.register(lmp)      # bond_style brittle etc. now exist

"clear" rebuilds LAMMPS's style tables: call register(lmp) again after it,
or start Python with LD_PRELOAD=<build>/libbrittledem.so, which keeps the
styles registered for every LAMMPS instance, across "clear".
"""
import ctypes
import os

_HERE = os.path.dirname(os.path.abspath(__file__))


def library_path():
    """The package library: $BRITTLE_DEM_LIB, else ../build/libbrittledem.so."""
    path = os.environ.get("BRITTLE_DEM_LIB",
                          os.path.join(_HERE, "..", "build", "libbrittledem.so"))
    if not os.path.exists(path):
        raise FileNotFoundError(
            f"BRITTLE-DEM library not found at {path}: build it (see README) "
            "or set BRITTLE_DEM_LIB")
    return path


def register(lmp):
    """Add the BRITTLE-DEM styles to the lammps object lmp."""
    if getattr(lmp, "lmp", None) is None:
        raise RuntimeError("brittle_dem.register: this lammps instance is closed "
                           "(lmp.close() was called): create a new one")
    ctypes.CDLL(library_path(), mode=ctypes.RTLD_GLOBAL).brittle_dem_register_c(
        lmp.lmp)
    return lmp
