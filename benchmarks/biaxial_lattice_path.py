#!/usr/bin/python3
"""What the biaxial plate's kink measure gives for a perfect path (issue 14).

The biaxial plate (MODEL.md 5.3, examples/biaxial) is judged by the kink of
its crack at each tip: the direction of the mean vector from the tip to the
rupture midpoints within 0.05 L (python/crack_path.py kink(), as the deck
measures it), against the MTS kink of pure mode II, -70.5 deg.

A crack on the lattice is a chain of broken bonds. The best any rule can do
for a straight kink is to break the bonds that the exact MTS line from the
tip crosses. This script draws that line, from the deck's own tip, on the
deck's own lattice. It then measures the crossed bonds' midpoints exactly as
the deck measures the ruptures. The result is the kink of the perfect path,
with no rule and no mechanics in it: the lattice's resolution of a
direction over 0.05 L.

For each L/d and lattice angle it runs the deck once (brittle/quasistatic,
pairs track). That gives the lattice and the tips, and track's own kinks
for comparison.

    /usr/bin/python3 benchmarks/biaxial_lattice_path.py          # L/d 88 and 176, 5 angles, ~3 min
    /usr/bin/python3 benchmarks/biaxial_lattice_path.py --sizes 88

Writes benchmarks/results/lattice_path/{results.json,section.md} (REPORT.md's
section "The kink measure on a lattice path", through benchmarks/report.py).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "python"))
import crack_path    # noqa: E402

ANGLES = [("0", 0.0), ("PI/24", math.pi / 24), ("PI/12", math.pi / 12), ("PI/8", math.pi / 8),
          ("PI/6", math.pi / 6)]
MTS_KINK = -70.53    # pure mode II, both tips (turned towards the same side in each tip's frame)
OUT = os.path.join(ROOT, "benchmarks", "results", "lattice_path")


def run_deck(launcher, Ld, phi, tmp, extra=()):
    """The biaxial deck under pairs track (and the deck variables 'extra', (name, value) pairs): its
    result line and the lattice at the end."""
    files = {k: os.path.join(tmp, f) for k, f in (("lattice", "lattice.dump"), ("bonds", "bonds.txt"),
                                                    ("kinkfile", "kink.inc"), ("pathfile", "path.json"),
                                                    ("series", "series.txt"), ("result", "result.json"),
                                                    ("ruptures", "ruptures.txt"))}
    cmd = [launcher, "-in", "in.biaxial", "-log", os.path.join(tmp, "log.lammps"), "-screen", "none",
           "-var", "solver", "quasistatic", "-var", "Ld", str(Ld), "-var", "phi", phi, "-var", "pairs", "track"]
    for k, f in list(files.items()) + list(extra):
        cmd += ["-var", k, str(f)]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    subprocess.run(cmd, cwd=os.path.join(ROOT, "examples", "biaxial"), check=True, capture_output=True, env=env)
    with open(files["result"]) as f:
        result = json.loads(f.read().strip().splitlines()[-1])
    atoms = crack_path.read_atoms(files["lattice"])
    order = np.argsort(atoms["id"])
    return result, np.column_stack([atoms["x"][order], atoms["y"][order]])


def perfect_path_kinks(result, pos):
    """The kink over 0.05 L of the bonds crossed by the exact MTS line from each tip."""
    L = float(result["Ld"])    # d = 1
    pairs = np.array(sorted(cKDTree(pos).query_pairs(1.1)))
    a, b = pos[pairs[:, 0]], pos[pairs[:, 1]]
    tip1 = np.array([result["x1"], result["y1"]])
    tip2 = np.array([result["x2"], result["y2"]])
    precrack = crack_path._crosses(a, b, tip1, tip2)
    radius = 0.05 * L
    out = []
    # the deck's order: kink1 at (x2, y2), whose crack axis points along +(90 - alpha)
    axis_deg = 90.0 - float(result["alpha"])
    for tip, axis in ((tip2, axis_deg), (tip1, axis_deg + 180.0)):
        direction = math.radians(axis + MTS_KINK)
        end = tip + (radius + 2.0) * np.array([math.cos(direction), math.sin(direction)])
        crossed = crack_path._crosses(a, b, tip, end) & ~precrack
        mid = 0.5 * (a[crossed] + b[crossed])
        k, n = crack_path.kink(mid, tip, axis, radius)
        out.append((k, n))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[88, 176])
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for Ld in args.sizes:
            for name, _ in ANGLES:
                tmp = tempfile.mkdtemp(dir=work)
                result, pos = run_deck(args.launcher, Ld, name, tmp)
                (k1, n1), (k2, n2) = perfect_path_kinks(result, pos)
                row = dict(Ld=Ld, phi=name, perfect_kink1_deg=round(k1, 2), perfect_kink2_deg=round(k2, 2),
                           perfect_bonds=[n1, n2], track_kink1_deg=result["kink1_deg"],
                           track_kink2_deg=result["kink2_deg"], radius_d=0.05 * Ld)
                rows.append(row)
                print(f"L/d {Ld} phi {name}: the exact MTS line's crossed bonds measure {k1:.1f} / {k2:.1f} deg "
                      f"({n1} / {n2} bonds within 0.05 L); track's path {result['kink1_deg']:.1f} / "
                      f"{result['kink2_deg']:.1f}", flush=True)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "results.json"), "w") as f:
        json.dump(dict(command="/usr/bin/python3 benchmarks/biaxial_lattice_path.py --sizes "
                       + " ".join(map(str, args.sizes)), mts_kink_deg=MTS_KINK, rows=rows), f, indent=1)
    write_section(rows)


def within(k, band=5.0):
    return abs(k - MTS_KINK) <= band


def write_section(rows):
    sizes = sorted({r["Ld"] for r in rows})
    heads = " | ".join(f"phi = {n}" for n, _ in ANGLES)
    L = ["", "## The kink measure on a lattice path", "",
         "`/usr/bin/python3 benchmarks/biaxial_lattice_path.py` (examples/biaxial/in.biaxial, brittle/quasistatic, "
         "pairs track). The biaxial plate's kink is the direction of the mean vector from a tip to the rupture "
         "midpoints within 0.05 L, against the MTS kink of pure mode II, -70.5 deg (issue 14's bar: +/-5 deg "
         "at L/d 88). The interaction integral confirms pure shear at the pre-crack's tips: K_I/K_II = -0.009 "
         "and -0.015 at L/d 88, phi = 0 (read once from pairs track's tip evaluation by a temporary print, "
         "not by this script). A rule can do no better for a straight kink than to break the bonds that the "
         "exact MTS line from the tip crosses. This section draws that line on the deck's own lattice, from "
         "its own tips, and measures the crossed bonds as the deck measures ruptures. The first number of each "
         "cell is this perfect path's kink, the second (in brackets) pairs track's; both tips, right / left.",
         "", f"| L/d | 0.05 L (d) | {heads} |", "|---|---|" + "---|" * len(ANGLES)]
    for Ld in sizes:
        cells = []
        for name, _ in ANGLES:
            r = next((r for r in rows if r["Ld"] == Ld and r["phi"] == name), None)
            cells.append("" if r is None else
                         f"{r['perfect_kink1_deg']:.1f} / {r['perfect_kink2_deg']:.1f} "
                         f"({r['track_kink1_deg']:.1f} / {r['track_kink2_deg']:.1f})")
        L.append(f"| {Ld} | {0.05 * Ld:.1f} | " + " | ".join(cells) + " |")
    for Ld in sizes:
        rs = [r for r in rows if r["Ld"] == Ld]
        perfect_in = sum(within(r[f"perfect_kink{t}_deg"]) for r in rs for t in (1, 2))
        track_in = sum(within(r[f"track_kink{t}_deg"]) for r in rs for t in (1, 2))
        worst = max(abs(r[f"perfect_kink{t}_deg"] - MTS_KINK) for r in rs for t in (1, 2))
        L.append("")
        L.append(f"L/d {Ld}: the perfect path is within 5 deg of -70.5 at {perfect_in} of {2 * len(rs)} tips "
                 f"(its largest miss {worst:.1f} deg); pairs track at {track_in} of {2 * len(rs)}.")
    L.append("")
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(L))


if __name__ == "__main__":
    main()
