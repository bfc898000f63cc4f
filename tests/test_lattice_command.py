#!/usr/bin/python3
"""brittle/lattice builds the hexagonal disk lattice it is asked for, at
any angle: tests/decks/in.lattice fills a disk of radius 8 d with a hole
off the centre, and this script rebuilds the same lattice on its own (numpy)
and compares disk by disk:
- the disk count and every centre (to 1e-9 d), in reduced and SI units;
- the placement: "disk X Y" puts a centre at (X, Y), "centroid X Y" makes
  (X, Y) the centroid of a lattice triangle;
- the bond count, every disk's bond count, every bond's length (d);
- the diameters and masses (density RHO, thickness h = d);
- the same lattice, IDs and bonds on 2 ranks as on 1.

    test_lattice_command.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

lmp, mpiexec, src = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
deck = os.path.join(src, "tests", "decks", "in.lattice")
R, r, hx, hy, rho = 8.3, 2.5, 3.3, -1.7, 2.0    # the deck's defaults, in d
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(tmp, name, d, phi, place, units, ranks=1):
    out = os.path.join(tmp, name)
    cmd = ([mpiexec, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] if ranks > 1 else []) + [
        lmp, "-in", deck, "-log", "none", "-var", "d", repr(d), "-var", "phi", phi,
        "-var", "place", place, "-var", "units", units, "-var", "out", out]
    p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
    if p.returncode != 0:
        check(False, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-2000:]}")
        return None
    line = [l for l in p.stdout.splitlines() if l.startswith("lattice: ")][-1].split()
    atoms = np.loadtxt(out + ".atoms", skiprows=9)
    atoms = atoms[np.argsort(atoms[:, 0])]
    bonds = np.loadtxt(out + ".bonds", skiprows=9, ndmin=1)
    return {"disks": int(line[1]), "bonds": int(line[3]), "atoms": atoms, "lengths": bonds,
            "log": p.stdout}


def expected(d, phi, place):
    """the lattice's centres in the body, outside the hole, and the bonds"""
    e1 = np.array([math.cos(phi), math.sin(phi)])
    e2 = np.array([math.cos(phi + math.pi / 3), math.sin(phi + math.pi / 3)])
    kind, x, y = place.split()
    o = np.array([float(x), float(y)])
    if kind == "centroid":
        o = o - d * (e1 + e2) / 3.0
    n = int(2 * R) + 4
    pts, margin = {}, float("inf")
    for i in range(-2 * n, 2 * n + 1):
        for j in range(-2 * n, 2 * n + 1):
            p = o + d * (i * e1 + j * e2)
            rb = math.hypot(p[0], p[1]) / d
            rh = math.hypot(p[0] / d - hx, p[1] / d - hy)
            margin = min(margin, abs(rb - R), abs(rh - r))
            if rb <= R and rh > r:
                pts[(i, j)] = p
    nbonds = {k: sum((k[0] + a, k[1] + b) in pts
                     for a, b in ((1, 0), (0, 1), (-1, 1), (-1, 0), (0, -1), (1, -1))) for k in pts}
    return pts, nbonds, margin


def compare(case, res, d, phi, place):
    pts, nb, margin = expected(d, phi, place)
    check(margin > 1e-6, f"{case}: no centre within 1e-6 d of a region boundary (test geometry; {margin:.2e})")
    check(res["disks"] == len(pts), f"{case}: {res['disks']} disks, expected {len(pts)}")
    nbond = sum(nb.values()) // 2
    check(res["bonds"] == nbond, f"{case}: {res['bonds']} bonds, expected {nbond}")
    check(len(res["lengths"]) == nbond, f"{case}: {len(res['lengths'])} bonds listed, expected {nbond}")
    if len(res["lengths"]):
        err = np.max(np.abs(res["lengths"] / d - 1.0))
        check(err < 1e-12, f"{case}: every bond is d long (largest relative error {err:.1e})")
    keys = list(pts)
    P = np.array([pts[k] for k in keys])
    X = res["atoms"][:, 1:3]
    matched, worst, bond_counts_ok = 0, 0.0, True
    for row, x in zip(res["atoms"], X):
        dist = np.hypot(*(P - x).T)
        k = int(np.argmin(dist))
        worst = max(worst, dist[k] / d)
        if dist[k] < 1e-9 * d:
            matched += 1
            bond_counts_ok &= int(row[5]) == nb[keys[k]]
    check(matched == len(pts) == len(X), f"{case}: every centre where the lattice puts it "
          f"({matched} of {len(pts)} matched, farthest {worst:.1e} d)")
    check(bond_counts_ok, f"{case}: every disk has the bonds to its lattice neighbours")
    rad = np.max(np.abs(res["atoms"][:, 3] / (0.5 * d) - 1.0))
    m = rho * d * math.pi * d * d / 4.0
    mass = np.max(np.abs(res["atoms"][:, 4] / m - 1.0))
    check(rad < 1e-14 and mass < 1e-14, f"{case}: diameters d and masses rho h pi d^2/4 "
          f"(errors {rad:.1e}, {mass:.1e})")
    kind, x, y = place.split()
    near = np.sort(np.hypot(*(X - np.array([float(x), float(y)])).T))[:3] / d
    if kind == "centroid":
        check(np.max(np.abs(near - 1 / math.sqrt(3))) < 1e-9,
              f"{case}: the point is a triangle centroid (3 disks at d/sqrt3: {near})")
    else:
        check(near[0] < 1e-9, f"{case}: a disk centre at the point ({near[0]:.1e} d)")


with tempfile.TemporaryDirectory() as tmp:
    # phi 0 and pi/6 take LAMMPS's rectangular cells, any other angle the
    # primitive one: each path once, in both kinds of units and placements
    cases = [("phi 0, disk at the origin", 1.0, "0", 0.0, "disk 0 0", "lj"),
             ("phi pi/6, centroid", 1.0, "PI/6", math.pi / 6, "centroid -3.1 2.2", "lj"),
             ("phi 0.3, centroid, SI", 1.0e-3, "0.3", 0.3, "centroid -3.1e-3 2.2e-3", "si"),
             ("phi -0.7, disk off the origin", 1.0, "-0.7", -0.7, "disk 0.37 0.11", "lj")]
    for case, d, phis, phi, place, units in cases:
        res = run(tmp, f"c{len(failures)}-{phis.replace('/', '_')}", d, phis, place, units)
        if res:
            compare(case, res, d, phi, place)
    one = run(tmp, "np1", 1.0, "0.3", "centroid -3.1 2.2", "lj")
    two = run(tmp, "np2", 1.0, "0.3", "centroid -3.1 2.2", "lj", ranks=2)
    if one and two:
        def by_place(a):    # IDs follow the ranks' order: compare by position
            return a[np.lexsort((np.round(a[:, 2], 9), np.round(a[:, 1], 9)))]
        a1, a2 = by_place(one["atoms"]), by_place(two["atoms"])
        same = (one["disks"] == two["disks"] and one["bonds"] == two["bonds"]
                and a1.shape == a2.shape and np.array_equal(a1[:, 5], a2[:, 5])
                and np.max(np.abs(a1[:, 1:3] - a2[:, 1:3])) < 1e-12)
        check(same, "2 ranks build the same disks and bonds as 1")
        check(np.array_equal(np.sort(a2[:, 0]), np.arange(1, len(a2) + 1)),
              "2 ranks: the IDs are 1..N, no gaps")
        check("Brittle/lattice: critical time step" in two["log"],
              "2 ranks print the critical time step")

print("FAIL" if failures else "all passed", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
