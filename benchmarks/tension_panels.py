#!/usr/bin/python3
"""Tension-panel benchmark (issue 3): runs examples/tension-panel/in.panel for
the MT and DENT panels, compares Sigma_max sqrt(L)/K_IC with the exact
quasi-static solution of the model (MODEL.md section 6) and with LEFM
(section 5.1), and writes one JSON line per run.

Each case runs at two loading rates (T transits and 2T transits to the LEFM
peak); the rate error is linear in the rate, so the rate-converged value is
the Richardson extrapolation 2 v(2T) - v(T). "first" is the load at the
first rupture beyond the pre-crack (slower run): equal to the peak where
growth from the pre-crack is unstable.

    /usr/bin/python3 benchmarks/tension_panels.py --Ld 11 22 44 --jobs 2
"""
import argparse
import concurrent.futures as cf
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "tension-panel", "in.panel")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from references import AL, EXACT    # noqa: E402


def run_case(launcher, deck, scene, Ld, aL, phi, transits, result, extra):
    cmd = [launcher, "-in", deck, "-log", "none", "-screen", "none",
           "-var", "scene", scene, "-var", "Ld", str(Ld), "-var", "aL", aL,
           "-var", "phi", str(phi), "-var", "transits", str(transits),
           "-var", "result", result] + extra
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=os.path.dirname(deck), capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return time.time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--Ld", type=int, nargs="+", default=[11, 22])
    ap.add_argument("--scene", nargs="+", default=["mt", "dent"])
    ap.add_argument("--aL", nargs="+", default=AL)
    ap.add_argument("--phi", nargs="+", default=["0"], help="lattice angles in radians: 0, PI/6")
    ap.add_argument("--transits", type=float, default=40.0)
    ap.add_argument("--single-rate", action="store_true",
                    help="one rate only (T transits): no extrapolation, half the cost")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "tension_panels.jsonl"))
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--extra", nargs=argparse.REMAINDER, default=[],
                    help="further lmp_brittle arguments, e.g. -var rule worst")
    args = ap.parse_args()
    args.out = os.path.abspath(args.out)    # the runs work in a private folder
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    raw = args.out.replace(".jsonl", ".runs.jsonl")

    cases = [(s, L, a, p) for L in args.Ld for s in args.scene for a in args.aL for p in args.phi]
    rates = (args.transits,) if args.single_rate else (args.transits, 2 * args.transits)
    jobs = [(c, t) for c in cases for t in rates]
    # the biggest first, so the pool ends together
    jobs.sort(key=lambda j: -j[0][1] ** 3 * j[1])
    # LAMMPS reads its input as it goes: run a private copy, immune to edits
    workdir = tempfile.mkdtemp(prefix="tension_panels.")
    deck = shutil.copy(DECK, workdir)
    tmp = {}
    start = time.time()
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = {}
        for (c, t) in jobs:
            f = raw + "." + f"{c[0]}-{c[1]}-{c[2]}-{c[3]}-{t:g}".replace("/", "_")
            tmp[(c, t)] = f
            if os.path.exists(f):
                os.remove(f)
            futs[pool.submit(run_case, args.launcher, deck, *c, t, f, args.extra)] = (c, t)
        for n, fut in enumerate(cf.as_completed(futs), 1):
            c, t = futs[fut]
            fut.result()
            print(f"[{n}/{len(jobs)}] {c[0]} L/d {c[1]} a/L {c[2]} phi {c[3]} transits {t:g} "
                  f"done, {time.time() - start:.0f} s elapsed", flush=True)

    rows = []
    with open(raw, "a") as fr:
        for c in cases:
            lines = []
            for t in rates:
                with open(tmp[(c, t)]) as f:
                    line = json.loads(f.read().strip().splitlines()[-1])
                os.remove(tmp[(c, t)])
                fr.write(json.dumps(line) + "\n")
                lines.append(line)
            fast, slow = lines[0], lines[-1]
            value = 2 * slow["value"] - fast["value"] if len(lines) == 2 else slow["value"]
            scene, L, aL, phi = c
            exact = EXACT.get((scene, L))
            ex = exact[AL.index(aL)] if (exact and aL in AL and phi == "0") else None
            row = dict(scene=scene, Ld=L, aL=slow["aL"], phi=slow["phi"], ranks=slow["ranks"],
                       particles=slow["particles"], bonds=slow["bonds"],
                       steps=sum(x["steps"] for x in lines), wall_s=sum(x["wall_s"] for x in lines),
                       value=round(value, 6), reference=slow["reference"],
                       error=round(value / slow["reference"] - 1, 6),
                       value_fast=fast["value"], value_slow=slow["value"],
                       value_first=slow.get("value_first"), through=slow.get("through"),
                       exact_model=ex, error_vs_exact=None if ex is None else round(value / ex - 1, 6))
            rows.append(row)
    shutil.rmtree(workdir, ignore_errors=True)
    with open(args.out, "a") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")

    print(f"\n{'scene':5} {'L/d':>4} {'a/L':>6} {'phi':>3} {'v(T)':>8} {'v(2T)':>8} {'extrap':>8} "
          f"{'exact':>7} {'vs exact':>9} {'LEFM':>7} {'vs LEFM':>8} {'first':>7} {'wall s':>7}")
    for r in rows:
        ex = f"{r['exact_model']:.4f}" if r["exact_model"] else "-"
        eex = f"{100 * r['error_vs_exact']:+.2f}%" if r["error_vs_exact"] is not None else "-"
        first = f"{r['value_first']:.4f}" if r.get("value_first") is not None else "-"
        print(f"{r['scene']:5} {r['Ld']:4d} {r['aL']:6.4f} {r['phi']:5.3f} {r['value_fast']:8.4f} "
              f"{r['value_slow']:8.4f} {r['value']:8.4f} {ex:>7} {eex:>9} {r['reference']:7.4f} "
              f"{100 * r['error']:+7.2f}% {first:>7} {r['wall_s']:7.1f}")
    worst = max((abs(r["error_vs_exact"]) for r in rows if r["error_vs_exact"] is not None), default=None)
    if worst is not None:
        print(f"\nlargest |error| against the exact model: {100 * worst:.2f}%")
    print(f"results: {args.out}")


if __name__ == "__main__":
    sys.exit(main())
