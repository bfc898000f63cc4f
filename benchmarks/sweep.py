#!/usr/bin/python3
"""Benchmark matrix runner (issue 5): what accuracy costs in time.

Runs every benchmark scene of the examples over its L/d range, each case at
two loading rates (T and 2T wave transits to the reference peak; the rate
error is linear, so 2 v(2T) - v(T) is the rate-converged value), side by
side on the cores or with MPI ranks per case. Each run is one JSON line
written by the deck (brittle/result), extended with the peak memory; runs
already in the results file are skipped, so an interrupted sweep resumes.

    /usr/bin/python3 benchmarks/sweep.py run --preset quick          # L/d <= 22, ~10 min on 2 cores
    /usr/bin/python3 benchmarks/sweep.py run --preset full --jobs 2  # everything (hours)
    /usr/bin/python3 benchmarks/sweep.py run --preset full --ranks 2 --jobs 1 --only Ld=88
    /usr/bin/python3 benchmarks/sweep.py run --preset full --solver quasistatic   # brittle/quasistatic, minutes
    /usr/bin/python3 benchmarks/sweep.py run --preset large --solver quasistatic  # L/d 176 and 352
    /usr/bin/python3 benchmarks/sweep.py run --preset full --solver quasistatic --lattice-factor auto
    /usr/bin/python3 benchmarks/sweep.py list --preset full
    /usr/bin/python3 benchmarks/sweep.py import benchmarks/results/mixed_mode.runs.jsonl
    /usr/bin/python3 benchmarks/report.py                            # REPORT.md from the results
"""
import argparse
import concurrent.futures as cf
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "benchmarks", "results", "sweep")
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from references import AL, EXACT    # noqa: E402

# each scene: its deck and the variables that select it
SCENES = {
    "mt": ("examples/tension-panel/in.panel", {"scene": "mt"}),
    "dent": ("examples/tension-panel/in.panel", {"scene": "dent"}),
    "beam": ("examples/beam/in.beam", {}),
    "biaxial": ("examples/biaxial/in.biaxial", {}),
}


class Case:
    """One point of the matrix; it runs at each transit count in rates."""

    def __init__(self, scene, Ld, phi="0", rates=(40, 80), **params):
        self.scene, self.Ld, self.phi, self.rates, self.params = scene, Ld, phi, rates, params

    def key(self, transits=None):
        parts = [self.scene, f"Ld{self.Ld}", f"phi{self.phi}"]
        parts += [f"{k}{v}" for k, v in sorted(self.params.items())]
        if transits is not None:
            parts.append(f"T{transits:g}")
        return "-".join(parts).replace("/", "_")

    def exact(self):
        if self.phi != "0":
            return None
        if self.scene in ("mt", "dent") and self.params.get("aL") in AL:
            table = EXACT.get((self.scene, self.Ld))
            return table[AL.index(self.params["aL"])] if table else None
        # the beam: MODEL.md 6's values are for tips that differ from in.beam's (lean load) at
        # L/d 22 and 44; its exact value is the quasi-static solver's (static.jsonl)
        return None

    def cost(self):
        """Relative cost: particles x steps ~ (L/d)^3 x transits."""
        size = {"mt": 3.0, "dent": 3.0, "beam": 2.2, "biaxial": 1.0}[self.scene]
        return size * self.Ld ** 3 * sum(self.rates)


def preset(name):
    if name == "large":    # for the quasi-static command: sizes the dynamic decks cannot reach
        cases = [Case(scene, 176, aL=a) for scene in ("mt", "dent") for a in AL]
        cases += [Case(scene, 352, aL="4/22") for scene in ("mt", "dent")]
        cases += [Case(scene, 176, phi="PI/6", aL="4/22") for scene in ("mt", "dent")]
        cases.append(Case("beam", 176, rates=(80, 160)))
        return cases
    cases = []
    lds = [11, 22] if name == "quick" else [11, 22, 44, 88]
    for Ld in lds:
        for scene in ("mt", "dent"):
            cases += [Case(scene, Ld, aL=a) for a in AL]
    if name == "full":
        for Ld in (44, 88):
            for scene in ("mt", "dent"):
                cases += [Case(scene, Ld, phi="PI/6", aL="4/22")]
    # the beam rings under its point load: its decks damp the lowest mode and
    # load over 80 and 160 transits (examples/beam/README.md); the biaxial
    # plate is a path, read at one rate
    for Ld in ([22] if name == "quick" else [22, 44, 88]):
        cases.append(Case("beam", Ld, rates=(80, 160)))
    if name == "full":
        cases.append(Case("biaxial", 88, rates=(40,), alpha=60, aL=0.41))
    return cases


def select(cases, only):
    """--only Ld=88 scene=beam: keep the cases matching every condition."""
    for cond in only or []:
        k, v = cond.split("=", 1)
        cases = [c for c in cases if str(getattr(c, k, c.params.get(k))) == v]
    return cases


def load_runs(path):
    runs = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    runs[r["key"]] = r
    return runs


def private_deck(deck_rel, workdir):
    """A private copy of a deck in workdir (LAMMPS reads its input as it goes,
    so an edit during a sweep must not reach running cases); run it from the
    deck's own folder, for its relative paths."""
    deck = os.path.join(workdir, os.path.basename(os.path.dirname(deck_rel)) + "." + os.path.basename(deck_rel))
    if not os.path.exists(deck):
        shutil.copy(os.path.join(ROOT, deck_rel), deck)
    return deck


def run_all(todo, run, path, jobs, name, report):
    """run(item) for every item of todo, jobs at a time; each JSON line is
    appended to path as it comes (an interrupted sweep keeps what finished),
    then report(n, item, line). A RuntimeError fails that item alone. Returns the
    number of items that failed."""
    failed = 0
    with cf.ThreadPoolExecutor(max_workers=jobs) as pool, open(path, "a") as out:
        futs = {pool.submit(run, item): item for item in todo}
        for n, fut in enumerate(cf.as_completed(futs), 1):
            try:
                line = fut.result()
            except RuntimeError as e:
                failed += 1
                print(f"FAILED {name(futs[fut])}: {e}", file=sys.stderr, flush=True)
                continue
            out.write(json.dumps(line) + "\n")
            out.flush()
            report(n, futs[fut], line)
    return failed


def run_one(args, case, transits, workdir):
    """Run the deck once; return its JSON result line with key, memory, command."""
    deck_rel, fixed = SCENES[case.scene]
    deck = os.path.join(workdir, case.scene + "." + os.path.basename(deck_rel))
    result = os.path.join(workdir, case.key(transits) + ".json")
    variables = dict(fixed, Ld=case.Ld, phi=case.phi, transits=transits, result=result, **case.params)
    if case.scene in ("beam", "biaxial"):    # their files, private to the run
        stem = os.path.join(workdir, case.key(transits))
        variables.update(ruptures=stem + ".ruptures", series=stem + ".series", dump="no",
                         kinkfile=stem + ".kink", pathfile=stem + ".path.json")
    cmd = [args.launcher, "-in", deck, "-log", "none", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if args.ranks > 1:
        mpi = ["mpirun", "-np", str(args.ranks), "--oversubscribe"]
        if os.geteuid() == 0:
            mpi.append("--allow-run-as-root")
        cmd = mpi + cmd
    # the deck's folder, for its includes; a private copy of the deck, since
    # LAMMPS reads its input as it goes
    line, usage = run_for_line(cmd, os.path.join(ROOT, os.path.dirname(deck_rel)), result)
    line.update(key=case.key(transits), case=case.key(), transits=transits,
                peak_rss_mb=round(usage.ru_maxrss / 1024.0, 1),
                command=reproduce(cmd, deck, deck_rel, result))
    return line


def run_for_line(cmd, cwd, result):
    """Run cmd in cwd; return the last JSON line it wrote to result, and the
    child's resource usage (its peak memory)."""
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    code = os.waitstatus_to_exitcode(status)
    if code != 0 or not os.path.exists(result):
        raise RuntimeError(f"{' '.join(cmd)} failed ({code}):\n{out[-3000:]}")
    with open(result) as f:
        return json.loads(f.read().strip().splitlines()[-1]), usage


STATIC = os.path.join(ROOT, "benchmarks", "static_reference.py")


def static_cases(cases):
    """The cases the quasi-static reference solver covers: phi = 0 panels and beam."""
    return [c for c in cases if c.phi == "0" and c.scene in ("mt", "dent", "beam")]


def run_static(args, case, workdir):
    """One exact quasi-static solve (benchmarks/static_reference.py) of the case:
    its first-rupture load; the JSON line with wall time and memory of the process."""
    result = os.path.join(workdir, case.key() + ".static.json")
    if case.scene == "beam":
        cmd = [sys.executable, STATIC, "beam", "--Ld", str(case.Ld), "--result", result,
               "--out", os.path.join(workdir, case.key())]
    else:
        cmd = [sys.executable, STATIC, "panel", "--kind", case.scene, "--aL", case.params["aL"],
               "--Ld", str(case.Ld), "--result", result]
    start = time.time()
    line, usage = run_for_line(cmd, ROOT, result)
    line.update(key=case.key() + "-static", case=case.key(), wall_s=round(time.time() - start, 2),
                peak_rss_mb=round(usage.ru_maxrss / 1024.0, 1),
                command=" ".join(os.path.relpath(c, ROOT) if c.startswith(ROOT) else c
                                 for c in cmd if c != result and not c.startswith(workdir)))
    return line


def cmd_run_static(args, cases):
    path = os.path.join(args.results, "static.jsonl")
    have = load_runs(path)
    todo = [c for c in static_cases(cases) if c.key() + "-static" not in have]
    print(f"quasi-static solver: {len(todo)} cases to do, {args.jobs} at a time", flush=True)
    workdir = tempfile.mkdtemp(prefix="sweep-static.")
    start = time.time()
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as pool, open(path, "a") as out:
        futs = {pool.submit(run_static, args, c, workdir): c for c in todo}
        for n, fut in enumerate(cf.as_completed(futs), 1):
            line = fut.result()
            out.write(json.dumps(line) + "\n")
            out.flush()
            print(f"[{n}/{len(todo)}] {line['key']}: value {line['value']:.6f} "
                  f"{100 * line['error']:+.2f}% vs LEFM, {line['wall_s']:.1f} s, {line['peak_rss_mb']} MB | "
                  f"elapsed {(time.time() - start) / 60:.1f} min", flush=True)
    shutil.rmtree(workdir, ignore_errors=True)
    return 0


def run_quasistatic(args, case, workdir):
    """The deck of the case with -var solver quasistatic (brittle/quasistatic):
    its JSON line, with the wall time and memory of the process."""
    deck_rel, fixed = SCENES[case.scene]
    result = os.path.join(workdir, case.key() + ".quasistatic.json")
    variables = dict(fixed, Ld=case.Ld, phi=case.phi, solver="quasistatic", result=result, **case.params)
    if case.scene in ("beam", "biaxial"):
        stem = os.path.join(workdir, case.key())
        variables.update(ruptures=stem + ".ruptures", series=stem + ".series", dump="no",
                         kinkfile=stem + ".kink", pathfile=stem + ".path.json")
    if case.scene == "biaxial":    # its crack-face check reads the final lattice and bonds
        variables.update(dump="yes", lattice=stem + ".lattice", bonds=stem + ".bonds")
    # a private copy of the deck, since LAMMPS reads its input as it goes
    deck = os.path.join(workdir, case.scene + "." + os.path.basename(deck_rel))
    if not os.path.exists(deck):
        shutil.copy(os.path.join(ROOT, deck_rel), deck)
    cmd = [args.launcher, "-in", deck, "-log", "none", "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    start = time.time()
    line, usage = run_for_line(cmd, os.path.join(ROOT, os.path.dirname(deck_rel)), result)
    line.update(key=case.key() + "-quasistatic", case=case.key(), process_s=round(time.time() - start, 2),
                peak_rss_mb=round(usage.ru_maxrss / 1024.0, 1),
                command=reproduce(cmd, deck, deck_rel, result))
    return line


def cmd_run_quasistatic(args, cases):
    path = os.path.join(args.results, "quasistatic.jsonl")
    have = load_runs(path)
    todo = [c for c in cases if c.key() + "-quasistatic" not in have]
    todo.sort(key=lambda c: c.cost())
    print(f"brittle/quasistatic: {len(todo)} cases to do, one at a time", flush=True)
    workdir = tempfile.mkdtemp(prefix="sweep-qs.")
    start = time.time()

    def report(n, _, line):
        err = line.get("error")
        err = f"{100 * err:+.2f}% vs LEFM" if isinstance(err, (int, float)) else ""
        print(f"[{n}/{len(todo)}] {line['key']}: value {line['value']} {err}, {line['process_s']:.1f} s, "
              f"{line['peak_rss_mb']} MB | elapsed {(time.time() - start) / 60:.1f} min", flush=True)

    # one at a time: a single worker runs the cases in order
    failed = run_all(todo, lambda c: run_quasistatic(args, c, workdir), path, 1, lambda c: c.key(), report)
    shutil.rmtree(workdir, ignore_errors=True)
    return 1 if failed else 0


def reproduce(cmd, deck, deck_rel, result):
    """The command line to repeat a run from the top of the repository."""
    out = []
    for c in cmd:
        if c == deck:
            c = deck_rel
        elif c == result:
            c = "none"
        elif c.startswith(os.path.dirname(result) + os.sep):    # a private output file
            c = os.path.basename(c)
        elif c.startswith(ROOT):
            c = os.path.relpath(c, ROOT)
        out.append(c)
    return " ".join(out)


class Progress:
    """Counts finished runs and estimates the time left from the cost model."""

    def __init__(self, todo):
        self.total = sum(c.cost() / sum(c.rates) * t for c, t in todo)
        self.done, self.n, self.count, self.start = 0.0, 0, len(todo), time.time()
        self.lock = threading.Lock()

    def finished(self, case, transits, line):
        with self.lock:
            self.n += 1
            self.done += case.cost() / sum(case.rates) * transits
            elapsed = time.time() - self.start
            eta = elapsed * (self.total - self.done) / self.done if self.done else 0.0
            err = line.get("error")
            err = f"{100 * err:+.2f}% vs LEFM" if isinstance(err, (int, float)) else ""
            print(f"[{self.n}/{self.count}] {case.key(transits)}: value {line.get('value')} {err}, "
                  f"{line.get('wall_s', 0):.0f} s, {line['peak_rss_mb']} MB | elapsed "
                  f"{elapsed / 60:.1f} min, ETA {eta / 60:.1f} min", flush=True)


def with_factor(cases, factor):
    """the cases with fix brittle/break's lattice_factor (a separate key)"""
    if factor in (None, "none"):
        return cases
    for c in cases:
        c.params["lattice_factor"] = factor
    return cases


def cmd_run(args):
    cases = with_factor(select(preset(args.preset), args.only), args.lattice_factor)
    if args.solver == "static":
        os.makedirs(args.results, exist_ok=True)
        return cmd_run_static(args, cases)
    if args.solver == "quasistatic":
        os.makedirs(args.results, exist_ok=True)
        return cmd_run_quasistatic(args, cases)
    runs_path = os.path.join(args.results, "runs.jsonl")
    os.makedirs(args.results, exist_ok=True)
    have = load_runs(runs_path)
    todo = [(c, t) for c in cases for t in c.rates if c.key(t) not in have]
    # biggest first, so the pool ends together; or smallest first, so an
    # interrupted sweep has whole L/d levels
    sign = 1 if args.order == "small-first" else -1
    todo.sort(key=lambda j: sign * j[0].cost() * j[1])
    print(f"{len(cases)} cases, {len(todo)} runs to do ({sum(len(c.rates) for c in cases) - len(todo)} "
          f"already in {os.path.relpath(runs_path, ROOT)}), {args.jobs} at a time x {args.ranks} rank(s)",
          flush=True)
    if not todo:
        return 0
    workdir = tempfile.mkdtemp(prefix="sweep.")
    for scene in {c.scene for c, _ in todo}:
        src = os.path.join(ROOT, SCENES[scene][0])
        shutil.copy(src, os.path.join(workdir, scene + "." + os.path.basename(src)))
    progress = Progress(todo)
    failed = run_all(todo, lambda ct: run_one(args, ct[0], ct[1], workdir), runs_path, args.jobs,
                     lambda ct: ct[0].key(ct[1]), lambda n, ct, line: progress.finished(ct[0], ct[1], line))
    shutil.rmtree(workdir, ignore_errors=True)
    print(f"done in {(time.time() - progress.start) / 60:.1f} min, {failed} failed; "
          f"results in {os.path.relpath(runs_path, ROOT)}")
    return 1 if failed else 0


def cmd_import(args):
    """Take deck result lines run by another driver (e.g. benchmarks/mixed_mode.py)
    into the results, for the preset's cases they match; each keeps its source."""
    runs_path = os.path.join(args.results, "runs.jsonl")
    have = load_runs(runs_path)
    by_key = {}
    for c in preset("full"):
        for t in c.rates:
            by_key[c.key(t)] = c
    added = 0
    taken = []
    with open(args.file) as f:
        for line in f:
            r = json.loads(line)
            # the decks' defaults: line-of-centres contacts; the biaxial plate: auto (face contacts
            # on a compressed pre-crack)
            if args.scene and r["scene"] != args.scene:
                continue
            default_contact = "auto" if r["scene"] == "biaxial" else "yes"
            if r.get("ranks", 1) != 1 or r.get("contact", default_contact) != default_contact:
                continue
            phi = "0" if abs(float(r.get("phi", 0))) < 1e-9 else "PI/6"
            params = {k: r[k] for k in ("aL", "alpha") if r["scene"] == "biaxial" and k in r}
            key = Case(r["scene"], int(r["Ld"]), phi=phi, **params).key(float(r["transits"]))
            if key not in by_key or (key in have and not args.replace):
                continue
            r.update(key=key, case=by_key[key].key(), transits=float(r["transits"]),
                     source=os.path.relpath(os.path.abspath(args.file), ROOT))
            have[key] = r
            taken.append(key)
            added += 1
    # rewrite the results in their order, the taken runs in place of any they replace
    with open(runs_path, "w") as out:
        for r in have.values():
            out.write(json.dumps(r) + "\n")
    print(f"{added} runs taken from {args.file}")


def cmd_list(args):
    cases = select(preset(args.preset), args.only)
    have = load_runs(os.path.join(args.results, "runs.jsonl"))
    for c in cases:
        state = " ".join(f"T{t}:{'done' if c.key(t) in have else '-'}" for t in c.rates)
        print(f"{c.key():40} exact {c.exact()}  {state}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    for name in ("run", "list"):
        p = sub.add_parser(name)
        p.add_argument("--preset", choices=["quick", "full", "large"], default="quick")
        p.add_argument("--only", nargs="*", help="conditions key=value (scene, Ld, phi, aL)")
        p.add_argument("--results", default=RESULTS)
    imp = sub.add_parser("import", help="take result lines of another driver")
    imp.add_argument("file")
    imp.add_argument("--results", default=RESULTS)
    run = sub.choices["run"]
    run.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="runs side by side")
    run.add_argument("--ranks", type=int, default=1, help="MPI ranks per run")
    run.add_argument("--order", choices=["big-first", "small-first"], default="big-first")
    run.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    run.add_argument("--lattice-factor", default=None,
                     help="fix brittle/break lattice_factor for every case (auto or a value; "
                          "default none, the paper's criterion); the cases get their own keys")
    run.add_argument("--solver", choices=["dynamic", "static", "quasistatic"], default="dynamic",
                     help="the decks (dynamic), or the exact quasi-static reference solver "
                          "(benchmarks/static_reference.py: phi = 0 panels and beam, into static.jsonl)")
    imp.add_argument("--scene", help="take only this scene's lines")
    imp.add_argument("--replace", action="store_true",
                     help="replace the stored runs of the same cases (e.g. after a deck default changed)")
    args = ap.parse_args()
    args.results = os.path.abspath(args.results)
    return {"run": cmd_run, "list": cmd_list, "import": cmd_import}[args.command](args)


if __name__ == "__main__":
    sys.exit(main())
