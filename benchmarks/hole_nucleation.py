#!/usr/bin/python3
"""Can any local stress measure start a hole's crack at its equator? (issue 14's hole bar)

The plate of examples/hole/in.hole_study (a circle of radius R + d/2 cut from
the lattice turned by phi, the hole's centre a triangle's centroid, plate 8R
square, pulled along y by its top and bottom rows), solved exactly once
(python/brittle_static.py, the linear lattice under a unit displacement).
Where would the first crack start under each measure of the stress at the
hole's edge?

  paper      the paper's pairs: the largest K_tt near the hole; the crack
             starts at its more tensioned bond (the midpoint's distance from
             the equator, as benchmarks/hole_facets.py and the orientation
             study measure it)
  mls L      a non-local stress: at each edge disk, the weighted linear least-
             squares fit of the stress of the lattice triangles within L
             disk diameters, evaluated at the disk (exact for a linear field,
             so it keeps the hoop stress's gradient but averages the facets),
             its major principal stress

Each gives the edge disk (or bond) where its measure peaks, that point's
distance from the equator, and the peak over Kirsch's 3 Sigma (the strength
error it implies: paper's K_tt / sqrt(pi d / 2)).

Why no measure can meet "within one disk of the equator" at every R: near
the equator the smooth hole's hoop stress falls as 3 Sigma (1 - (4/3)
(s/R)^2) along the edge (s the arc length), so a measure whose error along
the edge is eps puts its peak anywhere within s = R sqrt(3 eps / 4). Within
1 d needs eps < (4/3) (d / R)^2: 1.3% at R 10 d, 0.33% at 20, 0.08% at 40.
The script prints each measure's eps, the largest relative deviation of
its edge values within 30 deg of the equator from the smooth hole's hoop
stress at the same angle (scaled to the measure's own value at the
equator's disks: only the shape along the edge matters).

    /usr/bin/python3 benchmarks/hole_nucleation.py [--radii 10 20 40] [--ell 2 3 5 8]
Writes benchmarks/results/hole_nucleation/{results.json,section.md}.
"""
import argparse
import json
import math
import os
import sys

import numpy as np
from scipy.spatial import Delaunay, cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "python"))
import brittle_static as bs    # noqa: E402

OUT = os.path.join(ROOT, "benchmarks", "results", "hole_nucleation")
NU = 1.0 / 7.0
KN = 1.0e4
KT = KN * (1.0 - 3.0 * NU) / (1.0 + NU)      # MODEL.md 1
E = KN * math.sqrt(3.0) * (1.0 - NU)         # as the deck's bond_coeff
ANGLES = [("0", 0.0), ("PI/24", math.pi / 24), ("PI/12", math.pi / 12), ("PI/8", math.pi / 8),
          ("PI/6", math.pi / 6)]
W = 8


def plate(R, phi):
    """disk centres: the deck's lattice (spacing d = 1) in the square |x|, |y| <= W R / 2, outside R + 1/2"""
    a1 = np.array([math.cos(phi), math.sin(phi)])
    a2 = np.array([math.cos(phi + math.pi / 3), math.sin(phi + math.pi / 3)])
    half = 0.5 * W * R
    n = int(2 * half / 0.8) + 4
    i, j = np.meshgrid(np.arange(-n, n + 1), np.arange(-n, n + 1))
    x = (i.ravel() - 1.0 / 3.0)[:, None] * a1 + (j.ravel() - 1.0 / 3.0)[:, None] * a2
    keep = (np.abs(x[:, 0]) <= half + 1e-9) & (np.abs(x[:, 1]) <= half + 1e-9) & \
           (np.hypot(x[:, 0], x[:, 1]) >= R + 0.5)
    return x[keep], 2.0 * half


def solve(R, phi):
    x, width = plate(R, phi)
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    ymin, ymax = x[:, 1].min(), x[:, 1].max()
    bot = np.where(x[:, 1] < ymin + 1.0)[0]
    top = np.where(x[:, 1] > ymax - 1.0)[0]
    pin = bot[np.argmin(np.abs(x[bot, 0]))]
    fixed = np.r_[3 * bot + 1, 3 * top + 1, 3 * pin]
    values = np.r_[np.zeros(len(bot)), np.ones(len(top)), 0.0]
    s = bs.Solver(lat, KN, KT, fixed, values)
    u, f = s.solve()
    sigma = f[3 * top + 1].sum() / width           # the far field's Sigma per unit displacement
    return x, lat, s, u, sigma


def triangle_stress(x, lat, U):
    """centroid and plane-stress stress (xx, yy, xy) of every lattice triangle of three bonded disks"""
    tri = Delaunay(x).simplices
    bonded = set(map(tuple, np.sort(lat.bonds, 1)))
    ok = np.array([all(tuple(sorted((t[a], t[b]))) in bonded for a, b in ((0, 1), (1, 2), (2, 0))) for t in tri])
    tri = tri[ok]
    P, D = x[tri], U[tri]
    A = np.stack([P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]], 2)
    B = np.stack([D[:, 1] - D[:, 0], D[:, 2] - D[:, 0]], 2)
    G = B @ np.linalg.inv(A)
    exx, eyy, exy = G[:, 0, 0], G[:, 1, 1], 0.5 * (G[:, 0, 1] + G[:, 1, 0])
    c = E / (1 - NU * NU)
    return P.mean(1), np.c_[c * (exx + NU * eyy), c * (eyy + NU * exx), c * (1 - NU) * exy]


def major(S):
    return 0.5 * (S[:, 0] + S[:, 1]) + np.hypot(0.5 * (S[:, 0] - S[:, 1]), S[:, 2])


def kirsch_hoop(theta):
    """the smooth hole's hoop stress over 3 Sigma at the angle theta from the equator (load along y)"""
    return (1.0 + 2.0 * np.cos(2.0 * theta)) / 3.0


def roughness(xy, vals):
    """the largest relative deviation, within 30 deg of the equator, of a measure's edge values from the
    smooth hole's hoop stress at the same angle, both scaled to their value at the equator"""
    th = np.arctan2(xy[:, 1], np.abs(xy[:, 0]))
    sel = np.abs(th) <= math.radians(30.0)
    eq = sel & (np.abs(xy[:, 1]) <= 1.0)
    scale = vals[eq].mean() / kirsch_hoop(th[eq]).mean()
    return float(np.max(np.abs(vals[sel] / (scale * kirsch_hoop(th[sel])) - 1.0)))


def study(R, phi, ells):
    x, lat, s, u, sigma = solve(R, phi)
    U = u.reshape(-1, 3)[:, :2]
    dn, dt, N, T = s.bond_response(u)
    P = lat.pairs
    K = bs.Criterion(1.0, 1.0, E, NU).ktt(*bs.pair_samples(lat, P, dn, dt, N, T))
    k = P[:, 0].astype(int)
    r = np.hypot(x[:, 0], x[:, 1])
    K = np.where(r[k] < R + 3.0, K, 0.0)
    p = int(np.argmax(K))
    bi, bj = int(P[p, 1]), int(P[p, 3])
    b = bi if N[bi] >= N[bj] else bj
    mid = x[lat.bonds[b]].mean(0)
    nb = np.array([len(v) - 1 for v in cKDTree(x).query_ball_point(x, 1.05)])
    edge = np.where((nb < 6) & (r < R + 2.5))[0]
    # the paper's measure per edge disk: its largest pair K_tt, as a stress
    kdisk = np.zeros(len(x))
    np.maximum.at(kdisk, k, K)
    paper_edge = kdisk[edge] / math.sqrt(math.pi / 2.0)
    out = {"R": R, "phi": phi, "sigma_per_unit": sigma, "required_eps": 4.0 / 3.0 / R ** 2,
           "paper": {"dy": float(abs(mid[1])), "over_kirsch": float(K[p] / math.sqrt(math.pi / 2.0) / (3 * sigma)),
                     "eps": roughness(x[edge], paper_edge)}}
    cen, S = triangle_stress(x, lat, U)
    tree = cKDTree(cen)
    for ell in ells:
        vals = np.empty(len(edge))
        for n, i in enumerate(edge):
            idx = tree.query_ball_point(x[i], ell)
            c = cen[idx] - x[i]
            w = np.clip(1.0 - (np.hypot(c[:, 0], c[:, 1]) / ell) ** 2, 0.0, None) ** 2
            A = np.c_[np.ones(len(c)), c]
            coef = np.linalg.solve((A * w[:, None]).T @ A, (A * w[:, None]).T @ S[idx])
            vals[n] = major(coef[0:1])[0]
        q = int(np.argmax(vals))
        out[f"mls{ell:g}"] = {"dy": float(abs(x[edge[q], 1])), "over_kirsch": float(vals[q] / (3 * sigma)),
                              "eps": roughness(x[edge], vals)}
    return out


def section(rows, ells):
    names = ["paper"] + [f"mls{e:g}" for e in ells]
    heads = ["the paper's pairs"] + [f"fit over {e:g} d" for e in ells]
    L = ["", "## Where a hole's crack can start: stress measures against the flat peak of the hoop stress", "",
         "`/usr/bin/python3 benchmarks/hole_nucleation.py` (the plate of examples/hole/in.hole_study, solved exactly "
         "once; python/brittle_static.py). Per measure of the stress at the hole's edge: where it peaks (the distance "
         "from the equator in d), the peak over Kirsch's 3 Sigma, and eps, the largest relative deviation of its edge "
         "values within 30 deg of the equator from the smooth hole's hoop stress (both scaled to their equator values). "
         "Measures: the paper's pairs (the largest pair K_tt, the crack at its more tensioned bond, as in \"Orientation\"); "
         "a weighted linear least-squares fit of the lattice triangles' stress within a radius, evaluated at each edge "
         "disk (a non-local stress, exact for a linear field).", "",
         "Near the equator the hoop stress is flat: 3 Sigma (1 - (4/3) (s/R)^2) at the arc length s, so a measure "
         "with error eps along the edge can peak anywhere within s = R sqrt(3 eps / 4). A start within 1 d of the "
         "equator needs eps < (4/3) (d/R)^2, the column \"needs\".", "",
         "| R/d | phi | needs | " + " | ".join(heads) + " |", "|---|---|---|" + "---|" * len(names)]
    for r in rows:
        cells = [f"{r[n]['dy']:.2f} d ({r[n]['over_kirsch']:.3f}; {100 * r[n]['eps']:.1f}%)" for n in names]
        L.append(f"| {r['R']} | {r['phi_name']} | {100 * r['required_eps']:.2f}% | " + " | ".join(cells) + " |")
    for n, h in zip(names, heads):
        within = sum(r[n]["dy"] <= 1.0 for r in rows)
        ratio = [r[n]["over_kirsch"] for r in rows]
        L.append(f"- {h}: within 1 d of the equator in {within} of {len(rows)} cases; peak over Kirsch "
                 f"{min(ratio):.3f} .. {max(ratio):.3f}; eps {100 * min(r[n]['eps'] for r in rows):.1f} .. "
                 f"{100 * max(r[n]['eps'] for r in rows):.1f}%.")
    ok = {n: sum(r[n]["eps"] < r["required_eps"] for r in rows) for n in names}
    L += ["", "Cases where a measure's eps is below what a start within one disk needs: " +
          ", ".join(f"{h} {ok[n]}/{len(rows)}" for n, h in zip(names, heads)) +
          ". A wider fit smooths the staircase's facets but reads the peak lower (a linear fit cannot follow "
          "the hoop stress's curvature over R). Raw results: "
          "[`benchmarks/results/hole_nucleation/results.json`](benchmarks/results/hole_nucleation/results.json)."]
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radii", type=int, nargs="+", default=[10, 20, 40])
    ap.add_argument("--ell", type=float, nargs="+", default=[2.0, 3.0, 5.0, 8.0])
    args = ap.parse_args()
    rows = []
    for R in args.radii:
        for name, phi in ANGLES:
            r = study(R, phi, args.ell)
            r["phi_name"] = name
            rows.append(r)
            print(f"R {R} phi {name}: needs eps < {100 * r['required_eps']:.2f}%; " + "; ".join(
                f"{k} {v['dy']:.2f} d ({v['over_kirsch']:.3f} of Kirsch, eps {100 * v['eps']:.1f}%)"
                for k, v in r.items() if isinstance(v, dict)), flush=True)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "results.json"), "w") as f:
        json.dump({"ell": args.ell, "rows": rows}, f, indent=1)
    L = section(rows, args.ell)
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    main()
