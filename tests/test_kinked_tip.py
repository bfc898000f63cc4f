#!/usr/bin/python3
"""pairs track's tip_integral kinked (issue 14) against the first-order kink
functions: tests/decks/in.kinked_tip, a semi-infinite crack in the
boundary-layer disk (R 30 d) held at the exact field of K_I = 1, with a
straight branch of b d at angle theta cut from its tip. A pure K field has no
length, so in the continuum the branch tip's k_I, k_II are F(theta) K_I for
any b; to first order (Cotterell and Rice) k_I = cos(theta/2) (1 + cos
theta) / 2 and k_II = cos(theta/2) sin(theta) / 2 times the K of a straight
extension by b under the same ring (which the deck measures at theta = 0,
about 0.91 at b = 3: the ring is held). The check: the branch tip's MTS K_eq
at the first rupture (brittle/quasistatic)
- b = 3 d (beyond r_in: the integral about the tip with the kink's line
  terms): within 2% of the first-order value at theta 40 and 60 deg, and
  the same within 1.5% over the domains 1.5-4.5, 2-6 and 3-9 d;
- b = 1 d (a young branch: the parent's K about the kink, turned by the kink
  functions): within 2% of the first-order value; under tip_integral
  kinked/t (the finite-element kink functions and the parent's T, nil here)
  within 2% of the finite-element value.
tip_integral straight, for contrast, is printed, not checked (it drifts by
6.5% over the domains at 60 deg, b = 3, and reads up to 17% high).
With MPIEXEC: the beam deck (L/d 22, hold protocol) under tip_integral
kinked and kinked/t breaks the same bonds (by midpoint) at the same steps
with the same K on 1 and 2 ranks.

    test_kinked_tip.py LAUNCHER SOURCE_DIR [MPIEXEC]
"""
import math
import os
import re
import subprocess
import sys
import tempfile

DOMAINS = ((1.5, 4.5), (2, 6), (3, 9))
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def pieces(theta_deg, branch):
    """brittle/crack lines cutting the branch from the origin, one bond each,
    on the deck's lattice (spacing 1, rows sqrt3/2 apart, y = 0.433 + k sqrt3/2)"""
    c, s = math.cos(math.radians(theta_deg)), math.sin(math.radians(theta_deg))
    pts = [(i + 0.5 * (j % 2), 0.25 * math.sqrt(3) + j * math.sqrt(3) / 2) for j in range(-12, 13) for i in range(-12, 13)]
    ts = []
    for a in range(len(pts)):
        for b in range(a + 1, len(pts)):
            (x1, y1), (x2, y2) = pts[a], pts[b]
            ex, ey = x2 - x1, y2 - y1
            den = c * ey - s * ex
            if abs(math.hypot(ex, ey) - 1) > 1e-9 or den == 0:
                continue
            t, u = (x1 * ey - y1 * ex) / den, (x1 * s - y1 * c) / den
            if 0 < t < branch and 0 < u < 1:
                ts.append(t)
    ts.sort()
    cuts = [1e-7] + [(ts[k] + ts[k + 1]) / 2 for k in range(len(ts) - 1)] + [branch]
    return "\n".join(f"brittle/crack {a * c:.17g} {a * s:.17g} {b * c:.17g} {b * s:.17g} contact no"
                     for a, b in zip(cuts[:-1], cuts[1:])) + "\n"


def k_eq(lmp, deck, d, theta, branch, integral, rin=2, rout=6):
    inc = os.path.join(d, f"p{theta}_{branch}.inc")
    with open(inc, "w") as f:
        f.write(pieces(theta, branch))
    cmd = [lmp, "-in", deck, "-log", "none", "-var", "kink", str(theta), "-var", "branch", str(branch),
           "-var", "pieces", inc, "-var", "integral", integral, "-var", "rin", str(rin), "-var", "rout", str(rout)]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    m = re.search(r"K_eq ([0-9.eE+-]+) at \(([-0-9.]+) ([-0-9.]+)\), branch tip \(([-0-9.]+) ([-0-9.]+)\)", p.stdout)
    if p.returncode != 0 or not m:
        check(False, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}")
        return None
    v = [float(x) for x in m.groups()]
    # the first rupture is the branch tip's exit: within a bond of the tip
    if math.hypot(v[1] - v[3], v[2] - v[4]) > 1.0:
        check(False, f"theta {theta} b {branch} {integral}: the first rupture at ({v[1]}, {v[2]}) is not the branch tip's")
    return v[0]


def first_order(theta_deg):
    """MTS K_eq of the Cotterell-Rice branch intensities under K_I = 1"""
    t = math.radians(theta_deg)
    c = 0.5 * math.cos(t / 2)
    k1, k2 = c * (1 + math.cos(t)), c * math.sin(t)
    th = 2 * math.atan((k1 - math.sqrt(k1 * k1 + 8 * k2 * k2)) / (4 * k2))
    return math.cos(th / 2) * (k1 * math.cos(th / 2) ** 2 - 1.5 * k2 * math.sin(th))


def exact_keq(src, theta_deg):
    """the MTS K_eq of a branch under K_I = 1 by the finite-element kink functions
    (benchmarks/results/kink_functions/results.json, l -> 0)"""
    import json
    rows = json.load(open(os.path.join(src, "benchmarks", "results", "kink_functions", "results.json")))["extrapolated"]
    r = next(e for e in rows if abs(e["theta_deg"] - theta_deg) < 1e-9)
    k1, k2 = r["F"][0][0], r["F"][1][0]
    th = 2 * math.atan((k1 - math.sqrt(k1 * k1 + 8 * k2 * k2)) / (4 * k2))
    return math.cos(th / 2) * (k1 * math.cos(th / 2) ** 2 - 1.5 * k2 * math.sin(th))


def beam_on_two_ranks(lmp, src, mpiexec, integral):
    """the beam under tip_integral 'integral': the same ruptures on 1 and 2 ranks (atom IDs differ:
    create_atoms numbers them by rank), by step, midpoint and K"""
    records = {}
    with tempfile.TemporaryDirectory() as d:
        for np_ in (1, 2):
            rup = os.path.join(d, f"r{np_}.txt")
            cmd = [lmp, "-in", "in.beam", "-log", "none", "-screen", "none", "-var", "Ld", "22", "-var", "pairs", "track",
                   "-var", "tip_integral", integral, "-var", "hold", "1", "-var", "rule", "worst", "-var", "every", "2000",
                   "-var", "ruptures", rup, "-var", "result", os.path.join(d, "r.json"), "-var", "dump", "no",
                   "-var", "kinktool", "no"]
            if np_ > 1:
                cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(np_)] + cmd
            p = subprocess.run(cmd, cwd=os.path.join(src, "examples", "beam"), capture_output=True, text=True)
            if p.returncode != 0:
                check(False, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}")
                return
            with open(rup) as f:
                records[np_] = [(w[0], w[3], w[4], w[5]) for w in (l.split() for l in f) if w and not w[0].startswith("#")]
    same = records[1] == records[2] and len(records[1]) > 5
    check(same, f"beam L/d 22 under tip_integral {integral}: {len(records[1])} ruptures on 1 rank, {len(records[2])} on 2, "
                f"{'the same' if same else 'not the same'} steps, midpoints and K")


def main():
    lmp, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    deck = os.path.join(src, "tests", "decks", "in.kinked_tip")
    with tempfile.TemporaryDirectory() as d:
        for branch in (3, 1):
            ext = k_eq(lmp, deck, d, 1e-4, branch, "kinked")
            if ext is None:
                continue
            print(f"straight extension by {branch} d: K_eq {ext:.5f}")
            for theta in (40, 60):
                want = ext * first_order(theta)
                domains = DOMAINS if branch == 3 else ((2, 6),)
                got = [k_eq(lmp, deck, d, theta, branch, "kinked", *dom) for dom in domains]
                straight = [k_eq(lmp, deck, d, theta, branch, "straight", *dom) for dom in domains]
                if None in got:
                    continue
                for dom, g in zip(domains, got):
                    check(abs(g / want - 1) < 0.02, f"theta {theta} b {branch} domain {dom[0]}-{dom[1]}: K_eq {g:.5f}, "
                                                    f"first order {want:.5f} ({100 * (g / want - 1):+.2f}%)")
                if len(got) > 1:
                    spread = max(got) / min(got) - 1
                    check(spread < 0.015, f"theta {theta} b {branch}: K_eq over the domains within {100 * spread:.2f}%")
                if branch == 1:
                    # tip_integral kinked/t: the young branch by the exact kink functions and its
                    # parent's T (none in this field)
                    exact = ext * exact_keq(src, theta)
                    g = k_eq(lmp, deck, d, theta, branch, "kinked/t")
                    if g is not None:
                        check(abs(g / exact - 1) < 0.02, f"theta {theta} b 1 kinked/t: K_eq {g:.5f}, exact kink "
                                                         f"functions {exact:.5f} ({100 * (g / exact - 1):+.2f}%)")
                if None not in straight:
                    print(f"      (tip_integral straight: {', '.join(f'{s:.5f}' for s in straight)}; "
                          f"{100 * (max(straight) / want - 1):+.1f}% at most)")
    if len(sys.argv) > 3:
        for integral in ("kinked", "kinked/t"):
            beam_on_two_ranks(lmp, src, sys.argv[3], integral)
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)


if __name__ == "__main__":
    main()
