#!/usr/bin/python3
"""The stress intensity factors of a kinked crack in a K-T field, by finite elements:
the continuum reference for pairs track's young branches (issue 14).

A straight branch of length l at angle theta from the tip of a straight crack, in the
field K_I, K_II, T of that crack's tip. The field has no length but l, so the branch tip's
intensities are exactly (dimensional analysis; linearity)

    k_p = F_pI(theta) K_I + F_pII(theta) K_II + G_p(theta) T sqrt(l),     p = I, II.

tip_integral kinked reads a branch shorter than r_in (2 d) through the first-order kink
functions of Cotterell and Rice, F only, with no T term: it grows such a branch straight;
kinked/t (the default) through these F and G (src/BRITTLE-DEM/brittle_kink_functions.cpp). This
script measures F and G (three load cases per angle: K_I = 1, K_II = 1, T = 1) and prints
the first-order F beside them, and what the T term does where it matters: the biaxial
plate of MODEL.md 5.3, whose non-singular stress makes a straight branch at the MTS angle
read K_II/K_I = -0.10 after 2 d and -0.32 after 4 d at L/d 88 (fe_growth.py --branch).

Method: fe_growth.py's crack mesh and solver (plane-stress T6, the branch's polyline held
as element edges), the square [-1, 1]^2 with the exact K-T field of the parent's tip on
its boundary (as fe_growth.py's verify case), K at the branch tip by the interaction
integral over annuli inside the branch. The held boundary changes k by O(l) (a straight
extension by 0.1 lowers K by 7%): F and G are extrapolated to l -> 0 from l = 0.0125 and
0.025 (linear in l). Checks: theta = 0 (a straight extension) gives F = identity and G = 0;
the extrapolation from l = 0.025 and 0.05 agrees;
G_I is even in theta and G_II odd, F_II,I odd, F_I,II odd (the angles -theta are solved
too).

    /usr/bin/python3 benchmarks/kink_functions.py            # ~5 min on one core
    /usr/bin/python3 benchmarks/kink_functions.py --report   # section.md from results.json
Writes benchmarks/results/kink_functions/results.json and section.md (REPORT.md's section).
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fe_growth as G  # noqa: E402

fe = G.fe
ROOT = G.ROOT
OUT = os.path.join(ROOT, "benchmarks", "results", "kink_functions")
LEVEL = (0.04, math.pi / 12, 2.5e-4)
ANGLES = (0, 10, 20, 30, 40, 50, 60, 70.5288, 80, 90)
LENGTHS = (0.0125, 0.025, 0.05)    # in the square's half-width: extrapolated to l -> 0


def branch_tip_k(theta_deg, ell, KI, KII, T, level=LEVEL):
    """k_I, k_II at the tip of a branch of length ell at theta_deg from the parent's tip, in
    the exact K-T field of the parent on the boundary of the square [-1, 1]^2 (the parent
    runs from the boundary to the centre at 35 deg, as fe_growth.verify's)"""
    hmax, dth, r1 = level
    beta = math.radians(35.0)
    e1 = np.array([math.cos(beta), math.sin(beta)])
    path = [np.array([-1.0, -math.tan(beta)]), np.zeros(2)]
    if theta_deg:
        path.append(ell * G._turn(e1, theta_deg))
    else:
        path.append(ell * e1)
    m = G.CrackMesh((-1.0, 1.0, -1.0, 1.0), path, (len(path) - 1,), hmax, dth, r1)
    K = fe.stiffness(m, G.E, G.NU)
    X = m.X
    b = np.where((np.abs(np.abs(X[:, 0]) - 1) < 1e-12) | (np.abs(np.abs(X[:, 1]) - 1) < 1e-12))[0]
    R = np.array([e1, G._rot90(e1)])
    xl = X[b] @ R.T
    x2 = xl[:, 1] + 1e-14 * m.side[b]          # the two copies of the mouth on their own side
    u1, u2, *_ = fe.williams(xl[:, 0], x2, KI, KII, T, G.E, G.NU)
    ug = np.c_[u1, u2] @ R
    u, _ = fe.solve(K, np.zeros(2 * m.nn), np.r_[2 * b, 2 * b + 1], np.r_[ug[:, 0], ug[:, 1]])
    kI, kII, spread, _ = m.k_at(u, -1, G._domains(ell), 1.0)
    return kI, kII, spread


def first_order(theta_deg):
    """Cotterell and Rice's first-order kink functions (as src/BRITTLE-DEM/brittle_tip_rule.cpp):
    [[F_I,I, F_I,II], [F_II,I, F_II,II]]"""
    th = math.radians(theta_deg)
    c = 0.5 * math.cos(0.5 * th)
    return [[c * (1 + math.cos(th)), -3 * c * math.sin(th)], [c * math.sin(th), c * (3 * math.cos(th) - 1)]]


def measure(log):
    rows = []
    for th in ANGLES:
        for sgn in ((1,) if th == 0 else (1, -1)):
            theta = sgn * th
            for ell in LENGTHS:
                kI1, kII1, s1 = branch_tip_k(theta, ell, 1.0, 0.0, 0.0)
                kI2, kII2, s2 = branch_tip_k(theta, ell, 0.0, 1.0, 0.0)
                kIT, kIIT, s3 = branch_tip_k(theta, ell, 0.0, 0.0, 1.0)
                row = {"theta_deg": theta, "l": ell,
                       "F": [[kI1, kI2], [kII1, kII2]],
                       "G": [kIT / math.sqrt(ell), kIIT / math.sqrt(ell)],
                       "first_order_F": first_order(theta), "ratio_spread": max(s1, s2, s3)}
                rows.append(row)
                log(f"theta {theta:+8.4f} l {ell}: F [[{kI1:.4f} {kI2:+.4f}] [{kII1:+.4f} {kII2:.4f}]] "
                    f"G [{row['G'][0]:+.4f} {row['G'][1]:+.4f}]")
    return rows


def extrapolated(rows):
    """per angle, F and G at l -> 0: the square's held boundary (at distance ~1) changes k by
    O(l) relative (a straight extension by 0.1 lowers K by 7%), so F(l) and G(l) = k_T / sqrt(l)
    are linear in l to leading order: 2 X(l) - X(2 l) from the two shortest branches, and the
    same from the two longest to show the rest of the error"""
    by = {(r["theta_deg"], r["l"]): r for r in rows}
    out = []
    for t in sorted({r["theta_deg"] for r in rows}):
        a, b, c = (by[(t, l)] for l in LENGTHS)
        lin = lambda x, y: [[2 * x[p][q] - y[p][q] for q in (0, 1)] for p in (0, 1)]
        F0, F1 = lin(a["F"], b["F"]), lin(b["F"], c["F"])
        G0 = [2 * a["G"][p] - b["G"][p] for p in (0, 1)]
        G1 = [2 * b["G"][p] - c["G"][p] for p in (0, 1)]
        out.append({"theta_deg": t, "F": F0, "G": G0, "first_order_F": first_order(t),
                    "F_from_longer": F1, "G_from_longer": G1})
    return out


def checks(ext):
    """the consistency checks of the docstring, on the extrapolated values: (text, ok) pairs"""
    out = []
    z = next(r for r in ext if r["theta_deg"] == 0)
    err0 = max(abs(z["F"][0][0] - 1), abs(z["F"][1][1] - 1), abs(z["F"][0][1]), abs(z["F"][1][0]),
               abs(z["G"][0]), abs(z["G"][1]))
    out.append((f"theta 0: F the identity and G 0 within {err0:.1e}", err0 < 5e-3))
    dl = max(abs(r["F"][p][q] - r["F_from_longer"][p][q]) for r in ext for p in (0, 1) for q in (0, 1))
    dg = max(abs(r["G"][p] - r["G_from_longer"][p]) for r in ext for p in (0, 1))
    out.append((f"extrapolated from l {LENGTHS[0]}, {LENGTHS[1]} against from {LENGTHS[1]}, {LENGTHS[2]}: "
                f"F within {dl:.1e}, G within {dg:.1e}", dl < 1e-2 and dg < 3e-2))
    by = {r["theta_deg"]: r for r in ext}
    sym = 0.0
    for t in ANGLES[1:]:
        a, b = by[t], by[-t]
        sym = max(sym, abs(a["G"][0] - b["G"][0]), abs(a["G"][1] + b["G"][1]), abs(a["F"][1][0] + b["F"][1][0]),
                  abs(a["F"][0][1] + b["F"][0][1]), abs(a["F"][0][0] - b["F"][0][0]), abs(a["F"][1][1] - b["F"][1][1]))
    out.append((f"symmetry in theta (G_I, F_I,I, F_II,II even; G_II, F_II,I, F_I,II odd) within {sym:.1e}", sym < 1e-2))
    return out


def branch_reading():
    """fe_growth.py --branch's straight MTS branch in the biaxial plate: K_II/K_I after 2 and 4 d"""
    path = os.path.join(G.OUT, "branch.json")
    if not os.path.exists(path):
        return "(run `fe_growth.py --branch`)"
    rows = {r["l_d"]: r["upper"]["ratio"] for r in json.load(open(path))["rows"]}
    return f"{rows.get(2, float('nan')):+.2f} after 2 d and {rows.get(4, float('nan')):+.2f} after 4 d"


def section(res):
    rows = [r for r in res["extrapolated"] if r["theta_deg"] >= 0]
    L = ["", "## Kink functions with the T term", "",
         "`/usr/bin/python3 benchmarks/kink_functions.py`: a straight branch of length l at theta from a crack tip "
         "in the exact K-T field of that tip (plane-stress finite elements, fe_growth.py's crack mesh; the square "
         "[-1, 1]^2 held at that field, l = 0.0125 and 0.025 extrapolated to l -> 0, checked by 0.025 and 0.05). "
         "The branch tip's intensities are then exactly k_p = F_pI K_I + F_pII K_II + G_p T sqrt(l). Under `tip_integral kinked` pairs track's young branch (shorter than r_in) "
         "uses Cotterell and Rice's first-order F (in brackets) and no G: it grows straight at its MTS angle. "
         "Where T sqrt(l) is not small against K, it should not: in the biaxial plate at L/d 88 a straight branch at the MTS angle reads "
         f"K_II/K_I = {branch_reading()} (`fe_growth.py --branch`), and the tip integral that "
         "takes over at r_in reads that (-0.2 to -0.46, by a temporary print), so the lattice crack turns by "
         "20-47 deg at once instead of curving from the kink on. The first-order F are also off at large "
         "angles: at the MTS kink of pure mode II (70.5 deg) F_II,II is 0.119, not 0, so even without T the "
         "branch reads k_II/k_I = 0.097 and MTS turns it a further 11 deg at once (the principle of local "
         "symmetry, k_II = 0, kinks by about 77.5 deg there); F_I,II is 6% above the first order. "
         "`tip_integral kinked/t`, the default, reads a young branch through these F and G (the table of "
         "src/BRITTLE-DEM/brittle_kink_functions.cpp, interpolated by cubics) with the parent's T, fitted to the "
         "lattice's stresses about the kink (\"Kinked tips\").", "",
         "| theta (deg) | F_I,I | F_I,II | F_II,I | F_II,II | G_I | G_II |", "|" + "---|" * 7]
    for r in rows:
        F, F1 = r["F"], r["first_order_F"]
        L.append(f"| {r['theta_deg']:.1f} | {F[0][0]:.4f} ({F1[0][0]:.4f}) | {F[0][1]:+.4f} ({F1[0][1]:+.4f}) | "
                 f"{F[1][0]:+.4f} ({F1[1][0]:+.4f}) | {F[1][1]:.4f} ({F1[1][1]:.4f}) | {r['G'][0]:+.4f} | {r['G'][1]:+.4f} |")
    L += [""] + [("- " if ok else "- FAILED: ") + text for text, ok in res["checks"]]
    L += ["", "Raw results: [`benchmarks/results/kink_functions/results.json`](benchmarks/results/kink_functions/results.json)."]
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--report", action="store_true")
    args = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    if args.report:
        with open(os.path.join(OUT, "results.json")) as f:
            res = json.load(f)
    else:
        t0 = time.time()
        rows = measure(lambda s: print(s + f"  [{time.time() - t0:.0f} s]", flush=True))
        ext = extrapolated(rows)
        res = {"level": LEVEL, "lengths": LENGTHS, "rows": rows, "extrapolated": ext, "checks": checks(ext),
               "wall_s": time.time() - t0}
        with open(os.path.join(OUT, "results.json"), "w") as f:
            json.dump(res, f, indent=1, default=float)
    L = section(res)
    print("\n".join(L))
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
