#!/usr/bin/python3
"""Orientation study (issue 14): strength and crack path against the lattice angle.

Runs the panel (MT and DENT, a/L = 4/22) and beam decks with the exact
quasi-static solver (brittle/quasistatic) at phi = k pi/24, k = 0..4, for
each criterion variant (fix brittle/break pairs intact = the paper's, tip),
and writes one JSON line per run to benchmarks/results/orientation/runs.jsonl
(runs already there are skipped, so an interrupted study resumes). Then
`report` prints the tables and draws orientation.png.

    /usr/bin/python3 benchmarks/orientation.py run [--jobs 2] [--sizes 44 88 176]
    /usr/bin/python3 benchmarks/orientation.py report

Per run: the peak Sigma_max sqrt(L)/K_IC (panels) or P_max/P_ref (beam), the
value at the first rupture, their ratio (1: no arrest), the error against
LEFM; panels: the largest distance of a rupture from the crack line over
growth of 0.25 L beyond each tip (mode-I path, in d); beam: the kink over
0.15 L (python/crack_path.py) against the MTS -41.4 deg.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results", "orientation")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep import load_runs, private_deck, run_all    # noqa: E402

ANGLES = [("0", 0), ("PI/24", 1), ("PI/12", 2), ("PI/8", 3), ("PI/6", 4)]
PAIRS = ["intact", "tip", "track"]
MTS_KINK = -41.4
DECKS = {"mt": "examples/tension-panel/in.panel", "dent": "examples/tension-panel/in.panel",
         "beam": "examples/beam/in.beam", "biaxial": "examples/biaxial/in.biaxial",
         "hole": "examples/hole/in.hole_study"}
HOLE_RADII = (10, 20)    # the hole's cases: its radius in d in place of L/d
BIAXIAL_KINK = -70.5    # MTS, pure mode II
# the beam's MTS kink from its K_II/K_I = 0.355 measured by the interaction
# integral (pairs track, L/d 176, domains 2-6, 4-12 and 8-24 d: 0.359, 0.356,
# 0.354), against MODEL.md 5.2's 0.529 from the paper's formulas; the
# crack-opening displacement gives 0.39-0.43 (-34.8..-36.8 deg,
# benchmarks/beam_mode_mixity.py). A continuum FE of the deck's geometry
# (benchmarks/beam_fe.py) gives 0.348 (-32.3) with point supports and
# 0.350-0.356 (-32.45..-32.8) with the deck's support patches at L/d 176
# (L/d 88: 0.354-0.371, -32.7..-33.7): the paper's formulas hold for a crack
# far from the beam's end, not 0.4 L from it.
BEAM_KINK_MEASURED = -32.7
BEAM_KINK_FE = -32.3


def lefm_growth():
    """the continuum crack growth's kink measures (benchmarks/fe_growth.py, da -> 0), if run:
    {"beam": {"nominal"|"88"|"176": (deg, correction)}, "biaxial": [(right), (left)]}"""
    path = os.path.join(ROOT, "benchmarks", "results", "fe_growth", "results.json")
    if not os.path.exists(path):
        return None
    import fe_growth
    with open(path) as f:
        return fe_growth.limits(json.load(f))


def key(scene, Ld, phi, pairs):
    return f"{scene}-Ld{Ld}-phi{phi}-pairs{pairs}".replace("/", "_")


def cases(sizes):
    for R in HOLE_RADII:
        for phi, _ in ANGLES:
            for pairs in PAIRS:
                yield "hole", R, phi, pairs
    for Ld in sizes:
        for scene in ("mt", "dent", "beam", "biaxial"):
            if scene == "biaxial" and Ld > 88:
                continue
            for phi, _ in ANGLES:
                for pairs in PAIRS:
                    yield scene, Ld, phi, pairs


def deck_vars(scene, Ld, phi, pairs, tmp):
    v = {"solver": "quasistatic", "Ld": Ld, "phi": phi, "pairs": pairs}
    if scene == "hole":
        v = {"solver": "quasistatic", "R": Ld, "phi": phi, "pairs": pairs, "nmax": 6 * Ld,
             "pathinc": os.path.join(tmp, "hole_path.inc")}
    elif scene == "biaxial":
        v.update(lattice=os.path.join(tmp, "lattice.dump"), bonds=os.path.join(tmp, "bonds.txt"),
                 kinkfile=os.path.join(tmp, "kink.inc"), pathfile=os.path.join(tmp, "path.json"),
                 series=os.path.join(tmp, "series.txt"))
    elif scene == "beam":
        v.update(rule="worst", contact="no", crackcontact="no", nmax=90, stop=1.0,
                 kinkfile=os.path.join(tmp, "kink.inc"), pathfile=os.path.join(tmp, "path.json"),
                 series=os.path.join(tmp, "series.txt"))
    else:
        # the whole crack path at L/d <= 88; the strength alone beyond
        v.update(scene=scene, aL="4/22", drop=0.9 if Ld > 88 else 0.1)
    return v


def run_one(launcher, scene, Ld, phi, pairs, workdir, extra=None):
    tmp = tempfile.mkdtemp(dir=workdir)
    result = os.path.join(tmp, "result.json")
    ruptures = os.path.join(tmp, "ruptures.txt")
    deck = private_deck(DECKS[scene], workdir)
    v = deck_vars(scene, Ld, phi, pairs, tmp)
    v.update(result=result, ruptures=ruptures, **(extra or {}))
    cmd = [launcher, "-in", deck, "-log", os.path.join(tmp, "log.lammps"), "-screen", "none"]
    for name, value in v.items():
        cmd += ["-var", name, str(value)]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    t0 = time.time()
    p = subprocess.run(cmd, cwd=os.path.join(ROOT, os.path.dirname(DECKS[scene])), capture_output=True,
                       text=True, env=env)
    if p.returncode != 0 or not os.path.exists(result):
        log = open(os.path.join(tmp, "log.lammps")).read()[-2000:] if os.path.exists(
            os.path.join(tmp, "log.lammps")) else p.stdout[-2000:]
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{log}")
    with open(result) as f:
        line = json.loads(f.read().strip().splitlines()[-1])
    if scene == "hole":
        line["Ld"] = Ld
    line.update(key=key(scene, Ld, phi, pairs), scene=scene, phi_name=phi, pairs=pairs,
                wall_s=round(time.time() - t0, 2))
    if scene in ("mt", "dent"):
        line["path_dev_d"] = panel_path_deviation(ruptures, os.path.join(tmp, "log.lammps"), scene,
                                                  Ld)
    return line


def panel_path_deviation(ruptures, log, scene, Ld):
    """Largest distance (in d) of a rupture midpoint from the crack line, over the
    ruptures within 0.25 L of growth beyond a tip, while the crack is a mode-I crack:
    before the first crack has cut through the body (come within 2 d of a side
    of an MT panel, or of the other notch's tip of a DENT panel); after that the remaining
    ligament bends, and its crack is mixed-mode. None if no tip grew 0.2 L by then."""
    yc, cracks = None, []
    with open(log) as f:
        for line in f:
            w = line.split()
            if len(w) >= 5 and w[0] == "brittle/crack" and "$" not in line and "\"" not in line:
                cracks.append((float(w[1]), float(w[3])))
                yc = float(w[2])
    if scene == "mt" and len(cracks) == 1:
        xl, xr = cracks[0]
    elif scene == "dent" and len(cracks) == 2:
        xl, xr = cracks[0][1], cracks[1][0]
    else:
        return None
    if yc is None:
        return None
    L = float(Ld)
    rows = []
    with open(ruptures) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                w = line.split()
                rows.append((float(w[3]), float(w[4])))
    worst, reach = 0.0, [0.0, 0.0]
    front = [xl, xr]    # the two crack fronts; a rupture moves the nearer one
    for x, y in rows:
        side = 0 if abs(x - front[0]) <= abs(x - front[1]) else 1
        front[side] = (min if (scene == "mt") == (side == 0) else max)(front[side], x)
        # through: a front within 2 d (the tip's zone) of an MT panel's side,
        # or of the other front of a DENT panel
        if (scene == "mt" and (front[0] < 2.0 or front[1] > L - 2.0)) or (
                scene == "dent" and front[1] - front[0] < 2.0):
            break
        # growth beyond the tips: mt grows outwards from xl, xr; dent inwards
        beyond = (xl - x, x - xr) if scene == "mt" else (x - xl, xr - x)
        for side in (0, 1):
            if 0.0 < beyond[side] <= 0.25 * L:
                worst = max(worst, abs(y - yc))
                reach[side] = max(reach[side], beyond[side])
    if max(reach) < 0.2 * L:
        return None    # no tip grew far enough before the body was cut through
    return round(worst, 4)


def measure(args):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, "runs.jsonl")
    have = load_runs(path)
    todo = [c for c in cases(args.sizes) if key(*c) not in have]
    print(f"{len(todo)} runs to do, {args.jobs} at a time", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for c in todo:    # the decks' private copies, before any case runs
            private_deck(DECKS[c[0]], tmp)
        failed = run_all(todo, lambda c: run_one(args.launcher, *c, tmp), path, args.jobs, lambda c: key(*c),
                         lambda n, _, line: print(f"[{n}/{len(todo)}] {line['key']}: {summary(line)} "
                                               f"({line['wall_s']} s)", flush=True))
    return 1 if failed else 0


def summary(r):
    if r["scene"] == "hole":
        return (f"first rupture {r['first_dy']} d from the equator at Sigma {r['value']:.4f} "
                f"(Kirsch {r['reference']:.4f}), within 2R: {r['near']} ruptures, farthest {r['dymax']} d")
    if r["scene"] == "biaxial":
        return (f"kinks {r['kink1_deg']} / {r['kink2_deg']} deg, peak {r['value']:.4f}, "
                f"first {r['value_first']:.4f}")
    if r["scene"] == "beam":
        return (f"P_max/P_ref {r['ratio']:.4f}, first {r['ratio_first']:.4f}, "
                f"kink {r['kink_deg']} deg")
    return (f"Sigma_max {r['value']:.4f} (LEFM {r['reference']:.4f}, {100 * r['error']:+.1f}%), "
            f"peak/first {r['value'] / r['value_first']:.4f}, path {r.get('path_dev_d')} d")


def report(args):
    runs = load_runs(os.path.join(RESULTS, "runs.jsonl"))
    sizes = sorted({int(r["Ld"]) for r in runs.values() if r["scene"] not in ("hole", "biaxial")})
    # the biaxial plate also at larger sizes, where 0.05 L spans more lattice steps
    bsizes = sorted({int(r["Ld"]) for r in runs.values() if r["scene"] == "biaxial"})
    table = {}
    for r in runs.values():
        table[(r["scene"], int(r["Ld"]), r["phi_name"], r["pairs"])] = r
    out = {"panels": [], "beam": []}
    for scene in ("mt", "dent"):
        for pairs in PAIRS:
            for Ld in sizes:
                base = table.get((scene, Ld, "0", pairs))
                cells = []
                for phi, _ in ANGLES:
                    r = table.get((scene, Ld, phi, pairs))
                    if not r:
                        cells.append("-")
                        continue
                    vs0 = r["value"] / base["value"] - 1.0 if base else float("nan")
                    arrest = r["value"] / r["value_first"] - 1.0
                    cells.append(f"{r['value']:.4f} ({100 * vs0:+.1f}%, {100 * arrest:+.1f}%, "
                                 f"{r.get('path_dev_d')})")
                    out["panels"].append(dict(scene=scene, pairs=pairs, Ld=Ld, phi=phi,
                                              value=r["value"], value_first=r["value_first"],
                                              reference=r["reference"], vs_phi0=vs0,
                                              peak_over_first=arrest + 1.0,
                                              path_dev_d=r.get("path_dev_d")))
                print(f"{scene} pairs {pairs} L/d {Ld}: " + " | ".join(cells))
    for pairs in PAIRS:
        for Ld in sizes:
            cells = []
            for phi, _ in ANGLES:
                r = table.get(("beam", Ld, phi, pairs))
                if not r:
                    cells.append("-")
                    continue
                kink = float(r["kink_deg"]) if r["kink_deg"] not in (None, "none") else float("nan")
                cells.append(f"{kink:.1f} ({r['ratio']:.3f})")
                out["beam"].append(dict(pairs=pairs, Ld=Ld, phi=phi, kink_deg=kink,
                                        kink_error_deg=kink - MTS_KINK, ratio=r["ratio"],
                                        ratio_first=r["ratio_first"]))
            print(f"beam pairs {pairs} L/d {Ld}: kink deg (P_max/P_ref) " + " | ".join(cells))
    out["hole"] = []
    for pairs in PAIRS:
        for R in HOLE_RADII:
            for phi, _ in ANGLES:
                r = table.get(("hole", R, phi, pairs))
                if r:
                    num = lambda v: float(v) if v not in (None, "none") else float("nan")
                    out["hole"].append(dict(pairs=pairs, R=R, phi=phi, first_dy=num(r["first_dy"]),
                                            dymax=num(r["dymax"]), near=r["near"], value=r["value"],
                                            reference=r["reference"]))
    out["biaxial"] = []
    out["biaxial_sizes"] = bsizes
    for pairs in PAIRS:
        for Ld in bsizes:
            for phi, _ in ANGLES:
                r = table.get(("biaxial", Ld, phi, pairs))
                if r:
                    k = [float(r[f"kink{t}_deg"]) if r[f"kink{t}_deg"] not in (None, "none") else float("nan")
                         for t in (1, 2)]
                    out["biaxial"].append(dict(pairs=pairs, Ld=Ld, phi=phi, kink1_deg=k[0], kink2_deg=k[1],
                                               value=r["value"], value_first=r["value_first"]))
    with open(os.path.join(RESULTS, "summary.json"), "w") as f:
        json.dump(out, f, indent=1)
    growth = lefm_growth()
    figure(out, sizes, growth)
    with open(os.path.join(RESULTS, "section.md"), "w") as f:
        f.write("\n".join(section(out, sizes, growth)) + "\n")


def section(out, sizes, growth):
    """REPORT.md's orientation section (benchmarks/report.py includes it); growth: lefm_growth()'s
    LEFM references, or None."""
    heads = " | ".join(f"phi = {phi}" for phi, _ in ANGLES)
    L = ["", "## Orientation", "",
         "The panels and the beam at the lattice angles phi = k pi/24, k = 0..4, with the exact "
         "quasi-static solver, for fix brittle/break's `pairs intact` (the paper's criterion), "
         "`pairs tip` (a pair with one broken bond reads its disk's mean stress) and `pairs track` "
         "(crack tips by the interaction integral and the MTS criterion, exits along the ideal "
         "line; `doc/fix_brittle_break.rst`): `/usr/bin/python3 benchmarks/orientation.py run` "
         "then `report`. Panels: the peak Sigma_max sqrt(L)/K_IC, then (its deviation from phi = 0; "
         "peak over first rupture - 1, an arrest where large; the largest distance in d of a "
         "rupture from the crack line over 0.25 L of growth beyond a tip while the crack is in "
         "mode I, i.e. until a front comes within 2 d of cutting the body through; - where no tip "
         "grew 0.2 L by then or the run stopped earlier: L/d 176 runs stop at 0.9 of the peak).", "",
         "![strength and kink against phi](benchmarks/results/orientation/orientation.png)", "",
         f"| case | pairs | L/d | {heads} |", "|---|---|---|" + "---|" * len(ANGLES)]
    for scene in ("mt", "dent"):
        for pairs in PAIRS:
            for Ld in sizes:
                cells = []
                for phi, _ in ANGLES:
                    p = next((q for q in out["panels"] if q["scene"] == scene and q["pairs"] == pairs
                              and q["Ld"] == Ld and q["phi"] == phi), None)
                    if p is None:
                        cells.append("")
                        continue
                    dev = "-" if p["path_dev_d"] is None else f"{p['path_dev_d']:.1f}"
                    cells.append(f"{p['value']:.4f} ({100 * p['vs_phi0']:+.1f}%; "
                                 f"{100 * (p['peak_over_first'] - 1):+.1f}%; {dev})")
                L.append(f"| {scene.upper()} 4/22 | {pairs} | {Ld} | " + " | ".join(cells) + " |")
    growth_note = ""
    if growth and growth["beam"]:
        gb = growth["beam"]
        growth_note = (" The same measure on the continuum crack's grown path (LEFM, MTS at every step, "
                       "\"Continuum crack growth\" below): " +
                       ", ".join(f"{gb[k][0]:.1f} ({'nominal geometry' if k == 'nominal' else 'built at L/d ' + k})"
                                 for k in ("nominal", "88", "176") if k in gb) +
                       "; the crack turns by a further 3 deg right after its kink, then slowly back.")
    L += ["", f"Beam: the kink over 0.15 L in degrees (MTS {MTS_KINK} from MODEL.md 5.2's K formulas; "
          f"{BEAM_KINK_MEASURED} from the K_II/K_I that the interaction integral measures on this "
          f"geometry; {BEAM_KINK_FE} from a continuum finite-element solution of the deck's geometry, "
          "-32.45 to -32.8 with its support patches at L/d 176 and -32.7 to -33.7 at L/d 88, "
          "`benchmarks/beam_fe.py`), then (P_max/P_ref)." + growth_note, "",
          f"| pairs | L/d | {heads} |", "|---|---|" + "---|" * len(ANGLES)]
    for pairs in PAIRS:
        for Ld in sizes:
            cells = []
            for phi, _ in ANGLES:
                b = next((q for q in out["beam"] if q["pairs"] == pairs and q["Ld"] == Ld
                          and q["phi"] == phi), None)
                cells.append("" if b is None else f"{b['kink_deg']:.1f} ({b['ratio']:.3f})")
            L.append(f"| {pairs} | {Ld} | " + " | ".join(cells) + " |")
    if growth and growth["beam"]:
        L += [""]
        for pairs in PAIRS:
            parts = []
            for Ld in sizes:
                ref = growth["beam"].get(str(Ld))
                ks = [q["kink_deg"] for q in out["beam"] if q["pairs"] == pairs and q["Ld"] == Ld
                      and not math.isnan(q["kink_deg"])]
                if ref and ks:
                    parts.append(f"L/d {Ld}: {min(ks) - ref[0]:+.1f} .. {max(ks) - ref[0]:+.1f} deg")
            if parts:
                L.append(f"- pairs {pairs} against the LEFM growth of the same built geometry: " + "; ".join(parts) + ".")
    L += ["", f"Biaxial plate (alpha 60, a/L 0.41, pure shear on the crack): the kinks over 0.05 L "
          f"at the two tips in degrees (MTS {BIAXIAL_KINK}), then (peak Sigma_y sqrt(L) / its value "
          "at the first rupture). L/d 176 and 352 (pairs track only, `run_one` of this script): "
          "0.05 L spans 8.8 and 17.6 d there, against 4.4 d at L/d 88, where a lattice path's "
          "direction is resolved to several degrees; the kinks approach the mean direction over "
          "0.05 L of a crack that turns after its kink, not the initial kink." +
          (f" The continuum crack's grown path gives {growth['biaxial'][0][0]:.1f} / {growth['biaxial'][1][0]:.1f} "
           "over 0.05 L (LEFM, \"Continuum crack growth\" below)." if growth and growth["biaxial"] else ""), "", f"| pairs | L/d | {heads} |", "|---|---|" + "---|" * len(ANGLES)]
    for pairs in PAIRS:
        for Ld in out.get("biaxial_sizes", sizes):
            cells = []
            for phi, _ in ANGLES:
                b = next((q for q in out.get("biaxial", []) if q["pairs"] == pairs and q["Ld"] == Ld
                          and q["phi"] == phi), None)
                cells.append("" if b is None else f"{b['kink1_deg']:.1f} / {b['kink2_deg']:.1f} "
                             f"({b['value'] / b['value_first']:.2f})")
            if any(cells):
                L.append(f"| {pairs} | {Ld} | " + " | ".join(cells) + " |")
    if growth and growth["biaxial"]:
        ref = 0.5 * (growth["biaxial"][0][0] + growth["biaxial"][1][0])
        L += [""]
        for pairs in PAIRS:
            parts = []
            for Ld in out.get("biaxial_sizes", sizes):
                ks = [k for q in out.get("biaxial", []) if q["pairs"] == pairs and q["Ld"] == Ld
                      for k in (q["kink1_deg"], q["kink2_deg"]) if not math.isnan(k)]
                if ks:
                    near = sum(abs(k - ref) <= 5.0 for k in ks)
                    parts.append(f"L/d {Ld}: {min(ks) - ref:+.1f} .. {max(ks) - ref:+.1f} deg ({near}/{len(ks)} tips within 5)")
            if parts:
                L.append(f"- pairs {pairs} against the LEFM growth ({ref:.1f}): " + "; ".join(parts) + ".")
    L += ["", "Plate with a hole (examples/hole, uniaxial tension along y, plate 8R square): the "
          "first rupture's distance from the equator in d, then (the largest distance from it of "
          "the ruptures within 2R of the centre; Sigma at the first rupture over Kirsch's "
          "3 Sigma = K_IC / sqrt(pi d / 2)).", "", f"| pairs | R/d | {heads} |",
          "|---|---|" + "---|" * len(ANGLES)]
    for pairs in PAIRS:
        for R in HOLE_RADII:
            cells = []
            for phi, _ in ANGLES:
                h = next((q for q in out.get("hole", []) if q["pairs"] == pairs and q["R"] == R
                          and q["phi"] == phi), None)
                cells.append("" if h is None else f"{h['first_dy']:.2f} ({h['dymax']:.2f}; "
                             f"{h['value'] / h['reference']:.3f})")
            if any(cells):
                L.append(f"| {pairs} | {R} | " + " | ".join(cells) + " |")
    L += ["", "Raw lines: [`benchmarks/results/orientation/runs.jsonl`]"
          "(benchmarks/results/orientation/runs.jsonl)."]
    return L


def figure(out, sizes, growth):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    deg = {phi: 7.5 * k for phi, k in ANGLES}
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.5))
    styles = {"intact": "--", "tip": ":", "track": "-"}
    for ax, scene in zip(axs[:2], ("mt", "dent")):
        for pairs in PAIRS:
            for Ld in sizes:
                pts = [(deg[p["phi"]], p["value"]) for p in out["panels"]
                       if p["scene"] == scene and p["pairs"] == pairs and p["Ld"] == Ld]
                if pts:
                    pts.sort()
                    ax.plot(*zip(*pts), styles[pairs], marker="o", label=f"pairs {pairs}, L/d {Ld}")
        ref = [p["reference"] for p in out["panels"] if p["scene"] == scene]
        if ref:
            ax.axhline(ref[0], color="k", lw=0.8, label="LEFM")
        ax.set_xlabel("lattice angle phi (deg)")
        ax.set_ylabel("peak Sigma_max sqrt(L)/K_IC")
        ax.set_title(f"{scene.upper()} 4/22, exact quasi-static")
        ax.legend(fontsize=7)
    ax = axs[2]
    for pairs in PAIRS:
        for Ld in sizes:
            pts = [(deg[p["phi"]], p["kink_deg"]) for p in out["beam"]
                   if p["pairs"] == pairs and p["Ld"] == Ld]
            if pts:
                pts.sort()
                ax.plot(*zip(*pts), styles[pairs], marker="o", label=f"pairs {pairs}, L/d {Ld}")
    ax.axhspan(MTS_KINK - 5, MTS_KINK + 5, color="0.85", label="MTS -41.4 +/- 5 (MODEL.md 5.2)")
    ax.axhline(BEAM_KINK_MEASURED, color="k", lw=0.8,
               label=f"MTS of the measured K_II/K_I ({BEAM_KINK_MEASURED})")
    for Ld, ls in (("88", "--"), ("176", ":")):
        if growth and Ld in growth["beam"]:
            ax.axhline(growth["beam"][Ld][0], color="tab:red", lw=0.9, ls=ls,
                       label=f"LEFM growth, built L/d {Ld} ({growth['beam'][Ld][0]:.1f})")
    ax.set_xlabel("lattice angle phi (deg)")
    ax.set_ylabel("beam kink over 0.15 L (deg)")
    ax.set_title("beam, exact quasi-static")
    ax.legend(fontsize=6, loc="lower left", ncol=2)
    fig.tight_layout()
    path = os.path.join(RESULTS, "orientation.png")
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("run")
    m.add_argument("--jobs", type=int, default=2)
    m.add_argument("--sizes", type=int, nargs="+", default=[44, 88, 176])
    m.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    sub.add_parser("report")
    args = ap.parse_args()
    measure(args) if args.cmd == "run" else report(args)


if __name__ == "__main__":
    main()
