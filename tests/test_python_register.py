"""python3-lammps: the documented one-liner registers the styles, and a
bonded lattice then runs with bond_style brittle."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "python"))
import brittle_dem  # noqa: E402
from lammps import lammps  # noqa: E402

lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
assert not lmp.has_style("bond", "brittle"), "stock LAMMPS should not know bond brittle"
brittle_dem.register(lmp)
assert lmp.has_style("bond", "brittle"), "register() did not add bond brittle"
lmp.commands_string("""
units lj
dimension 2
atom_style hybrid sphere bond
newton on off
region box block -2 3 -2 2 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 6
create_atoms 1 single 0 0 0
create_atoms 1 single 1.01 0 0
set type 1 diameter 1.0
set type 1 density/disc 1.27
mass * 1.0
bond_style brittle
bond_coeff 1 1.0e4 0.142857142857
create_bonds single/bond 1 1 2
thermo_modify norm no
run 0
""")
lmp.command("set atom 2 x 1.03")
lmp.command("run 0")
ebond = lmp.get_thermo("ebond")
h = 1.01  # thickness defaults to the bond's reference length
kn = 1.0e4 * h / (3 ** 0.5 * (1 - 0.142857142857))
expected = 0.5 * kn * 0.02 ** 2
print(f"python: bond energy {ebond:.10g}, expected {expected:.10g}")
assert abs(ebond / expected - 1) < 1e-9

# a closed instance is refused with a Python error, not a segfault (issue 13, item 3)
lmp.close()
try:
    brittle_dem.register(lmp)
    raise AssertionError("register() of a closed instance did not raise")
except RuntimeError as err:
    assert "closed" in str(err), err
    print(f"python: closed instance refused: {err}")
print("2 passed, 0 failed")
