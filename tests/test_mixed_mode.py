#!/usr/bin/python3
"""Tests of issue 4: the crack-path tool, the beam and the biaxial plate.

    test_mixed_mode.py crack_path
    test_mixed_mode.py beam LAUNCHER SOURCE_DIR
    test_mixed_mode.py biaxial_faces LAUNCHER SOURCE_DIR
    test_mixed_mode.py biaxial_quasi_static LAUNCHER SOURCE_DIR
    test_mixed_mode.py beam_tips LAUNCHER SOURCE_DIR

Exits non-zero, with the reason, on failure.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
import crack_path as cp  # noqa: E402

failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        failures.append(what)


def synthetic(path, tip, axis_deg, kink_deg, n, step0=100, zig=0.3, seed=1):
    """A zigzag path of n ruptures leaving tip at axis+kink, 0.5 d per rupture."""
    rng = np.random.default_rng(seed)
    th = math.radians(axis_deg + kink_deg)
    e = np.array([math.cos(th), math.sin(th)])
    t = np.array([-e[1], e[0]])
    rows = []
    for k in range(n):
        p = np.asarray(tip) + 0.5 * (k + 1) * e + zig * (-1) ** k * t + rng.normal(0, 0.02, 2)
        rows.append((step0 + 7 * k, 1000 + k, 2000 + k, p[0], p[1], 1.01, 1.01, 1000 + k, 3000 + k))
    with open(path, "a") as f:
        for r in rows:
            f.write("%d %d %d %.10g %.10g %.10g %.10g %d %d\n" % r)


def test_crack_path():
    with tempfile.TemporaryDirectory() as d:
        rup = os.path.join(d, "ruptures.txt")
        with open(rup, "w") as f:
            f.write("# BRITTLE-DEM ruptures: step id1 id2 xmid ymid K_tt K_tt/K_IC disk other\n")
        # tip 1: axis +y, kink -40 deg (towards +x); tip 2: axis 210 deg, kink -70 deg
        synthetic(rup, (10.0, 20.0), 90.0, -40.0, 30)
        synthetic(rup, (-30.0, -10.0), 210.0, -70.0, 30, step0=105, seed=2)
        # a rupture behind tip 1, 5 d from it: in the kink (all midpoints within
        # the radius), not in the kink ahead of the tip
        with open(rup, "a") as f:
            f.write("150 1 2 10.2 15.0 1.0 1.0 1 3\n")
        ser = os.path.join(d, "series.txt")
        with open(ser, "w") as f:
            f.write("# test: step time P\n")
            for s in range(0, 400, 5):
                f.write(f"{s} {s * 0.002} {1.0 + 0.01 * s}\n")
        r = cp.read_ruptures(rup)
        check(len(r["x"]) == 61, f"reads 61 ruptures ({len(r['x'])})")
        series = cp.read_series(ser)
        res = cp.analyse(r, [(10.0, 20.0, 90.0), (-30.0, -10.0, 210.0)], radius=6.0,
                         annulus=(3.0, 12.0), series=series)
        k1, k2 = res[0]["kink_ahead_deg"], res[1]["kink_deg"]
        check(abs(k1 + 40.0) < 1.0, f"kink ahead of tip 1 = {k1} (want -40 +/- 1)")
        check(abs(k2 + 70.0) < 1.0, f"kink at tip 2 = {k2} (want -70 +/- 1)")
        p1 = np.column_stack([r["x"], r["y"]]) - [10.0, 20.0]
        near1 = p1[np.hypot(p1[:, 0], p1[:, 1]) <= 6.0]
        want = -math.degrees(math.atan2(near1[:, 0].mean(), near1[:, 1].mean()))
        check(len(near1) == 12 and abs(res[0]["kink_deg"] - want) < 1e-3,
              f"kink at tip 1 over all {res[0]['n_kink']} midpoints within 6 d = {res[0]['kink_deg']} "
              f"(want {want:.3f}, 12 midpoints)")
        check(res[0]["kink_unit_mean_deg"] is not None, "the circular-mean kink is reported")
        # an L-shaped path: 4 ruptures straight ahead, then 4 at 90 deg, 4 d away:
        # the mean vector and the mean of unit vectors weigh them differently
        lp = np.array([[0.0, 1.0], [0.0, 2.0], [0.0, 3.0], [0.0, 4.0],
                       [1.0, 4.0], [2.0, 4.0], [3.0, 4.0], [4.0, 4.0]])
        kv, _ = cp.kink(lp, (0.0, 0.0), 90.0, 10.0)
        ku = cp.kink_of_unit_vectors(lp, (0.0, 0.0), 90.0, 10.0)
        mv = lp.mean(axis=0)
        mu = (lp / np.hypot(lp[:, 0], lp[:, 1])[:, None]).mean(axis=0)
        check(abs(kv + math.degrees(math.atan2(mv[0], mv[1]))) < 1e-9, f"mean-vector kink {kv}")
        check(abs(ku + math.degrees(math.atan2(mu[0], mu[1]))) < 1e-9, f"unit-mean kink {ku}")
        # rupture k lies at sqrt((0.5 (k+1))^2 + 0.3^2): 11 of them within 6 d
        check(res[0]["n_kink_ahead"] == 11, f"11 ruptures within 6 d ahead of tip 1 ({res[0]['n_kink_ahead']})")
        check(abs(res[0]["dir_annulus_from_axis_deg"] + 40.0) < 1.5,
              f"annulus direction at tip 1 = {res[0]['dir_annulus_from_axis_deg']} (want -40)")
        check(abs(res[1]["dir_annulus_from_x_deg"] - (210.0 - 70.0)) < 1.5,
              f"annulus direction from +x at tip 2 = {res[1]['dir_annulus_from_x_deg']} (want 140)")
        poly = np.array(res[0]["polyline"])
        check(np.allclose(poly[0], [10.0, 20.0]), "polyline starts at the tip")
        e = np.array([math.cos(math.radians(50.0)), math.sin(math.radians(50.0))])
        off = np.abs((poly - poly[0]) @ np.array([-e[1], e[0]]))
        check(len(poly) > 10 and off.max() < 0.4, f"polyline follows the path ({len(poly)} points, off by <= {off.max():.2f})")
        h = res[0]["history"]
        check(all(np.diff(h["length"]) >= 0), "crack length never decreases")
        check(abs(h["length"][-1] - math.hypot(15.0 * math.cos(math.radians(50)), 15.0 * math.sin(math.radians(50)))) < 0.5,
              f"final length of tip 1 about 15 ({h['length'][-1]})")
        # joined on step: rupture at step 107 -> series step 105, P = 2.05
        k = h["step"].index(107)
        check(abs(h["load"][k] - 2.05) < 1e-9, f"load joined on step ({h['load'][k]})")
        # the command line and its LAMMPS include file
        inc = os.path.join(d, "k.inc")
        out = subprocess.run([sys.executable, os.path.join(HERE, "..", "python", "crack_path.py"), rup,
                              "--tip", "10", "20", "90", "--radius", "6", "--lammps", inc, "--json",
                              os.path.join(d, "o.json"), "--series", ser], capture_output=True, text=True)
        check(out.returncode == 0, "command line runs")
        txt = open(inc).read()
        check("variable kink string -" in txt, "include file defines the kink")
        js = json.load(open(os.path.join(d, "o.json")))
        check(abs(js["tips"][0]["kink_deg"] - res[0]["kink_deg"]) < 1e-6, "JSON kink = module kink")
        # crack faces: a synthetic bond dump across a segment
        atoms = {"id": np.array([1, 2, 3, 4]), "x": np.array([0.0, 0.999, 5.0, 6.0]), "y": np.zeros(4)}
        bonds = {"id1": np.array([1, 3]), "id2": np.array([2, 4]), "dist": np.array([0.999, 1.0]),
                 "engpot": np.array([0.5e4 * 1e-6, 0.0]), "force": np.array([10.0, 0.0])}
        fc = cp.crack_faces(bonds, atoms, [0.5, -1.0, 0.5, 1.0])
        check(fc["n"] == 1 and abs(fc["overlap"] - 0.001) < 1e-9 and fc["tension"] == 0.0 and fc["shear_energy"] < 1e-12,
              f"crack faces of a synthetic dump: {fc}")
        bonds["engpot"][0] += 0.3    # shear energy: detected
        bonds["force"][0] = -5.0     # tension: detected
        fc = cp.crack_faces(bonds, atoms, [0.5, -1.0, 0.5, 1.0])
        check(abs(fc["shear_energy"] - 0.3) < 1e-9 and fc["tension"] == 5.0, "shear and tension across a crack are detected")


def lmp(launcher, deck, work, *vars_, screen=False):
    """Run the deck with -var NAME VALUE for each pair; return its screen output
    (empty unless screen)."""
    cmd = [launcher, "-in", deck, "-log", "none"] + ([] if screen else ["-screen", "none"])
    for k, v in vars_:
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}:\n{p.stdout[-3000:]}{p.stderr[-3000:]}")
    return p.stdout


def test_crack_path_units():
    """The crack-path picture in any units (issue 19): the disk diameter comes
    from the data (a hexagonal lattice of spacing 1 and of 1 mm), so markers,
    margins and the scale bar follow it; the kink is the same in both units."""
    import matplotlib.pyplot as plt
    for d in (1.0, 1.0e-3):
        xs, ys = np.meshgrid(np.arange(40.0), np.arange(30.0))
        x = (xs + 0.5 * (ys % 2)) * d
        y = ys * (math.sqrt(3.0) / 2.0) * d
        atoms = {"x": x.ravel(), "y": y.ravel()}
        got = cp.disk_diameter(atoms)
        check(abs(got / d - 1.0) < 1e-9, f"disk diameter from a lattice of spacing {d:g}: {got:.6g}")
        with tempfile.TemporaryDirectory() as t:
            rup = os.path.join(t, "ruptures.txt")
            with open(rup, "w") as f:
                f.write("# BRITTLE-DEM ruptures: step id1 id2 xmid ymid K_tt K_tt/K_IC disk other\n")
            synthetic(rup, (10.0, 10.0), 90.0, -40.0, 20)
            r = cp.read_ruptures(rup)
            r["x"], r["y"] = r["x"] * d, r["y"] * d
            got_r = cp.disk_diameter(None, r)
            res = cp.analyse(r, [(10.0 * d, 10.0 * d, 90.0)], radius=6.0 * d, bin_width=d)
            png = os.path.join(t, "path.png")
            seen = {}
            scatter = plt.Axes.scatter

            def spy(ax, *a, **k):    # the marker sizes the picture asks for
                seen.setdefault("s", []).append(k.get("s"))
                return scatter(ax, *a, **k)
            plt.Axes.scatter = spy
            try:
                cp.picture(png, r, None, res, atoms, units="m" if d < 1 else None)
            finally:
                plt.Axes.scatter = scatter
            if d == 1.0:
                sizes_reduced, kink_reduced = seen["s"], res[0]["kink_deg"]
            else:
                check(os.path.getsize(png) > 1000 and np.allclose(seen["s"], sizes_reduced),
                      f"picture in metres: marker sizes {seen['s']} = those in d {sizes_reduced}")
                check(abs(res[0]["kink_deg"] - kink_reduced) < 1e-9,
                      f"kink in metres {res[0]['kink_deg']} = in d {kink_reduced}")
            check(0.5 < got_r / d < 2.0, f"disk diameter from the ruptures alone: {got_r:.3g} (d {d:g})")


def midpoints(path):
    """The rupture midpoints (x, y) of a rupture file, in its order."""
    r = cp.read_ruptures(path)
    return np.column_stack([r["x"], r["y"]])


def last_json(path):
    with open(path) as f:
        return json.loads(f.read().strip().splitlines()[-1])


def test_beam(launcher, src):
    """L/d 22, lean away (MODEL.md 6's tip at this size): the dynamic runs at two rates
    (40 and 80 transits) extrapolate to the model's own quasi-static first-rupture
    load (static mode of the same deck), within 1%; that load is within the LEFM
    band of the issue (+/- 12%); the crack kinks towards the load (negative angle)
    by 20-60 degrees."""
    deck = os.path.join(src, "examples", "beam", "in.beam")
    tool = os.path.join(src, "python", "crack_path.py")
    with tempfile.TemporaryDirectory() as d:
        res = os.path.join(d, "r.jsonl")
        for T in (40, 80):
            lmp(launcher, deck, d, ("Ld", 22), ("lean", "away"), ("transits", T), ("tool", tool), ("result", res),
                ("dump", "no"))
        lmp(launcher, deck, d, ("Ld", 22), ("lean", "away"), ("mode", "static"), ("result", res))
        lines = [json.loads(x) for x in open(res).read().split("\n") if x.strip()]
        fast, slow, static = lines
        ext = 2 * slow["ratio_first"] - fast["ratio_first"]
        print(f"beam L/d 22: first rupture P/P_ref {fast['ratio_first']:.4f} (40 transits), "
              f"{slow['ratio_first']:.4f} (80), extrapolated {ext:.4f}; static {static['ratio']:.4f}; "
              f"P_max/P_ref {slow['ratio']:.4f}; kink {slow['kink_deg']} deg")
        check(abs(ext / static["ratio"] - 1) < 0.01, f"rate-extrapolated first-rupture load {ext:.4f} = static {static['ratio']:.4f} within 1%")
        check(fast["ratio_first"] > slow["ratio_first"] > static["ratio"] * 0.995, "the rate error is positive and shrinks with the rate")
        check(abs(static["ratio"] - 1) < 0.12, f"static P_first/P_ref {static['ratio']:.4f} within 12% of LEFM")
        check(abs(static["kmax_x"] - slow["xc"]) < 2.0 and abs(static["kmax_y"] - slow["ytip"]) < 2.0,
              "the largest K_tt is at the crack tip")
        k = slow["kink_deg"]
        check(isinstance(k, (int, float)) and -60.0 < k < -20.0, f"kink {k} deg: towards the load, 20-60 deg")


def test_biaxial_faces(launcher, src):
    """A compressed inclined crack (Sigma_x/Sigma_y = -6, alpha 60: normal stress
    on the crack -0.75 Sigma_y): the broken bonds across it carry no tension and
    no shear, and their overlap is of the order of the far-field strain, far
    below that of the same plate whose broken bonds have no contact; the same
    with brittle/crack's face contacts (their overlap: across the face)."""
    deck = os.path.join(src, "examples", "biaxial", "in.biaxial")
    tool = os.path.join(src, "python", "crack_path.py")
    out = {}
    with tempfile.TemporaryDirectory() as d:
        for contact in ("yes", "no", "face"):
            res = os.path.join(d, f"r{contact}.jsonl")
            lmp(launcher, deck, d, ("Ld", 22), ("Sratio", -6), ("contact", contact), ("tool", tool),
                ("result", res), ("transits", 20))
            out[contact] = last_json(res)
    y, n = out["yes"], out["no"]
    print(f"contact yes: overlap {y['overlap']}, tension {y['ftension']}, shear energy {y['eshear']} "
          f"over {y['nfaces']} bonds; contact no: overlap {n['overlap']}")
    check(y["nfaces"] > 10, "bonds across the crack found")
    check(y["ftension"] == 0.0, "no tension across the crack")
    check(y["eshear"] < 1e-9, "no shear across the crack")
    check(y["overlap"] < 0.2 * n["overlap"], "contacts keep the overlap far below that without contact")
    check(y["overlap"] < 0.01, "overlap below 1% of d")
    f = out["face"]
    print(f"contact face: interpenetration across the face {f['overlap']}, tension {f['ftension']}")
    check(f["ftension"] == 0.0, "face contacts: no tension across the crack")
    check(f["overlap"] < 0.2 * n["overlap"] and f["overlap"] < 0.01,
          "face contacts keep the faces from interpenetrating")
    # the default, contact auto: face contacts where the far field presses the faces
    # together (Sratio -6 here), none at pure shear (Sratio -tan^2 alpha = -3) or in tension
    with tempfile.TemporaryDirectory() as d:
        for R, want in ((-6, "face"), (0, "no"), (-2, "no")):
            res = os.path.join(d, f"auto{R}.jsonl")
            lmp(launcher, deck, d, ("Ld", 22), ("Sratio", R), ("kinktool", "no"), ("dump", "no"),
                ("result", res), ("transits", 20), ("strain", 0.5))
            got = last_json(res)["crack_contact"]
            check(got == want, f"contact auto at Sratio {R}: the pre-crack's contact is {got} (want {want})")


def test_biaxial_quasi_static(launcher, src):
    """The biaxial deck (its defaults: rule worst, every 400) against the exact
    quasi-static path of the same plate (benchmarks/static_reference.py, the linear
    lattice solved rupture by rupture), L/d 22: at each tip the first 6 ruptures are
    the same bonds in the same order (later ones near the tips have nearly equal
    loads and may swap), and the kinks over 0.05 L agree within 0.5 deg. This
    guards that the deck and the solver build the same plate, crack and walls (a
    tie in placing the crack once put them 180 degrees apart at this size) and
    that the deck's growth follows the exact path. At this size rule all, every 1
    follows it too; where it does not (L/d 88) is the README's benchmark, 4 min."""
    sys.path.insert(0, os.path.join(src, "benchmarks"))
    import static_reference as sr
    deck = os.path.join(src, "examples", "biaxial", "in.biaxial")
    tool = os.path.join(src, "python", "crack_path.py")
    with tempfile.TemporaryDirectory() as d:
        res = os.path.join(d, "r.jsonl")
        lmp(launcher, deck, d, ("Ld", 22), ("tool", tool), ("result", res))
        dyn = last_json(res)
        st = sr.run_biaxial(sr.main_parser().parse_args(["biaxial", "--Ld", "22", "--ruptures", "30", "--out", d]))
        dyn_mid, st_mid = (midpoints(os.path.join(d, f)) for f in ("ruptures.txt", "ruptures_static.txt"))
    centre = np.array([0.5 * (dyn["x1"] + dyn["x2"]), 0.5 * (dyn["y1"] + dyn["y2"])])
    t = np.array([dyn["x2"] - dyn["x1"], dyn["y2"] - dyn["y1"]])
    for k, name in ((1, "upper"), (-1, "lower")):
        a = dyn_mid[k * ((dyn_mid - centre) @ t) > 0][:6]
        b = st_mid[k * ((st_mid - centre) @ t) > 0][:6]
        same = len(a) == len(b) == 6 and np.abs(a - b).max() < 0.01
        check(same, f"{name} tip: the first 6 ruptures are those of the exact static path, in its order")
    for key in ("kink1_deg", "kink2_deg"):
        check(abs(dyn[key] - st[key]) < 0.5, f"{key}: deck {dyn[key]}, exact static {st[key]}")
    print(f"first rupture Sigma_y sqrt(L): deck {dyn['value_first']:.4f} (40 transits), exact static {st['first']:.4f}")


def test_beam_tips(launcher, src):
    """in.beam and benchmarks/static_reference.py build the same crack line and tip
    (x_c, y_tip) for both lattices and both leans over a range of L/d, odd and even."""
    import re
    sys.path.insert(0, os.path.join(src, "benchmarks"))
    import static_reference as sr
    deck = os.path.join(src, "examples", "beam", "in.beam")
    pat = re.compile(r"brittle/crack: \d+ bonds cut by \(([-\d.e]+) -5\)-\(([-\d.e]+) ([-\d.e]+)\)")
    with tempfile.TemporaryDirectory() as d:
        for L in (11, 15, 22, 33, 44, 57, 88):
            for phi in ("0", "PI/6"):
                for lean in ("load", "away"):
                    out = lmp(launcher, deck, d, ("Ld", L), ("phi", phi), ("lean", lean), ("guard", 0),
                              ("ramp", 1e-9), ("kinktool", "no"), ("dump", "no"), screen=True)    # 0 steps
                    m = pat.search(out)
                    x, y = sr.beam_tip(L, phi != "0", "gap", lean)
                    ok = m is not None and abs(float(m.group(1)) - x) < 1e-9 and abs(float(m.group(3)) - y) < 1e-9
                    check(ok, f"L/d {L} phi {phi} lean {lean}: deck {m.groups() if m else None}, "
                              f"solver x_c {x:.6f} y_tip {y:.6f}")
        # any other angle: the crack line x = 0.3 L up to the tip (0.3 L, 0.5 L), the
        # centroid of a lattice triangle (in.beam's general conventions)
        for L in (22, 44):
            for phi in ("PI/24", "0.3"):
                out = lmp(launcher, deck, d, ("Ld", L), ("phi", phi), ("guard", 0), ("ramp", 1e-9),
                          ("kinktool", "no"), ("dump", "no"), screen=True)
                m = pat.search(out)
                ok = m is not None and abs(float(m.group(1)) - 0.3 * L) < 1e-9 and \
                    abs(float(m.group(3)) - 0.5 * L) < 1e-9 and int(out.split(" bonds cut by")[0].split()[-1]) > 0
                check(ok, f"L/d {L} phi {phi}: crack {m.groups() if m else None}, want x_c {0.3 * L:g} y_tip {0.5 * L:g}")
        # bad values stop the deck with its own message, naming the variable
        for name, bad in (("ramp", 0), ("transits", -1), ("visc", -0.1), ("lean", "up"),
                          ("mode", "fast")):
            p = subprocess.run([launcher, "-in", deck, "-log", "none", "-var", name, str(bad)], cwd=d,
                               capture_output=True, text=True)
            said = f"in.beam: {name} must be"
            check(p.returncode != 0 and said in p.stdout, f"{name} {bad}: exit {p.returncode}, "
                  f"{'says' if said in p.stdout else 'does not say'} '{said}'")


if __name__ == "__main__":
    what = sys.argv[1]
    if what == "crack_path":
        test_crack_path_units()
    if what == "crack_path":
        test_crack_path()
    elif what == "beam":
        test_beam(sys.argv[2], sys.argv[3])
    elif what == "biaxial_faces":
        test_biaxial_faces(sys.argv[2], sys.argv[3])
    elif what == "beam_tips":
        test_beam_tips(sys.argv[2], sys.argv[3])
    elif what == "biaxial_quasi_static":
        test_biaxial_quasi_static(sys.argv[2], sys.argv[3])
    else:
        sys.exit(f"unknown test {what}")
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")
