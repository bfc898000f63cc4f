#!/usr/bin/python3
"""BRITTLE-DEM in LIGGGHTS-PUBLIC 3.8 (issue 21): the package compiled into
LIGGGHTS by scripts/build-liggghts-from-source.sh runs the decks that run
in both hosts (examples/elastic/in.elastic and examples/tension-panel/in.panel
with -var host liggghts, examples/host/liggghts.in) and gives the answers of
the launcher on Debian's LAMMPS: the elastic example's printed E and nu
equal, the L/d 11 middle-crack panel's Sigma_max within 1e-6 relative (and
the same first-rupture load and step count).

    test_liggghts.py LAUNCHER CACHE SOURCE_DIR [MPIEXEC]
(CACHE: scripts/build-liggghts-from-source.sh's directory; with MPIEXEC the
panel also runs in LIGGGHTS on 2 ranks, within 1e-6 of LAMMPS's too)
"""
import os
import re
import subprocess
import sys

launcher, cache, src = (os.path.abspath(a) for a in sys.argv[1:4])
mpiexec = sys.argv[4] if len(sys.argv) > 4 else None
liggghts = os.path.join(cache, "bin", "lmp_liggghts")
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(exe, deck, *pairs, ranks=1):
    cmd = [exe, "-in", os.path.basename(deck), "-log", "none"]
    if ranks > 1:
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    for k, v in pairs:
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=os.path.dirname(deck), capture_output=True, text=True)
    if p.returncode != 0 or "ERROR" in p.stdout:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}{p.stderr[-1500:]}")
    return p.stdout


def lines(out, prefix):
    return [l for l in out.splitlines() if l.startswith(prefix)]


if not os.access(liggghts, os.X_OK):
    print(f"FAIL  no LIGGGHTS build at {liggghts}: run scripts/build-liggghts-from-source.sh {cache}")
    sys.exit(1)

# the elastic example: the same printed E and nu (and disks, steps, stresses)
elastic = os.path.join(src, "examples", "elastic", "in.elastic")
ref = lines(run(launcher, elastic), "elastic:")
got = lines(run(liggghts, elastic, ("host", "liggghts")), "elastic:")
print("LAMMPS:   " + "\n          ".join(ref))
print("LIGGGHTS: " + "\n          ".join(got))
for key in ("E  measured", "nu measured"):
    a = [l for l in ref if key in l]
    b = [l for l in got if key in l]
    check(len(a) == 1 and a == b, f"elastic example: the same '{key}' line in both hosts")
check(ref == got, "elastic example: every 'elastic:' line the same in both hosts")

# the L/d 11 middle-crack panel (a/L = 4/22, 40 transits, tests/test_example_panels.cpp)
panel = os.path.join(src, "examples", "tension-panel", "in.panel")
pairs = (("scene", "mt"), ("Ld", 11), ("aL", "4/22"))
ref = run(launcher, panel, *pairs)
got = run(liggghts, panel, ("host", "liggghts"), *pairs)


def sigma(out):
    m = re.search(r"Sigma_max sqrt\(L\)/K_IC to all digits (\S+)", out)
    return float(m.group(1))


s_ref, s_got = sigma(ref), sigma(got)
rel = abs(s_got / s_ref - 1.0)
print(f"panel mt L/d 11 a/L 4/22: Sigma_max sqrt(L)/K_IC LAMMPS {s_ref:.17g}, "
      f"LIGGGHTS {s_got:.17g}, relative difference {rel:.2e}")
check(rel <= 1e-6, "MT L/d 11 panel: Sigma_max within 1e-6 relative of LAMMPS's")
first = lambda out: lines(out, "panel: at the first rupture")
steps = lambda out: [l.split(":")[2] for l in lines(out, "panel: scene")]
check(first(ref) == first(got), "MT L/d 11 panel: the same load at the first rupture")
check(steps(ref) == steps(got), "MT L/d 11 panel: the same disks and steps (fix halt at the same step)")
if mpiexec:
    got2 = run(liggghts, panel, ("host", "liggghts"), *pairs, ranks=2)
    s2 = sigma(got2)
    rel2 = abs(s2 / s_ref - 1.0)
    print(f"  LIGGGHTS on 2 ranks {s2:.17g}, relative difference {rel2:.2e}")
    check(rel2 <= 1e-6, "MT L/d 11 panel, LIGGGHTS on 2 ranks: Sigma_max within 1e-6 relative of LAMMPS's")
    check(steps(ref) == steps(got2), "MT L/d 11 panel, LIGGGHTS on 2 ranks: the same disks and steps")

if failures:
    print(f"FAIL  {len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
