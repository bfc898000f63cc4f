#!/usr/bin/python3
"""The beam's mode mixity K_II/K_I (MODEL.md 5.2) measured on the lattice by the
crack-opening displacement, independently of any fracture rule.

MODEL.md 5.2's formulas give K_II/K_I = 0.529 (an MTS kink of -41.4 deg);
fix brittle/break's pairs track reads 0.355 by the interaction integral. This
script solves the beam once with the exact quasi-static solver, with the
criterion confined to a patch of the bottom face far from the crack (x within
0.1 L of 1.5 L, the bottom 2 d: in tension, 1.2 L from the tip), so that the one
rupture the solver needs happens there and leaves the crack's field as it was.
It reads every disk position in full precision and takes the jump across the
pre-crack of each cut bond at distance r behind the tip: opening (across the
crack) and sliding (along it). In the Williams expansion both are
8 K / E sqrt(r / 2 pi) to leading order, so K_II/K_I is the ratio of the
r -> 0 limits of jump / sqrt(r), fitted as A + B r over several ranges of r.

    /usr/bin/python3 benchmarks/beam_mode_mixity.py [--sizes 88 176]

Writes benchmarks/results/beam_mixity/mixity.jsonl (one line per size and range).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "beam", "in.beam")
RANGES = ((1.5, 6.0), (2.0, 10.0), (3.0, 15.0), (5.0, 25.0))
DUMP_LINE = "write_dump all custom ${lattice} id x y modify sort id"
CRIT_LINE = "group crit subtract all near"
FAR_PATCH = ("\nregion farpatch block $(1.4*v_L) $(1.6*v_L) INF 2.0 INF INF units box\n"
             "group farpatch region farpatch\ngroup crit delete\ngroup crit intersect all farpatch\n")


def mts_kink_deg(ratio):
    """MTS kink for K_II/K_I = ratio > 0 (MODEL.md 4), in degrees"""
    return math.degrees(2.0 * math.atan((1.0 - math.sqrt(1.0 + 8.0 * ratio * ratio)) / (4.0 * ratio)))


def solve(launcher, Ld, tmp):
    """positions at the load of the far patch's rupture, the crack line x_c, the tip y"""
    with open(DECK) as f:
        text = f.read()
    for line in (DUMP_LINE, CRIT_LINE):
        if line not in text:
            sys.exit(f"beam_mode_mixity.py: {DECK} no longer has the line '{line}'")
    text = text.replace(DUMP_LINE, DUMP_LINE + " format float %.17g").replace(CRIT_LINE, CRIT_LINE + FAR_PATCH)
    deck = os.path.join(tmp, "in.beam")
    with open(deck, "w") as f:
        f.write(text)
    dump, log = os.path.join(tmp, f"beam{Ld}.dump"), os.path.join(tmp, f"log{Ld}")
    v = dict(Ld=Ld, solver="quasistatic", rule="worst", contact="no", crackcontact="no", nmax=1,
             stop=1.0, pairs="intact", dump="yes", lattice=dump, kinkfile=os.path.join(tmp, "kink.inc"),
             pathfile=os.path.join(tmp, "path.json"), series=os.path.join(tmp, "series.txt"),
             ruptures=os.path.join(tmp, "ruptures.txt"))
    cmd = [launcher, "-in", deck, "-log", log, "-screen", "none"]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    subprocess.run(cmd, cwd=os.path.dirname(DECK), check=True, capture_output=True)
    xc = ytip = None
    for line in open(log):
        if line.startswith("beam: L/d"):
            w = line.replace(",", "").split()
            xc, ytip = float(w[w.index("x_c") + 1]), float(w[w.index("tip") + 2])
    rupture = [l.split() for l in open(v["ruptures"]) if l.strip() and not l.startswith("#")]
    L = float(Ld)
    if len(rupture) != 1 or abs(float(rupture[0][3]) - 1.5 * L) > 0.11 * L:
        sys.exit(f"beam_mode_mixity.py: the rupture was not in the far patch: {rupture}")
    lines = open(dump).read().splitlines()
    start = lines.index("ITEM: ATOMS id x y") + 1
    a = np.array([[float(t) for t in l.split()] for l in lines[start:]])
    return a[:, 1], a[:, 2], xc, ytip


def jumps(x, y, xc, ytip):
    """(r, opening, sliding) of every lattice bond (length 1 at phi = 0) cut by
    the crack line x = xc below the tip: the right disk's position relative to
    the left one's, minus the reference bond (the nearest lattice direction)"""
    left = np.where((x < xc) & (x > xc - 1.2) & (y < ytip))[0]
    right = np.where((x > xc) & (x < xc + 1.2) & (y < ytip))[0]
    rows = []
    for k in left:
        for j in right:
            dx, dy = x[j] - x[k], y[j] - y[k]
            if abs(math.hypot(dx, dy) - 1.0) > 0.05:
                continue
            ref = math.radians(round(math.degrees(math.atan2(dy, dx)) / 60.0) * 60.0)
            rows.append((ytip - 0.5 * (y[j] + y[k]), dx - math.cos(ref), dy - math.sin(ref)))
    return np.array(sorted(rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[88, 176])
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    args = ap.parse_args()
    out = os.path.join(ROOT, "benchmarks", "results", "beam_mixity")
    os.makedirs(out, exist_ok=True)
    lines = []
    with tempfile.TemporaryDirectory() as tmp:
        for Ld in args.sizes:
            x, y, xc, ytip = solve(args.launcher, Ld, tmp)
            rows = jumps(x, y, xc, ytip)
            for lo, hi in RANGES:
                m = (rows[:, 0] >= lo) & (rows[:, 0] <= hi)
                r = rows[m, 0]
                A_open = np.polyfit(r, rows[m, 1] / np.sqrt(r), 1)[1]
                A_slide = np.polyfit(r, rows[m, 2] / np.sqrt(r), 1)[1]
                ratio = abs(A_slide / A_open)
                line = dict(Ld=Ld, r_from_d=lo, r_to_d=hi, bonds=int(m.sum()), ratio=round(ratio, 4),
                            kink_deg=round(mts_kink_deg(ratio), 2), model_ratio=0.529, model_kink_deg=-41.4)
                lines.append(line)
                print(f"L/d {Ld}, r {lo}-{hi} d ({line['bonds']} cut bonds): K_II/K_I = {ratio:.4f}, "
                      f"MTS kink {line['kink_deg']:.1f} deg (MODEL.md 5.2: 0.529, -41.4 deg)", flush=True)
    with open(os.path.join(out, "mixity.jsonl"), "w") as f:
        f.writelines(json.dumps(l) + "\n" for l in lines)


if __name__ == "__main__":
    main()
