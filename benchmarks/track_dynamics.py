#!/usr/bin/python3
"""pairs track in a run against the exact quasi-static solver (issue 14).

The MT panel (a/L = 4/22) and the beam, at L/d 22 and 44 (and any --sizes,
--angles), each run twice with `fix brittle/break ... pairs track`: once by
brittle/quasistatic (the exact quasi-static growth of the linear lattice),
once as a slowly loaded dynamic run of the same deck. Per case it prints and
writes (benchmarks/results/track_dynamics/runs.jsonl):
- the load at the first rupture, dynamic against exact;
- the rupture sequences compared front by front (an MT crack has two tips
  that grow at once in a run, one after the other in the exact solver, so
  only the order along each front is comparable; each front until it comes
  within 2 d of its free side): how many of the exact solver's ruptures the
  run reproduces in the same order before the first difference, and that
  difference;
- the beam: the kink over 0.15 L of both (python/crack_path.py).

    /usr/bin/python3 benchmarks/track_dynamics.py [--sizes 22 44] [--angles 0 PI/6] [--scenes mt beam] [--launcher build/lmp_brittle]
        [--protocol hold [--every N]]    # the decks' hold protocols (-var hold 1), the load held at rest between checks
    /usr/bin/python3 benchmarks/track_dynamics.py report    # section.md for REPORT.md (benchmarks/report.py)
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results", "track_dynamics")
DECKS = {"mt": "examples/tension-panel/in.panel", "beam": "examples/beam/in.beam"}


def ruptures(path):
    """(step, a, b, xmid, ymid) of every rupture"""
    out = []
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                v = line.split()
                out.append((int(v[0]), int(v[1]), int(v[2]), float(v[3]), float(v[4])))
    return out


def fronts(recs, scene, Ld):
    """the bonds of each front in the order they broke, while the crack
    grows as a crack in the body: an MT panel's two fronts are the two
    sides of its centre, each followed until a rupture comes within 2 d of
    its free side (then the ligament left is the last 2 d, another problem:
    benchmarks/orientation.py's path measure stops there too). Ruptures of
    one step keep the file's order (by atom IDs)."""
    centre, lo, hi = (Ld - 1) / 2.0, -0.5 + 2.0, Ld - 0.5 - 2.0
    out, done = {}, set()
    for step, a, b, x, y in sorted(recs, key=lambda r: r[0]):
        side = "one" if scene == "beam" else ("left" if x < centre else "right")
        if side in done:
            continue
        if scene == "mt" and not lo < x < hi:
            done.add(side)
            continue
        out.setdefault(side, []).append((a, b, x, y))
    return out


def path_gap(p, q):
    """the largest distance (in d) from a rupture midpoint of either list to
    the nearest of the other: 0 for the same bonds, about 0.5 d where a
    staircase takes the other side of a lattice step"""
    if not p or not q:
        return None
    near = lambda r, other: min(math.hypot(r[2] - o[2], r[3] - o[3]) for o in other)
    return max(max(near(r, q) for r in p), max(near(r, p) for r in q))


def common_prefix(exact, run, recs_run):
    """the exact solver's ruptures that the run reproduces in order: ruptures
    of one step of the run may come in any order among themselves"""
    step_of = {(a, b): s for s, a, b, _, _ in recs_run}
    n = 0
    while n < len(exact) and n < len(run):
        if exact[n] == run[n]:
            n += 1
            continue
        # a tie of the run's step: the exact solver's next bond broke at the same step
        if exact[n] in step_of and step_of.get(exact[n]) == step_of.get(run[n]) and exact[n] in run[n:]:
            k = run.index(exact[n], n)
            run = run[:n] + [run[k]] + run[n:k] + run[k + 1:]
            continue
        break
    return n, (exact[n] if n < len(exact) else None), (run[n] if n < len(run) else None)


# the hold protocols (-var hold 1): one bond breaks per check (rule worst), checks far
# enough apart for the body to come to rest, in proportion to the wave transit time:
# - the beam (examples/beam/in.beam): the load point stops at the first rupture; 4000 steps
#   at L/d 44 (about 20 transits of the height L; drag 0.16/transit, the deck's default);
# - the MT panel (examples/tension-panel/in.panel): the top stops at each rupture and the
#   loading resumes when a check breaks nothing; 3000 steps at L/d 44 (about 5 transits of
#   the height 3L), with a drag of 1/transit while held (PANEL_HOLD_VISC)
PANEL_HOLD_VISC = 1


def hold_every(Ld, scene):
    return int(round((4000 if scene == "beam" else 3000) * Ld / 44.0))


def run_deck(launcher, scene, Ld, phi, solver, tmp, mpi=(), name=None, protocol="standard", every=None):
    """one run of a deck in tmp (files named after name, default the solver); mpi: the
    command that starts ranks, e.g. [mpiexec, "-np", "2"]; protocol hold: the deck's
    hold protocol (dynamic runs only)"""
    name = name or solver
    result, rup = os.path.join(tmp, f"{name}.json"), os.path.join(tmp, f"{name}.rup")
    v = {"Ld": Ld, "phi": phi, "pairs": "track", "solver": solver, "result": result, "ruptures": rup}
    if scene == "mt":
        v.update(scene="mt", aL="4/22", drop=0.3)
        if protocol == "hold" and solver == "dynamic":
            v.update(hold=1, rule="worst", every=every or hold_every(Ld, scene), visc=PANEL_HOLD_VISC)
    else:
        # the beam rings under its point load: loaded over 160 transits, the
        # slower of benchmarks/sweep.py's two rates (examples/beam/README.md)
        v.update(dump="no", series=os.path.join(tmp, f"{name}.series"), nmax=int(1.5 * Ld), transits=160,
                 kinkfile=os.path.join(tmp, f"{name}.kink.inc"), pathfile=os.path.join(tmp, f"{name}.path.json"),
                 lattice=os.path.join(tmp, f"{name}.lattice.dump"))
        if protocol == "hold" and solver == "dynamic":
            v.update(hold=1, rule="worst", every=every or hold_every(Ld, scene))
    cmd = list(mpi) + [launcher, "-in", os.path.join(ROOT, DECKS[scene]), "-log", os.path.join(tmp, f"{name}.log"),
                       "-screen", "none"]
    for var, value in v.items():
        cmd += ["-var", var, str(value)]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=os.path.join(ROOT, os.path.dirname(DECKS[scene])), capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(" ".join(cmd) + " failed:\n" + open(os.path.join(tmp, f"{name}.log")).read()[-3000:])
    line = json.loads(open(result).read().strip().splitlines()[-1])
    return line, ruptures(rup), time.time() - t0


def section(rows):
    """REPORT.md's section (benchmarks/report.py includes section.md)"""
    L = ["", "## Pairs track in a run", "",
         "fix brittle/break `pairs track` in a dynamic run against the exact quasi-static solver on the same "
         "deck (`/usr/bin/python3 benchmarks/track_dynamics.py --sizes 22 44 --angles 0 PI/12 PI/6 0.3 "
         "--scenes mt`, `... --sizes 22 --angles 0 PI/6 --scenes beam` (L/d 44 likewise), and `... --protocol "
         "hold` (with `--every N` where the row names one) for the cases marked hold; the panel loaded over "
         "40 wave transits, the "
         "beam over 160). *first*: the load at the first rupture (panel Sigma sqrt(L)/K_IC, beam P/P_ref), "
         "run against exact; *same order*: the exact solver's ruptures that the run breaks in the same order "
         "along each front (an MT panel's two fronts, each until it comes within 2 d of its free side); "
         "*paths within*: the largest distance from a rupture of either to the nearest of the other "
         "(0.5-1 d: the other side of one lattice step); beam: the kink over 0.15 L.", "",
         "| case | first, run | exact | error | same order | paths within (d) | kink run / exact (deg) | wall run (s) |",
         "|" + "---|" * 8]
    for r in rows:
        gaps = [p["path_gap_d"] for p in r["fronts"].values() if p.get("path_gap_d") is not None]
        kink = (f"{r['kink_dynamic_deg']} / {r['kink_exact_deg']}" if r["scene"] == "beam" else "-")
        name = f"{r['scene']} L/d {r['Ld']} phi {r['phi']}" + (
            f" (hold, every {r.get('every') or hold_every(r['Ld'], r['scene'])})" if r.get("protocol") == "hold" else "")
        L.append(f"| {name} | {r['value_first_dynamic']:.5f} | "
                 f"{r['value_first_exact']:.5f} | {100 * r['first_error']:+.3f}% | {r['same']}/{r['exact_ruptures']} | "
                 f"{max(gaps):.2f} | {kink} | {r['wall_dynamic_s']:.0f} |" if gaps else
                 f"| {name} | {r['value_first_dynamic']:.5f} | "
                 f"{r['value_first_exact']:.5f} | {100 * r['first_error']:+.3f}% | {r['same']}/{r['exact_ruptures']} | - | "
                 f"{kink} | {r['wall_dynamic_s']:.0f} |")
    splits = []
    for r in rows:
        for side, f in r["fronts"].items():
            if f["same"] < f["exact"] and f["exact_next"] and f["run_next"]:
                shared = "the neighbouring exit of the same tip triangle, " if set(f["exact_next"]) & set(f["run_next"]) else ""
                splits.append(f"{r['scene']} L/d {r['Ld']} phi {r['phi']}"
                              + ("" if r.get("protocol", "standard") == "standard"
                                 else f" ({r['protocol']}, every {r.get('every') or hold_every(r['Ld'], r['scene'])})")
                              + f" ({side} front) follows the exact growth for {f['same']} ruptures, then takes "
                              + f"{shared}{f['run_next'][0]}-{f['run_next'][1]} against {f['exact_next'][0]}-{f['exact_next'][1]}")
    L += ["", "The beam's crack grows unstably from its first rupture (every exact event needs a lower load "
          "than the one before), so in a run it runs, and its path is the dynamic one: the run's first "
          "rupture comes 3-4% late at 160 transits (the paper's rule: the same; benchmarks/sweep.py "
          "extrapolates two rates). *(hold)*: the decks' "
          "hold protocols (`--protocol hold`: `-var hold 1`, rule worst): the beam's load point stops at the "
          "first rupture (a check every 4000 (L/d)/44 steps, about 20 transits of L); the panel's top stops "
          "at each rupture and the loading resumes when a check breaks nothing (a check every 3000 (L/d)/44 "
          "steps, about 5 transits of 3L, drag 1/transit while held: the exact growth's load rises again at "
          "some events). Each check breaks the most loaded bond after the body has come to rest. In a linear "
          "lattice the most loaded bond does not depend on the load, so "
          "the run follows the exact growth wherever that growth's load falls or rises; its "
          "first rupture's load is the load / (K_tt/K_IC) at the check that found it. Where the run's K is not "
          "the exact one (the lattice still ringing from the ruptures, or at rest only to a residual), a tip "
          "can take the other exit; at MT L/d 44, phi PI/12 the MTS angle the moving tip reads swings from "
          "-1.2 to +3.2 deg between checks, and the ideal line it carries drifts 0.25 d sideways before the "
          "split, which 40, 80 and 160 transits alike give and a hold of 2.6 transits too, not one of 5 or 10" + (": " + "; ".join(splits) if splits else "") + ".", "",
          "Raw lines: [`benchmarks/results/track_dynamics/runs.jsonl`](benchmarks/results/track_dynamics/runs.jsonl); "
          "the rupture files of both solvers per case beside it."]
    return L


def report():
    rows = [json.loads(line) for line in open(os.path.join(RESULTS, "runs.jsonl")) if line.strip()]
    order = {"mt": 0, "beam": 1}
    rows.sort(key=lambda r: (order[r["scene"]], r.get("protocol", "standard") != "standard", r["Ld"],
                             r["phi"] != "0", r["phi"], r.get("every") or 0))
    with open(os.path.join(RESULTS, "section.md"), "w") as f:
        f.write("\n".join(section(rows)) + "\n")
    print("wrote", os.path.join(RESULTS, "section.md"))


def main():
    if sys.argv[1:2] == ["report"]:
        return report()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=int, nargs="+", default=[22, 44])
    ap.add_argument("--angles", nargs="+", default=["0"])
    ap.add_argument("--scenes", nargs="+", default=["mt", "beam"])
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--protocol", choices=["standard", "hold"], default="standard",
                    help="hold: the deck's hold protocol, one bond per check (-var hold 1, rule worst; "
                         "the beam's load point stops at the first rupture, every 4000 (L/d)/44; the "
                         "panel's top stops at each rupture, every 3000 (L/d)/44, drag 1/transit while held)")
    ap.add_argument("--every", type=int, default=None,
                    help="hold: the check interval (default beam 4000 (L/d)/44, panel 3000 (L/d)/44)")
    args = ap.parse_args()
    os.makedirs(RESULTS, exist_ok=True)
    out = os.path.join(RESULTS, "runs.jsonl")
    for Ld in args.sizes:
        for phi in args.angles:
            for scene in args.scenes:
                with tempfile.TemporaryDirectory() as tmp:
                    qs, qs_recs, qs_wall = run_deck(args.launcher, scene, Ld, phi, "quasistatic", tmp)
                    dyn, dyn_recs, dyn_wall = run_deck(args.launcher, scene, Ld, phi, "dynamic", tmp,
                                                       protocol=args.protocol, every=args.every)
                    # both rupture files are kept with the results
                    keep = os.path.join(RESULTS, f"{scene}-Ld{Ld}-phi{phi}".replace("/", "_")
                                        + ("" if args.protocol == "standard" else f"-{args.protocol}")
                                        + (f"-every{args.every}" if args.protocol == "hold" and args.every else ""))
                    os.makedirs(keep, exist_ok=True)
                    for solver in ("quasistatic", "dynamic"):
                        shutil.copy(os.path.join(tmp, f"{solver}.rup"), os.path.join(keep, f"{solver}.rup"))
                fq, fd = fronts(qs_recs, scene, Ld), fronts(dyn_recs, scene, Ld)
                per = {}
                for side, seq in fq.items():
                    run = fd.get(side, [])
                    n, want, got = common_prefix([r[:2] for r in seq], [r[:2] for r in run], dyn_recs)
                    per[side] = {"exact": len(seq), "same": n, "exact_next": want, "run_next": got,
                                 "path_gap_d": path_gap(seq, run)}
                same = sum(p["same"] for p in per.values())
                total = sum(p["exact"] for p in per.values())
                # the load at the first rupture: Sigma sqrt(L)/K_IC (panel), P/P_ref (beam)
                first_q, first_d = (qs["value_first"], dyn["value_first"]) if scene == "mt" else (
                    qs["ratio"], dyn["ratio_first"])
                first_err = first_d / first_q - 1.0
                row = {"scene": scene, "Ld": Ld, "phi": phi, "protocol": args.protocol,
                       "every": (args.every or hold_every(Ld, scene)) if args.protocol == "hold" else None,
                       "value_first_exact": first_q,
                       "value_first_dynamic": first_d, "first_error": first_err, "fronts": per,
                       "same": same, "exact_ruptures": total, "run_ruptures": len(dyn_recs),
                       "kink_exact_deg": qs.get("kink_deg"), "kink_dynamic_deg": dyn.get("kink_deg"),
                       "wall_exact_s": round(qs_wall, 1), "wall_dynamic_s": round(dyn_wall, 1)}
                with open(out, "a") as f:
                    f.write(json.dumps(row) + "\n")
                print(f"{scene} L/d {Ld} phi {phi}: first rupture {first_d:.5f} vs exact "
                      f"{first_q:.5f} ({100 * first_err:+.3f}%); sequence: {same} of the exact "
                      f"solver's {total} ruptures in the same order along their fronts "
                      + "; ".join(f"{s}: {p['same']}/{p['exact']}"
                                  + (f" (then exact {p['exact_next']}, run {p['run_next']})" if p['same'] < p['exact'] else "")
                                  + (f", paths within {p['path_gap_d']:.2f} d" if p['path_gap_d'] is not None else "")
                                  for s, p in per.items())
                      + (f"; kink over 0.15 L {dyn.get('kink_deg')} vs exact {qs.get('kink_deg')} deg" if scene == "beam" else "")
                      + f"; wall {qs_wall:.0f} s / {dyn_wall:.0f} s", flush=True)


if __name__ == "__main__":
    main()
