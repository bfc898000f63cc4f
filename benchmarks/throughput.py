#!/usr/bin/python3
"""Throughput of the model against LAMMPS's own bonds and granular contacts (issue 17).

One 2D hexagonal lattice of touching disks (200 x 200 cells, 80,000 disks,
periodic; benchmarks/throughput/in.throughput), run for a fixed number of
steps from a small thermal agitation, in these configurations:

  harmonic   Debian's lmp: bond harmonic + fix nve (atom_style bond)
  granular   Debian's lmp: pair gran/hooke/history + fix nve/sphere (atom_style sphere)
  bond       lmp_brittle: bond brittle (damp 0.05) + fix nve/sphere, no fracture fix
  check10    the same with fix brittle/break every 10 steps
  check1     the same with fix brittle/break every step
  skip1      the same with skip yes (nothing here nears K_IC: every check but
             those at output steps is left out, skip's best case)

each on 1 and 2 MPI ranks. The configurations alternate within one
repeat, and the repeats follow one another, so a slow spell of the machine
hits all of them alike; each ratio is taken within one repeat (against that
repeat's harmonic run on the same ranks), and the table gives the median
and the range over the repeats. Time per step is LAMMPS's loop time over the
steps (setup excluded); peak memory is the largest resident set of the
processes (ru_maxrss: on 2 ranks, the larger rank).

    /usr/bin/python3 benchmarks/throughput.py              # 3 repeats, 400 steps: a few minutes
    /usr/bin/python3 benchmarks/throughput.py --quick      # 1 repeat, 100 steps
    /usr/bin/python3 benchmarks/throughput.py --label after --repeats 5

Writes benchmarks/results/throughput/<label>.json (the summary and every
run) and prints the table with the acceptance targets of issue 17.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "benchmarks", "throughput", "in.throughput")
RESULTS = os.path.join(ROOT, "benchmarks", "results", "throughput")

# name: (launcher key, deck variables)
CONFIGS = {
    "harmonic": ("lmp", {"model": "harmonic"}),
    "granular": ("lmp", {"model": "granular"}),
    "bond": ("brittle", {"model": "brittle"}),
    "check10": ("brittle", {"model": "brittle_check", "every": 10}),
    "check1": ("brittle", {"model": "brittle_check", "every": 1}),
    # with fix brittle/break skip yes: this deck has nothing near K_IC, so
    # skip leaves out nearly every check (its best case)
    "skip1": ("brittle", {"model": "brittle_check", "every": 1, "skip": "yes"}),
}
# --baseline LAUNCHER: the brittle configurations again with another build
# (e.g. the code before a change), in the same alternation
BASELINE = {f"{name}@base": ("base", v) for name, (key, v) in CONFIGS.items() if key == "brittle"}
# issue 17's acceptance: time per step against harmonic (1 rank), at most
TARGETS = {"check1": 3.0, "check10": 2.2, "bond": 2.0}
GRANULAR_MARGIN = 1.4    # check1 at least this much faster than granular
SPEEDUP_TARGET = 1.7     # 2 ranks against 1, for check1
MEMORY_TARGET = 2.0      # peak memory against harmonic, every configuration

LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU = re.compile(r"([0-9.]+)% CPU use with")


def run_one(cmd_prefix, launcher, variables, workdir):
    """One deck run: loop time (s), steps, atoms, peak resident set (MB)."""
    log = os.path.join(workdir, f"log{time.time_ns()}.lammps")
    cmd = cmd_prefix + [launcher, "-in", DECK, "-log", log, "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    proc = subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            env=env)
    _, status, usage = os.wait4(proc.pid, 0)
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    text = open(log).read() if os.path.exists(log) else ""
    m = LOOP.findall(text)
    if os.waitstatus_to_exitcode(status) != 0 or not m:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{err[-2000:]}\n{text[-2000:]}")
    loop, procs, steps, atoms = m[-1]
    cpu = CPU.findall(text)
    share = float(cpu[-1]) / 100.0 if cpu else 1.0
    return {"loop_s": float(loop), "cpu_s": float(loop) * share, "ranks": int(procs),
            "steps": int(steps), "atoms": int(atoms), "peak_mb": usage.ru_maxrss / 1024.0,
            "command": " ".join(cmd)}


def spread(values):
    return {"median": statistics.median(values), "min": min(values), "max": max(values),
            "n": len(values)}


def summarise(runs, configs, ranks):
    """Per configuration and rank count: per-step time, atom-steps/s, memory, their
    ratios to harmonic (taken within each repeat), and the 2-rank speed-up."""
    by = {}
    for r in runs:
        by.setdefault((r["repeat"], r["config"], r["ranks"]), r)
    repeats = sorted({r["repeat"] for r in runs})
    table = {}
    for nr in ranks:
        for c in configs:
            rows = [by[(k, c, nr)] for k in repeats if (k, c, nr) in by]
            ref = [by.get((k, "harmonic", nr)) for k in repeats if (k, c, nr) in by]
            per_step = [r["loop_s"] / r["steps"] for r in rows]
            rate = [r["atoms"] * r["steps"] / r["loop_s"] for r in rows]
            entry = {"ms_per_step": spread([1e3 * t for t in per_step]),
                     "cpu_ms_per_step": spread([1e3 * r["cpu_s"] / r["steps"] for r in rows]),
                     "atom_steps_per_s": spread(rate),
                     "peak_mb": spread([r["peak_mb"] for r in rows])}
            if all(ref):
                entry["time_ratio"] = spread([r["loop_s"] / r["steps"] / (h["loop_s"] / h["steps"])
                                              for r, h in zip(rows, ref)])
                entry["rate_ratio"] = spread([(r["atoms"] * r["steps"] / r["loop_s"]) /
                                              (h["atoms"] * h["steps"] / h["loop_s"])
                                              for r, h in zip(rows, ref)])
                entry["memory_ratio"] = spread([r["peak_mb"] / h["peak_mb"] for r, h in zip(rows, ref)])
                entry["cpu_ratio"] = spread([(r["cpu_s"] / r["steps"]) / (h["cpu_s"] / h["steps"])
                                             for r, h in zip(rows, ref)])
            if nr != 1:
                one = [by.get((k, c, 1)) for k in repeats if (k, c, nr) in by]
                if all(one):
                    entry["speedup"] = spread([(o["loop_s"] / o["steps"]) / (r["loop_s"] / r["steps"])
                                               for o, r in zip(one, rows)])
            table[f"{c}@{nr}"] = entry
    return table


def fmt(s, f="{:.2f}"):
    return f"{f.format(s['median'])} ({f.format(s['min'])}-{f.format(s['max'])})" if s else "-"


def print_table(table, configs, ranks, atoms):
    print(f"\n{atoms} disks; median (min-max) over the repeats; ratios against harmonic on the same ranks")
    head = (f"{'config':13s} {'ranks':>5s} {'ms/step':>22s} {'x harmonic':>20s} {'CPU x harmonic':>20s} "
            f"{'Matom-steps/s':>22s} {'peak MB':>18s} {'mem x harm.':>18s} {'2-rank speed-up':>18s}")
    print(head)
    for nr in ranks:
        for c in configs:
            e = table[f"{c}@{nr}"]
            rate = {k: (v / 1e6 if k != "n" else v) for k, v in e["atom_steps_per_s"].items()}
            print(f"{c:13s} {nr:5d} {fmt(e['ms_per_step']):>22s} {fmt(e.get('time_ratio')):>20s} "
                  f"{fmt(e.get('cpu_ratio')):>20s} {fmt(rate):>22s} {fmt(e['peak_mb'], '{:.0f}'):>18s} "
                  f"{fmt(e.get('memory_ratio')):>18s} {fmt(e.get('speedup')):>18s}")


def acceptance(table, ranks):
    """Issue 17's targets, from the 1-rank medians (and the 2-rank speed-up)."""
    out = []
    for c, limit in TARGETS.items():
        if f"{c}@1" in table and "time_ratio" in table[f"{c}@1"]:
            v = table[f"{c}@1"]["time_ratio"]["median"]
            out.append((f"{c}: time per step <= {limit}x harmonic", v, v <= limit))
    if "skip1@1" in table and "time_ratio" in table["skip1@1"]:
        v = table["skip1@1"]["time_ratio"]["median"]
        out.append((f"skip1 (check every step, skip yes; its best case): time per step <= "
                    f"{TARGETS['check1']}x harmonic", v, v <= TARGETS["check1"]))
    if "check1@1" in table and "granular@1" in table:
        v = table["granular@1"]["ms_per_step"]["median"] / table["check1@1"]["ms_per_step"]["median"]
        out.append((f"check1 >= {GRANULAR_MARGIN}x faster than granular", v, v >= GRANULAR_MARGIN))
    if 2 in ranks and "check1@2" in table and "speedup" in table["check1@2"]:
        v = table["check1@2"]["speedup"]["median"]
        out.append((f"check1: 2-rank speed-up >= {SPEEDUP_TARGET}", v, v >= SPEEDUP_TARGET))
    worst = max((table[f"{c}@1"]["memory_ratio"]["median"], c) for c in ("bond", "check10", "check1", "skip1")
                if f"{c}@1" in table and "memory_ratio" in table[f"{c}@1"])
    out.append((f"peak memory <= {MEMORY_TARGET}x harmonic (worst: {worst[1]})", worst[0],
                worst[0] <= MEMORY_TARGET))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="1 repeat of 100 steps")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--steps", type=int, default=400)
    ap.add_argument("--cells", type=int, default=200, help="lattice cells per side (2 disks each)")
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--configs", default=",".join(CONFIGS))
    ap.add_argument("--label", default="latest", help="results file benchmarks/results/throughput/LABEL.json")
    ap.add_argument("--lmp", default="/usr/bin/lmp")
    ap.add_argument("--brittle", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--baseline", help="lmp_brittle of another build: its bond, check10 and check1 "
                    "run too, as bond@base, ... (a before/after comparison in one run)")
    ap.add_argument("--no-save", action="store_true")
    args = ap.parse_args()
    if args.quick:
        args.repeats, args.steps = 1, 100
    configs = args.configs.split(",")
    if "harmonic" not in configs:
        configs.insert(0, "harmonic")
    ranks = [int(r) for r in args.ranks.split(",")]
    launchers = {"lmp": args.lmp, "brittle": args.brittle, "base": args.baseline}
    if args.baseline:
        CONFIGS.update(BASELINE)
        configs += [c for c in BASELINE if c.split("@")[0] in configs]
    mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np"]

    runs = []
    start = time.time()
    total = args.repeats * len(ranks) * len(configs)
    with tempfile.TemporaryDirectory() as tmp:
        for rep in range(args.repeats):
            for nr in ranks:
                for c in configs:
                    key, variables = CONFIGS[c]
                    variables = dict(variables, cells=args.cells, steps=args.steps)
                    prefix = [] if nr == 1 else mpirun + [str(nr)]
                    r = run_one(prefix, launchers[key], variables, tmp)
                    r.update(repeat=rep, config=c)
                    runs.append(r)
                    done = len(runs)
                    eta = (time.time() - start) / done * (total - done)
                    print(f"[{done}/{total}] repeat {rep} {c:13s} {nr} rank(s): "
                          f"{1e3 * r['loop_s'] / r['steps']:8.2f} ms/step, {r['peak_mb']:7.1f} MB"
                          f"  (ETA {eta:.0f} s)", flush=True)
    table = summarise(runs, configs, ranks)
    atoms = runs[0]["atoms"]
    print_table(table, configs, ranks, atoms)
    checks = acceptance(table, ranks)
    print("\nacceptance (issue 17, 1-rank medians of the wall time):")
    for text, value, ok in checks:
        print(f"  {'met   ' if ok else 'MISSED'} {text}: {value:.2f}")
    cpu = {c: table[f"{c}@1"]["cpu_ratio"]["median"] for c in TARGETS
           if f"{c}@1" in table and "cpu_ratio" in table[f"{c}@1"]}
    if cpu:
        print("  the same from the loop's CPU time (less sensitive to other jobs on the machine): " +
              ", ".join(f"{c} {v:.2f}x" for c, v in cpu.items()))
    speedups = {}
    for nr in ranks:
        for c in configs:
            if c.endswith("@base") and f"{c}@{nr}" in table and f"{c[:-5]}@{nr}" in table:
                new, old = table[f"{c[:-5]}@{nr}"], table[f"{c}@{nr}"]
                speedups[f"{c[:-5]}@{nr}"] = {
                    "wall": old["ms_per_step"]["median"] / new["ms_per_step"]["median"],
                    "cpu": old["cpu_ms_per_step"]["median"] / new["cpu_ms_per_step"]["median"]}
    if speedups:
        print("\nspeed-up against the baseline build (its time / this build's time, medians):")
        for k, v in speedups.items():
            print(f"  {k:12s} wall {v['wall']:.2f}x, CPU {v['cpu']:.2f}x")
    result = {"label": args.label, "date": time.strftime("%Y-%m-%d %H:%M:%S"),
              "command": " ".join([sys.executable] + sys.argv), "atoms": atoms,
              "steps": args.steps, "repeats": args.repeats, "host_cpus": os.cpu_count(),
              "load_average_end": os.getloadavg(), "table": table,
              "acceptance": [{"target": t, "value": v, "met": ok} for t, v, ok in checks],
              "baseline": args.baseline, "speedup_against_baseline": speedups,
              "runs": runs}
    if not args.no_save:
        os.makedirs(RESULTS, exist_ok=True)
        path = os.path.join(RESULTS, f"{args.label}.json")
        with open(path, "w") as f:
            json.dump(result, f, indent=1)
        print(f"\nwrote {os.path.relpath(path, ROOT)}")


if __name__ == "__main__":
    main()
