#!/usr/bin/python3
"""pairs track's interaction integrals at a kinked tip (issue 14):
fix brittle/break tip_integral kinked (the tip's own frame with the kink's
line terms; a branch shorter than r_in from its parent's K by the
first-order kink functions), kinked/t (the same, a young branch by the
finite-element kink functions with its parent's T stress,
brittle_kink_functions.h) and straight (the frame of the crack's mean
direction in the domain; doc/fix_brittle_break.rst).

- kfield: tests/decks/in.kinked_tip, a crack in the boundary-layer disk (R
  30 d, the exact field of K_I = 1 on its ring) with a straight branch of b
  d at theta, cut so that its edges keep the branch's line: the branch tip's
  K_eq against the first-order kink functions (Cotterell and Rice) times the
  K of a straight extension by b (theta = 0), over three domains.
- biaxial: examples/biaxial/in.biaxial under brittle/quasistatic, the kinks
  over 0.05 L at both tips (MTS -70.5 deg), at the lattice angles k pi/24;
- beam: examples/beam/in.beam likewise (the orientation study's settings),
  the kink over 0.15 L and the first rupture's load.

    /usr/bin/python3 benchmarks/kinked_tips.py [--sizes 88 176] [--jobs 2]   # ~7 min
    /usr/bin/python3 benchmarks/kinked_tips.py --report    # section.md from the stored results

Writes benchmarks/results/kinked_tips/{results.json,section.md} (REPORT.md's
section "Kinked tips", through benchmarks/report.py).
"""
import argparse
import concurrent.futures
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests"))
import test_kinked_tip    # noqa: E402  (its branch pieces, deck runner, first-order and exact kink functions)
sys.path.insert(0, HERE)
import biaxial_lattice_path    # noqa: E402  (its biaxial deck runner)
import orientation    # noqa: E402  (its beam deck runner, the orientation study's settings)
OUT = os.path.join(ROOT, "benchmarks", "results", "kinked_tips")
ANGLES = ["0", "PI/24", "PI/12", "PI/8", "PI/6"]
INTEGRALS = ["straight", "kinked", "kinked/t"]
MTS_KINK = -70.53
DOMAINS = [(1.5, 4.5), (2, 6), (3, 9)]


def kfield(launcher, theta, branch, integral, dom, tmp):
    return test_kinked_tip.k_eq(launcher, os.path.join(ROOT, "tests", "decks", "in.kinked_tip"), tmp, theta,
                                branch, integral, *dom)


def biaxial(launcher, Ld, phi, integral):
    with tempfile.TemporaryDirectory() as tmp:
        r = biaxial_lattice_path.run_deck(launcher, Ld, phi, tmp, (("tip_integral", integral),))[0]
    return {"Ld": Ld, "phi": phi, "integral": integral, "kink1_deg": r["kink1_deg"], "kink2_deg": r["kink2_deg"]}


def beam(launcher, Ld, phi, integral):
    with tempfile.TemporaryDirectory() as tmp:
        r = orientation.run_one(launcher, "beam", Ld, phi, "track", tmp, {"tip_integral": integral})
    return {"Ld": Ld, "phi": phi, "integral": integral, "kink_deg": r["kink_deg"], "ratio_first": r["ratio_first"]}


def section(res):
    growth = orientation.lefm_growth()
    growth_bx = None if growth is None else 0.5 * (growth["biaxial"][0][0] + growth["biaxial"][1][0])
    out = ["", "## Kinked tips", "",
           "pairs track's interaction integral at a kinked tip: `tip_integral kinked/t` (the default: the tip's own "
           "frame with the kink's line terms, a branch shorter than r_in from its parent's K and T by the "
           "finite-element kink functions, \"Kink functions with the T term\"), `kinked` (the same, a young branch by "
           "the first-order kink functions, no T) and `straight` (the frame of the crack's mean direction in the "
           "domain; `doc/fix_brittle_break.rst`): `/usr/bin/python3 benchmarks/kinked_tips.py`.", "",
           "A branch of b d at theta from a crack in the boundary-layer disk (tests/decks/in.kinked_tip, R 30 d, "
           "the ring at the exact field of K_I = 1): the branch tip's K_eq over domains 1.5-4.5, 2-6 and 3-9 d, "
           "against the first-order kink functions (Cotterell and Rice) and the finite-element ones "
           "(`benchmarks/kink_functions.py`; *exact*), each times the K of a straight extension by b.", "",
           "| theta | b (d) | first order | exact | straight | kinked | kinked/t |", "|---|---|---|---|---|---|---|"]
    for k in res["kfield"]:
        def cell(v, want):
            if not v:
                return "-"
            return " / ".join(f"{x:.4f}" for x in v) + f" ({100 * (max(v, key=lambda x: abs(x / want - 1)) / want - 1):+.1f}%)"
        exact = k.get("exact", k["want"])
        out.append(f"| {k['theta']} | {k['branch']} | {k['want']:.4f} | {exact:.4f} | {cell(k['straight'], k['want'])} | "
                   f"{cell(k['kinked'], k['want'])} | {cell(k.get('kinked/t'), exact)} |")
    out += ["", "(the largest deviation in brackets: straight and kinked from the first-order value, kinked/t from "
            "the exact one)", "",
            "The biaxial plate (examples/biaxial, brittle/quasistatic): the kinks over 0.05 L, right / left tip "
            "(MTS -70.5 deg, the initial kink; issue 14's bar +/-5 deg at L/d 88), and how many of the 10 tips lie "
            "within 5 deg of it" + ("" if growth is None else
                                     f" and of the continuum crack's grown path, {growth_bx:.1f} (\"Continuum crack growth\")")
            + ".", "",
            "| integral | L/d | " + " | ".join(f"phi = {a}" for a in ANGLES) + " | within 5 deg of -70.5 |" +
            ("" if growth is None else f" within 5 deg of {growth_bx:.1f} |"),
            "|---|---|" + "---|" * (len(ANGLES) + (1 if growth is None else 2))]
    for integral in INTEGRALS:
        for Ld in sorted({b["Ld"] for b in res["biaxial"]}):
            row = [b for b in res["biaxial"] if b["integral"] == integral and b["Ld"] == Ld]
            row.sort(key=lambda b: ANGLES.index(b["phi"]))
            n = sum(abs(b[k] - MTS_KINK) <= 5.0 for b in row for k in ("kink1_deg", "kink2_deg"))
            ng = None if growth is None else sum(abs(b[k] - growth_bx) <= 5.0 for b in row for k in ("kink1_deg", "kink2_deg"))
            out.append(f"| {integral} | {Ld} | " + " | ".join(f"{b['kink1_deg']:.1f} / {b['kink2_deg']:.1f}" for b in row)
                       + f" | {n}/{2 * len(row)} |" + ("" if ng is None else f" {ng}/{2 * len(row)} |"))
    if res.get("beam"):
        out += ["", "The beam (examples/beam, brittle/quasistatic, the orientation study's settings): the kink over 0.15 L "
                "in degrees (MODEL.md 5.2's -41.4; the initial MTS kink of the FE solution of the deck's geometry -32.3 "
                "to -33.7, `benchmarks/beam_fe.py`" + ("" if growth is None else
                "; the continuum crack grown on the built geometry, over the same 0.15 L: " +
                ", ".join(f"{growth['beam'][k][0]:.1f} at L/d {k}" for k in ("88", "176") if k in growth["beam"])) +
                "), then (the first rupture's P/P_ref).", "",
                "| integral | L/d | " + " | ".join(f"phi = {a}" for a in ANGLES) + " |",
                "|---|---|" + "---|" * len(ANGLES)]
        for integral in INTEGRALS:
            for Ld in sorted({b["Ld"] for b in res["beam"]}):
                row = sorted((b for b in res["beam"] if b["integral"] == integral and b["Ld"] == Ld),
                             key=lambda b: ANGLES.index(b["phi"]))
                out.append(f"| {integral} | {Ld} | " + " | ".join(f"{b['kink_deg']:.1f} ({b['ratio_first']:.3f})" for b in row)
                           + " |")
    out += ["", "Raw results: [`benchmarks/results/kinked_tips/results.json`](benchmarks/results/kinked_tips/results.json)."]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[88, 176])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--report", action="store_true", help="only write section.md from the stored results")
    args = ap.parse_args()
    if args.report:
        with open(os.path.join(OUT, "results.json")) as f:
            res = json.load(f)
        with open(os.path.join(OUT, "section.md"), "w") as f:
            f.write("\n".join(section(res)) + "\n")
        print("wrote", os.path.join(OUT, "section.md"))
        return
    t = test_kinked_tip
    res = {"kfield": [], "biaxial": []}
    with tempfile.TemporaryDirectory() as tmp:
        for branch in (1, 3):
            ext = kfield(args.launcher, 1e-4, branch, "kinked", (2, 6), tmp)
            for theta in (20, 40, 60):
                row = {"theta": theta, "branch": branch, "extension": ext, "want": ext * t.first_order(theta),
                       "exact": ext * t.exact_keq(ROOT, theta)}
                for integral in INTEGRALS:
                    row[integral] = [kfield(args.launcher, theta, branch, integral, dom, tmp) for dom in DOMAINS]
                print(f"kfield theta {theta} b {branch}: first order {row['want']:.4f}, straight "
                      f"{row['straight']}, kinked {row['kinked']}", flush=True)
                res["kfield"].append(row)
    cases = [(Ld, phi, integral) for Ld in args.sizes for phi in ANGLES for integral in INTEGRALS]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for r in pool.map(lambda c: biaxial(args.launcher, *c), cases):
            print(f"biaxial L/d {r['Ld']} phi {r['phi']} {r['integral']}: {r['kink1_deg']:.1f} / {r['kink2_deg']:.1f}",
                  flush=True)
            res["biaxial"].append(r)
    res["beam"] = []
    cases = [(Ld, phi, integral) for Ld in args.sizes for phi in ANGLES for integral in INTEGRALS]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for r in pool.map(lambda c: beam(args.launcher, *c), cases):
            print(f"beam L/d {r['Ld']} phi {r['phi']} {r['integral']}: kink {r['kink_deg']:.1f}, "
                  f"first {r['ratio_first']:.4f}", flush=True)
            res["beam"].append(r)
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "results.json"), "w") as f:
        json.dump(res, f, indent=1)
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(section(res)) + "\n")
    print("wrote", os.path.join(OUT, "section.md"))


if __name__ == "__main__":
    main()
