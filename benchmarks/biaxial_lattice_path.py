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


def lefm_branches():
    """The continuum crack's grown branches (benchmarks/fe_growth.py, its smallest step), each from its
    pre-crack tip outwards, in units of L relative to that tip: (right, left), or None if not run"""
    path = os.path.join(ROOT, "benchmarks", "results", "fe_growth", "results.json")
    if not os.path.exists(path):
        return None
    import fe_growth
    with open(path) as f:
        runs = json.load(f)["biaxial"]
    right, left = fe_growth.biaxial_branches(min(runs, key=lambda r: r["da"]))
    return right - right[0], left - left[0]


def crossed_kink(a, b, precrack, polyline, tip, axis, radius):
    """crack_path's kink of the bonds a-b that the polyline crosses (the pre-crack's left out)"""
    crossed = np.zeros(len(a), bool)
    for p0, p1 in zip(polyline[:-1], polyline[1:]):
        crossed |= crack_path._crosses(a, b, p0, p1)
    crossed &= ~precrack
    return crack_path.kink(0.5 * (a[crossed] + b[crossed]), tip, axis, radius)


def connected_kink(pos, pairs, precrack, line, tip, axis, radius, far=1.5, width=4096):
    """The kink of the connected crack nearest the polyline: of every chain of lattice triangles from
    the tip triangle (the pre-crack's end triangle nearest the tip), each step leaving the current
    triangle by one of its two other edges, until a rupture leaves the radius, the one whose rupture
    midpoints lie nearest the line (least mean square distance; chains that stray farther than far d
    are dropped, and each depth keeps the width nearest). A crack must start in its tip triangle; the
    bonds a line crosses need not."""
    from scipy.spatial import Delaunay
    edge_id = {tuple(sorted(map(int, e))): k for k, e in enumerate(pairs)}
    tris = [t for t in Delaunay(pos).simplices
            if all(tuple(sorted((int(t[a]), int(t[b])))) in edge_id for a, b in ((0, 1), (1, 2), (2, 0)))]
    edges_of = [[edge_id[tuple(sorted((int(t[a]), int(t[b]))))] for a, b in ((0, 1), (1, 2), (2, 0))] for t in tris]
    tris_of = {}
    for n, es in enumerate(edges_of):
        for e in es:
            tris_of.setdefault(e, []).append(n)
    cent = np.array([pos[t].mean(0) for t in tris])
    ends = [n for n, es in enumerate(edges_of) if sum(precrack[e] for e in es) == 1]
    start = min(ends, key=lambda n: math.hypot(*(cent[n] - tip)))
    entered = {n for n, es in enumerate(edges_of) if any(precrack[e] for e in es)}
    mids = pos[pairs].mean(1)
    dist = {}

    def d(e):
        if e not in dist:
            dist[e] = crack_path.polyline_distance(mids[e][None, :], line)[0][0]
        return dist[e]

    # breadth first, keeping the `width` chains nearest the line at each depth (every chain at L/d 88)
    front, done = [(0.0, [], start, frozenset(entered))], []
    while front:
        grown = []
        for sq, chain, cur, seen in front:
            for e in edges_of[cur]:
                nxt = [t for t in tris_of[e] if t != cur]
                if precrack[e] or not nxt or nxt[0] in seen or d(e) > far:
                    continue
                item = (sq + d(e) ** 2, chain + [e], nxt[0], seen | {nxt[0]})
                (done if math.hypot(*(mids[e] - tip)) > radius + 1.0 else grown).append(item)
        front = sorted(grown, key=lambda c: c[0])[:width]
    if not done:
        return None, 0
    best = min(done, key=lambda c: c[0] / len(c[1]))
    return crack_path.kink(mids[best[1]], tip, axis, radius)


def perfect_path_kinks(result, pos, branches=None):
    """The kink over 0.05 L of the bonds crossed by the exact MTS line from each tip, and (branches:
    lefm_branches()) by the continuum crack's grown path drawn from each tip."""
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
    lefm = []
    for t, (tip, axis) in enumerate(((tip2, axis_deg), (tip1, axis_deg + 180.0))):
        direction = math.radians(axis + MTS_KINK)
        end = tip + (radius + 2.0) * np.array([math.cos(direction), math.sin(direction)])
        out.append(crossed_kink(a, b, precrack, np.array([tip, end]), tip, axis, radius))
        if branches is not None:
            line = tip + L * branches[t]
            lefm.append((crossed_kink(a, b, precrack, line, tip, axis, radius),
                         connected_kink(pos, pairs, precrack, line, tip, axis, radius)))
    return out, lefm


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[88, 176])
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    args = ap.parse_args()
    rows = []
    branches = lefm_branches()
    with tempfile.TemporaryDirectory() as work:
        for Ld in args.sizes:
            for name, _ in ANGLES:
                tmp = tempfile.mkdtemp(dir=work)
                result, pos = run_deck(args.launcher, Ld, name, tmp)
                ((k1, n1), (k2, n2)), lefm = perfect_path_kinks(result, pos, branches)
                row = dict(Ld=Ld, phi=name, perfect_kink1_deg=round(k1, 2), perfect_kink2_deg=round(k2, 2),
                           perfect_bonds=[n1, n2], track_kink1_deg=result["kink1_deg"],
                           track_kink2_deg=result["kink2_deg"], radius_d=0.05 * Ld)
                if lefm:
                    row.update(lefm_kink1_deg=round(lefm[0][0][0], 2), lefm_kink2_deg=round(lefm[1][0][0], 2),
                               chain_kink1_deg=round(lefm[0][1][0], 2), chain_kink2_deg=round(lefm[1][1][0], 2))
                rows.append(row)
                print(f"L/d {Ld} phi {name}: the exact MTS line's crossed bonds measure {k1:.1f} / {k2:.1f} deg "
                      f"({n1} / {n2} bonds within 0.05 L)" + (f"; the LEFM path's {lefm[0][0][0]:.1f} / {lefm[1][0][0]:.1f}"
                                                              f", as a connected crack {lefm[0][1][0]:.1f} / {lefm[1][1][0]:.1f}"
                                                              if lefm else "") +
                      f"; track's path {result['kink1_deg']:.1f} / {result['kink2_deg']:.1f}", flush=True)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "results.json"), "w") as f:
        json.dump(dict(command="/usr/bin/python3 benchmarks/biaxial_lattice_path.py --sizes "
                       + " ".join(map(str, args.sizes)), mts_kink_deg=MTS_KINK, rows=rows), f, indent=1)
    write_section(rows)


def within(k, band=5.0, ref=MTS_KINK):
    return abs(k - ref) <= band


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
         "its own tips, and measures the crossed bonds as the deck measures ruptures. The continuum crack does "
         "not run straight: it turns after its kink (benchmarks/fe_growth.py, \"Continuum crack growth\": "
         "-66.2 over 0.05 L), so the path a rule that follows LEFM can at best break is that grown path, drawn "
         "from the deck's tips on its lattice in the same way. The bonds a line crosses need not form a "
         "crack that starts in the tip triangle; a connected crack that follows the LEFM path as closely as a "
         "chain of triangles can (from the tip triangle, each step leaving by the exit whose next triangle's "
         "centroid lies nearer the path) is the third measure. Each cell: the straight MTS line's kink; the "
         "LEFM path's crossed bonds; the connected crack along it; then (in brackets) pairs track's; both "
         "tips, right / left.",
         "", f"| L/d | 0.05 L (d) | {heads} |", "|---|---|" + "---|" * len(ANGLES)]
    lefm = all("lefm_kink1_deg" in r for r in rows)
    for Ld in sizes:
        cells = []
        for name, _ in ANGLES:
            r = next((r for r in rows if r["Ld"] == Ld and r["phi"] == name), None)
            cells.append("" if r is None else
                         f"{r['perfect_kink1_deg']:.1f} / {r['perfect_kink2_deg']:.1f}; " +
                         (f"{r['lefm_kink1_deg']:.1f} / {r['lefm_kink2_deg']:.1f}; "
                          f"{r['chain_kink1_deg']:.1f} / {r['chain_kink2_deg']:.1f} " if lefm else "") +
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
        if lefm:
            bar = [r for r in rs if r["phi"] in ("0", "PI/12", "PI/6")]
            lefm_in = sum(within(r[f"lefm_kink{t}_deg"]) for r in bar for t in (1, 2))
            lefm_worst = max(abs(r[f"lefm_kink{t}_deg"] - MTS_KINK) for r in bar for t in (1, 2))
            track_bar = sum(within(r[f"track_kink{t}_deg"]) for r in bar for t in (1, 2))
            chain_in = sum(within(r[f"chain_kink{t}_deg"]) for r in bar for t in (1, 2))
            chain_worst = max(abs(r[f"chain_kink{t}_deg"] - MTS_KINK) for r in bar for t in (1, 2))
            L.append(f"At the bar's angles (0, PI/12, PI/6) the LEFM path drawn on the lattice is within 5 deg of "
                     f"-70.5 at {lefm_in} of {2 * len(bar)} tips (its largest miss {lefm_worst:.1f} deg), "
                     f"the connected crack along it at {chain_in} (largest miss {chain_worst:.1f} deg), "
                     f"pairs track at {track_bar} of {2 * len(bar)}.")
    L.append("")
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(L))


if __name__ == "__main__":
    main()
