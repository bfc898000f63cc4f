#!/usr/bin/python3
"""Where each criterion converges (issue 16): the quasi-static tension panels
(MT and DENT, a/L = 3/22 .. 6/22) and the beam at phi = 0, L/d 44, 88, 176,
under three criteria of fix brittle/break, against the continuum LEFM answer
of the same geometry:

  paper    pairs intact, lattice_factor none   (the paper's criterion)
  factor   pairs intact, lattice_factor auto   (K_tt / alpha(nu), alpha from
                                                the boundary-layer problem)
  track    pairs track,  lattice_factor none   (tips by the interaction integral)

References: the panels' FE solution (benchmarks/panel_fe.py) and the beam's
FE solution of the deck's built geometry at each L/d (benchmarks/beam_fe.py,
P_ref = K_IC sqrt(L) / K_tt(MTS)); MODEL.md 5.1/5.2's formulas beside them.
Panels: the peak Sigma_max sqrt(L)/K_IC (L/d 176: the run stops at 0.9 of the
peak, after it). Beam: the first rupture's load.

    /usr/bin/python3 benchmarks/lefm_limit.py run [--jobs 2] [--sizes 44 88 176]
    /usr/bin/python3 benchmarks/lefm_limit.py report     # section.md, summary.json
Runs go to benchmarks/results/lefm_limit/runs.jsonl (done runs are skipped).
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
RESULTS = os.path.join(ROOT, "benchmarks", "results", "lefm_limit")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import references                                    # noqa: E402
from sweep import load_runs, private_deck, run_all    # noqa: E402

CRITERIA = {"paper": ("intact", "none"), "factor": ("intact", "auto"), "track": ("track", "none")}
AL = ("3/22", "4/22", "5/22", "6/22")
DECKS = {"mt": "examples/tension-panel/in.panel", "dent": "examples/tension-panel/in.panel",
         "beam": "examples/beam/in.beam"}
# issue 16's bars on |error| against LEFM: panels by L/d, the beam at every L/d
BAR_PANEL = {44: 0.02, 88: 0.02, 176: 0.01}
BAR_BEAM = 0.03


def key(scene, Ld, aL, crit):
    return f"{scene}-Ld{Ld}-aL{aL}-{crit}".replace("/", "_")


def cases(sizes):
    for Ld in sizes:
        for crit in CRITERIA:
            yield "beam", Ld, None, crit
            for scene in ("mt", "dent"):
                for aL in AL:
                    yield scene, Ld, aL, crit


def run_one(launcher, scene, Ld, aL, crit, workdir):
    pairs, factor = CRITERIA[crit]
    tmp = tempfile.mkdtemp(dir=workdir)
    result = os.path.join(tmp, "result.json")
    v = {"solver": "quasistatic", "Ld": Ld, "phi": 0, "pairs": pairs, "lattice_factor": factor,
         "result": result, "ruptures": os.path.join(tmp, "ruptures.txt")}
    if scene == "beam":
        # as benchmarks/orientation.py: one rupture per event, the first rupture is what is judged
        v.update(rule="worst", contact="no", crackcontact="no", nmax=3, stop=1.0,
                 kinkfile=os.path.join(tmp, "kink.inc"), pathfile=os.path.join(tmp, "path.json"),
                 series=os.path.join(tmp, "series.txt"))
    else:
        v.update(scene=scene, aL=aL, drop=0.9)
    cmd = [launcher, "-in", private_deck(DECKS[scene], workdir), "-log", os.path.join(tmp, "log.lammps"),
           "-screen", "none"]
    for name, value in v.items():
        cmd += ["-var", name, str(value)]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=os.path.join(ROOT, os.path.dirname(DECKS[scene])), capture_output=True, text=True,
                       env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
    if p.returncode != 0 or not os.path.exists(result):
        log = os.path.join(tmp, "log.lammps")
        raise RuntimeError(f"{' '.join(cmd)} failed:\n" + (open(log).read()[-2000:] if os.path.exists(log)
                                                            else p.stdout[-2000:]))
    with open(result) as f:
        line = json.loads(f.read().strip().splitlines()[-1])
    line.update(key=key(scene, Ld, aL, crit), scene=scene, Ld=Ld, aL_name=aL, criterion=crit,
                wall_s=round(time.time() - t0, 2), command=" ".join(cmd[:1] + cmd[2:3]))
    return line


def judged(r):
    """(value, LEFM of MODEL.md, LEFM by FE) of a run: the panel's peak or the beam's first rupture"""
    if r["scene"] == "beam":
        first = r["ratio_first"] * r["reference"]          # P_first / (K_IC sqrt(L))
        return first, r["reference"], references.beam_pref_fe(r["Ld"])
    n, m = map(int, r["aL_name"].split("/"))                # "n/22"
    x = n / m
    return r["value"], references.lefm_panel(r["scene"], x), references.lefm_panel_fe(r["scene"], x)


def alpha_window(summ, panels_only=False):
    """With one bond type a factor alpha scales every critical load of the paper's criterion by
    alpha (the rupture sequence is the same), so case c meets its bar b for
    (1 - b)/(1 + e_c) <= alpha <= (1 + b)/(1 + e_c), e_c its error. The intersection over the cases
    is the set of constant factors that would meet every bar."""
    lo, hi = (0.0, None), (math.inf, None)
    for k, s in summ.items():
        if not k.endswith("-paper") or s["bar"] is None or (panels_only and k.startswith("beam")):
            continue
        a, b = (1 - s["bar"]) / (1 + s["error_fe"]), (1 + s["bar"]) / (1 + s["error_fe"])
        lo = max(lo, (a, k))
        hi = min(hi, (b, k))
    if hi[1] is None:
        return []
    verdict = ("none exists" if lo[0] > hi[0] else f"alpha in [{lo[0]:.4f}, {hi[0]:.4f}] would meet every bar")
    return ["", f"A constant factor: the paper's criterion times alpha meets case c's bar b for (1 - b)/(1 + e_c) "
                f"<= alpha <= (1 + b)/(1 + e_c). Over {'the panels' if panels_only else 'these cases'} "
                f"alpha must be >= {lo[0]:.4f} "
                f"(set by {lo[1][:-6]}) and <= {hi[0]:.4f} (set by {hi[1][:-6]}): {verdict}. "
                + ("" if panels_only else f"The boundary-layer factor at nu = 1/7 is {summ_alpha():.4f}.")]


def summ_alpha():
    hdr = open(os.path.join(ROOT, "src", "BRITTLE-DEM", "brittle_lattice_factor.h")).read()
    nus = [float(x) for x in hdr.split("LATTICE_FACTOR_NU[LATTICE_FACTOR_POINTS] = {")[1].split("}")[0].split(",")]
    als = [float(x) for x in hdr.split("LATTICE_FACTOR_ALPHA[LATTICE_FACTOR_POINTS] = {")[1].split("}")[0].split(",")]
    return als[min(range(len(nus)), key=lambda i: abs(nus[i] - 1.0 / 7.0))]


def report(args):
    runs = load_runs(os.path.join(RESULTS, "runs.jsonl"))
    sizes = sorted({r["Ld"] for r in runs.values()})
    L = ["", "## Where the criteria converge: against the continuum LEFM of each geometry", "",
         "The quasi-static panels (all four a/L) and the beam at phi = 0 under the paper's criterion "
         "(`pairs intact`), the same with `lattice_factor auto` and with `pairs track` "
         "(`/usr/bin/python3 benchmarks/lefm_limit.py run`, then `report`). LEFM here is a continuum "
         "finite-element solution of each geometry: `benchmarks/panel_fe.py` (the panels; it confirms "
         "MODEL.md 5.1's middle-crack formula to 0.05% and finds its double-edge formula 1.1-1.5% low) "
         "and `benchmarks/beam_fe.py` (the deck's built beam with its 2d support and load patches, "
         "P_ref = K_IC sqrt(L) / K_tt at the MTS angle; MODEL.md 5.2's P_ref = 0.3710 holds for a crack "
         "far from the beam's end). Panels: the peak Sigma_max sqrt(L)/K_IC; beam: the first rupture's "
         "load over P_ref. Each cell: the error against the FE LEFM (against MODEL.md's formula in "
         "brackets). Issue 16's bars: panels within 2% at L/d 44 and 88 and 1% at 176, the beam within "
         "3%; a cell outside its bar is marked *.", "",
         "| case | LEFM (FE) | MODEL.md | " + " | ".join(f"{c} L/d {Ld}" for c in CRITERIA for Ld in sizes) + " |",
         "|---|---|---|" + "---|" * (len(CRITERIA) * len(sizes))]
    summ = {}
    rows = [("beam", None)] + [(s, a) for s in ("mt", "dent") for a in AL]
    for scene, aL in rows:
        cells, fe_ref, md_ref = [], None, None
        for crit in CRITERIA:
            for Ld in sizes:
                r = runs.get(key(scene, Ld, aL, crit))
                if r is None:
                    cells.append("-")
                    continue
                v, md_ref_ld, fe_ref_ld = judged(r)
                e_fe, e_md = v / fe_ref_ld - 1.0, v / md_ref_ld - 1.0
                bar = BAR_BEAM if scene == "beam" else BAR_PANEL.get(Ld)
                miss = bar is not None and abs(e_fe) > bar
                cells.append(f"{100 * e_fe:+.2f}%{'*' if miss else ''} ({100 * e_md:+.2f}%)")
                summ[key(scene, Ld, aL, crit)] = {"value": v, "lefm_fe": fe_ref_ld, "lefm_model_md": md_ref_ld,
                                                  "error_fe": e_fe, "error_model_md": e_md, "bar": bar,
                                                  "within_bar": None if bar is None else not miss}
                if scene != "beam" or Ld == max(sizes):
                    fe_ref, md_ref = fe_ref_ld, md_ref_ld
        name = "beam (first rupture)" if scene == "beam" else f"{scene.upper()} {aL}"
        ref_txt = (f"{fe_ref:.4f}" + (f" (L/d {max(sizes)})" if scene == "beam" else "")) if fe_ref else "-"
        L.append(f"| {name} | {ref_txt} | {md_ref:.4f} | " + " | ".join(cells) + " |" if md_ref else
                 f"| {name} | - | - | " + " | ".join(cells) + " |")
    out = [f"{c}: " + ", ".join(f"L/d {Ld} {sum(1 for k, s in summ.items() if k.endswith('-' + c) and f'-Ld{Ld}-' in k and s['within_bar'])}"
                                f"/{sum(1 for k in summ if k.endswith('-' + c) and f'-Ld{Ld}-' in k)}" for Ld in sizes)
           for c in CRITERIA]
    L += ["", "Cases within issue 16's bar, per criterion: " + "; ".join(out) + "."]
    L += alpha_window(summ) + alpha_window(summ, panels_only=True)
    L += ["",
          f"Raw lines: [`benchmarks/results/lefm_limit/runs.jsonl`](benchmarks/results/lefm_limit/runs.jsonl)."]
    with open(os.path.join(RESULTS, "section.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    with open(os.path.join(RESULTS, "summary.json"), "w") as f:
        json.dump(summ, f, indent=1)
    print("\n".join(L))


def measure(args):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, "runs.jsonl")
    have = load_runs(path)
    todo = [c for c in cases(args.sizes) if key(*c) not in have]
    print(f"{len(todo)} runs to do, {args.jobs} at a time", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for c in todo:
            private_deck(DECKS[c[0]], tmp)
        failed = run_all(todo, lambda c: run_one(args.launcher, *c, tmp), path, args.jobs, lambda c: key(*c),
                         lambda n, _, line: print(f"[{n}/{len(todo)}] {line['key']}: value {line['value']:.5f} "
                                               f"({line['wall_s']} s)", flush=True))
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("run")
    m.add_argument("--jobs", type=int, default=2)
    m.add_argument("--sizes", type=int, nargs="+", default=[44, 88, 176])
    m.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    sub.add_parser("report")
    args = ap.parse_args()
    return measure(args) if args.cmd == "run" else report(args)


if __name__ == "__main__":
    sys.exit(main())
