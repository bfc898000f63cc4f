#!/usr/bin/python3
"""An independent continuum answer for the tension panels (MODEL.md 5.1):
Sigma_max sqrt(L) / K_IC = 1 / (K_I / (Sigma sqrt(L))) of the middle-crack (MT)
and double-edge-notched (DENT) panels of height 3L and width L.

MODEL.md 5.1 takes these from handbook formulas. The middle crack's (Tada's
secant form, quoted to 0.1%) is confirmed here to 0.05%. The double edge
notch's (the paper's eq. 19, a polynomial over sqrt(1 - 2a/L)) is 1.1-1.5% low
against this solution in the benchmark's range of a/L, while Tada's other
handbook form, (1 + 0.122 cos^4(pi a/L)) sqrt(L/(pi a) tan(pi a/L)), agrees
to 0.1%. The lattice's own interaction integral says the same (`pairs track`
at phi = 0, REPORT.md "Orientation": DENT 4/22 1.1872 at L/d 88, 1.1817 at 176).

Method: the T6 elements, mesh generator and interaction integral of
benchmarks/beam_fe.py (verified there on an exact Williams field, 2e-6, and
on Tada's bent strip), on half a panel: mesh x along the panel's load axis
over [-1.5 L, 1.5 L], mesh y across its width over [0, L/2], the crack along
x = 0 from y = 0 to y = a. The panel's vertical centre line is a symmetry
line (u across it = 0): for DENT it is y = L/2 and y = 0 is the notched free
edge; for MT it is y = 0, through the crack's centre, and y = L/2 is the
free edge. Loads as the decks (MODEL.md 6): the two ends displaced
uniformly along the load axis, free across it, Sigma = the end's reaction
over the width. Variants: uniform traction on the ends; a panel of height 6L;
nu = 0.3.

    /usr/bin/python3 benchmarks/panel_fe.py            # ~1 min
Writes benchmarks/results/panel_fe/results.json (read by benchmarks/references.py).
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import beam_fe as fe      # noqa: E402
import references         # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "benchmarks", "results", "panel_fe")
AL = (3, 4, 5, 6)             # a/L = n/22
LEVELS = ((0.04, math.pi / 12, 1e-3), (0.02, math.pi / 16, 5e-4), (0.01, math.pi / 24, 2.5e-4))


def end_traction(mesh, xe, sgn):
    """consistent nodal forces of a unit normal traction on the face x = xe (outward sgn)"""
    f = np.zeros(2 * mesh.nn)
    X, T = mesh.X, mesh.T
    for (i, j, k) in ((0, 1, 3), (1, 2, 4), (2, 0, 5)):
        for e in np.where((np.abs(X[T[:, i], 0] - xe) < 1e-9) & (np.abs(X[T[:, j], 0] - xe) < 1e-9))[0]:
            n0, n1, nm = T[e, i], T[e, j], T[e, k]
            ln = abs(X[n1, 1] - X[n0, 1])
            f[2 * n0] += sgn * ln / 6
            f[2 * n1] += sgn * ln / 6
            f[2 * nm] += sgn * 4 * ln / 6
    return f


def panel(kind, aL, level, bc="displacement", height=3.0, E=1.0, nu=1.0 / 7.0):
    """K_I / (Sigma sqrt(L)) of half a panel (L = 1), and the interaction integral's details"""
    hmax, dth, r1 = level
    h2 = 0.5 * height
    m = fe.Mesh(-h2, h2, 0.5, 0.0, aL, hmax, dth, r1)
    K = fe.stiffness(m, E, nu)
    X = m.X
    sym = np.where(np.abs(X[:, 1] - (0.0 if kind == "mt" else 0.5)) < 1e-9)[0]
    top = np.where(np.abs(X[:, 0] - h2) < 1e-9)[0]
    bot = np.where(np.abs(X[:, 0] + h2) < 1e-9)[0]
    fixed, vals = list(2 * sym + 1), [0.0] * len(sym)
    if bc == "displacement":
        fixed += list(2 * top) + list(2 * bot)
        vals += [0.5] * len(top) + [-0.5] * len(bot)
        u, r = fe.solve(K, np.zeros(2 * m.nn), fixed, vals)
        sigma = float(r[2 * top].sum()) / 0.5
    else:
        f = end_traction(m, h2, 1.0) + end_traction(m, -h2, -1.0)
        anchor = bot[np.argmin(np.abs(X[bot, 1] - X[sym[0], 1]))]
        u, r = fe.solve(K, f, fixed + [2 * anchor], vals + [0.0])
        sigma = 1.0
    k = fe.kvalues(m, u, E, nu, aL, sigma)
    return {"k": k["KI"], "strength": 1.0 / k["KI"], "KII_over_KI": k["ratio"],
            "domain_spread": float(max(d["KI"] for d in k["domains"]) - min(d["KI"] for d in k["domains"])),
            "J_check": max(abs(d["J_check"]) for d in k["domains"]),
            "extrapolation_strength": 1.0 / k["extrap"]["KI"], "dofs": 2 * m.nn}


def tada_dent_tan(x):
    """Tada's other handbook form for the double edge notch: Sigma_max sqrt(L)/K_IC at a/L = x"""
    q = math.pi * x
    F = (1 + 0.122 * math.cos(q) ** 4) * math.sqrt(math.tan(q) / q)
    return 1.0 / (math.sqrt(math.pi * x) * F)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args()
    t0 = time.time()
    res = {"units": "L = 1, E = 1; strength = Sigma_max sqrt(L)/K_IC; plane stress",
           "levels": [{"h_max": h, "dtheta_deg": math.degrees(t), "r1": r} for h, t, r in LEVELS],
           "a_over_L": [f"{n}/22" for n in AL], "convergence": {}, "variants": {}, "lefm_fe": {}}
    for kind in ("mt", "dent"):
        best = []
        for n in AL:
            x = n / 22
            rows = []
            for lev in LEVELS:
                p = panel(kind, x, lev)
                rows.append(p)
                print(f"{kind:4s} a/L {n}/22, h_max {lev[0]:5.3f}, {p['dofs']:6d} dofs: {p['strength']:.6f} "
                      f"(domains spread {p['domain_spread']:.0e}, J check {p['J_check']:.0e}, crack-opening fit "
                      f"{p['extrapolation_strength']:.5f})  [{time.time() - t0:.0f} s]", flush=True)
            res["convergence"][f"{kind} {n}/22"] = rows
            v = rows[-1]["strength"]
            model = references.lefm_panel(kind, x)
            entry = {"strength": v, "change_last_two_levels": abs(v - rows[-2]["strength"]),
                     "model_md_formula": model, "formula_error": model / v - 1.0}
            if kind == "dent":
                entry["tada_tan_form"] = tada_dent_tan(x)
                entry["tan_form_error"] = tada_dent_tan(x) / v - 1.0
            best.append(entry)
        res["lefm_fe"][kind] = best
    lev = LEVELS[1]
    for name, kw in (("uniform traction on the ends", dict(bc="traction")),
                     ("height 6 L", dict(height=6.0)),
                     ("nu = 0.3", dict(nu=0.3))):
        for kind in ("mt", "dent"):
            out = []
            for n in AL:
                p = panel(kind, n / 22, lev, **kw)
                base = res["convergence"][f"{kind} {n}/22"][1]["strength"]
                out.append({"strength": p["strength"], "change": p["strength"] / base - 1.0})
            res["variants"][f"{kind}: {name}"] = out
            print(f"{kind:4s} {name:30s}: " + ", ".join(f"{o['change']:+.2e}" for o in out) +
                  f"  [{time.time() - t0:.0f} s]", flush=True)
    print("\nSUMMARY: Sigma_max sqrt(L)/K_IC, finest mesh, against MODEL.md 5.1's formulas")
    for kind in ("mt", "dent"):
        for n, e in zip(AL, res["lefm_fe"][kind]):
            extra = (f", Tada's tan form {e['tada_tan_form']:.4f} ({100 * e['tan_form_error']:+.2f}%)"
                     if kind == "dent" else "")
            print(f"  {kind:4s} {n}/22: FE {e['strength']:.5f} (mesh change {e['change_last_two_levels']:.0e}); "
                  f"MODEL.md {e['model_md_formula']:.4f} ({100 * e['formula_error']:+.2f}%){extra}")
    res["wall_s"] = time.time() - t0
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "results.json"), "w") as fh:
        json.dump(res, fh, indent=1, default=float)
    print(f"wall {res['wall_s']:.0f} s; wrote {os.path.join(args.out, 'results.json')}")


if __name__ == "__main__":
    main()
