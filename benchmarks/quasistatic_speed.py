#!/usr/bin/python3
"""The quasi-static command against the dynamic deck, timed in one run (issue 15).

For one tension-panel case: the two dynamic runs the sweep extrapolates over
(T and 2T wave transits), then brittle/quasistatic, one after the other on
the same machine, each with its wall time and peak memory. Prints the values,
their agreement and the speed-up, and appends one JSON line to --out.

    /usr/bin/python3 benchmarks/quasistatic_speed.py --scene mt --Ld 88
    /usr/bin/python3 benchmarks/quasistatic_speed.py --Ld 176 --skip-dynamic --drop 0.9
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "tension-panel", "in.panel")


def run(launcher, variables, workdir):
    """One deck run: its JSON result, wall time and peak memory (MB)."""
    result = os.path.join(workdir, f"r{time.time_ns()}.json")
    cmd = [launcher, "-in", DECK, "-log", "none", "-screen", "none", "-var", "result", result]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    start = time.time()
    proc = subprocess.Popen(cmd, cwd=os.path.dirname(DECK), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.time() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed")
    with open(result) as f:
        line = json.loads(f.read().strip().splitlines()[-1])
    return line, wall, usage.ru_maxrss / 1024.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default="mt")
    ap.add_argument("--aL", default="4/22")
    ap.add_argument("--Ld", type=int, default=88)
    ap.add_argument("--rates", default="40,80", help="transits of the two dynamic runs")
    ap.add_argument("--drop", default="0.3", help="the quasi-static run's stop (fraction of the peak)")
    ap.add_argument("--skip-dynamic", action="store_true")
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "quasistatic_speed.jsonl"))
    args = ap.parse_args()
    case = dict(scene=args.scene, aL=args.aL, Ld=args.Ld)
    out = dict(case, drop=float(args.drop))
    with tempfile.TemporaryDirectory() as tmp:
        dyn = []
        if not args.skip_dynamic:
            for T in (int(t) for t in args.rates.split(",")):
                line, wall, mb = run(args.launcher, dict(case, transits=T), tmp)
                dyn.append((T, line["value"], wall, mb))
                print(f"dynamic, {T} transits: Sigma_max sqrt(L) {line['value']:.6f}, {wall:.0f} s, "
                      f"{mb:.0f} MB", flush=True)
        line, wall, mb = run(args.launcher, dict(case, solver="quasistatic", drop=args.drop), tmp)
        print(f"brittle/quasistatic: Sigma_max sqrt(L) {line['value']:.6f} ({100 * line['error']:+.2f}% "
              f"vs LEFM), {line['steps']} events, {wall:.2f} s, {mb:.0f} MB", flush=True)
        out.update(quasistatic=line["value"], lefm=line["reference"], error=line["error"],
                   events=line["steps"], quasistatic_s=round(wall, 2), quasistatic_mb=round(mb, 1),
                   particles=line["particles"])
        if len(dyn) == 2:
            (t1, v1, w1, m1), (t2, v2, w2, m2) = dyn
            ext = 2 * v2 - v1
            out.update(dynamic=[dict(transits=t, value=v, wall_s=round(w, 1), peak_mb=round(m, 1))
                                for t, v, w, m in dyn],
                       dynamic_extrapolated=ext, dynamic_vs_quasistatic=ext / line["value"] - 1,
                       speedup=(w1 + w2) / wall)
            print(f"rate-extrapolated dynamic {ext:.6f}: {100 * (ext / line['value'] - 1):+.3f}% from "
                  f"the quasi-static value; the two dynamic runs took {w1 + w2:.0f} s, the "
                  f"quasi-static run {wall:.2f} s: {(w1 + w2) / wall:.0f} times faster")
    with open(args.out, "a") as f:
        f.write(json.dumps(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
