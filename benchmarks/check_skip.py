#!/usr/bin/python3
"""What fix brittle/break skip yes saves on the benchmark decks (issue 17's
optional adaptive check): each deck run with skip no and skip yes,
alternating, the pair repeated; the loop time of each, the checks left
out, and whether the rupture files are the same byte for byte.

    /usr/bin/python3 benchmarks/check_skip.py                 # L/d 22 and 44, 2 repeats: ~15 min
    /usr/bin/python3 benchmarks/check_skip.py --sizes 22 --repeats 1
    /usr/bin/python3 benchmarks/check_skip.py --report session5   # section.md from stored results

Writes benchmarks/results/check_skip/<label>.json, prints the table, and
writes section.md there (REPORT.md's "Skipping checks", by report.py).
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EX = os.path.join(ROOT, "examples")
RESULTS = os.path.join(ROOT, "benchmarks", "results", "check_skip")
LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps")
SKIPPED = re.compile(r"skip left out (\d+) checks so far")

# name: (folder, deck, variables)
SCENES = {
    "MT 4/22 (timing crossing)": ("tension-panel", "in.panel", {}),
    "MT 4/22 (timing check)": ("tension-panel", "in.panel", {"timing": "check"}),
    "DENT 4/22": ("tension-panel", "in.panel", {"scene": "dent"}),
    "MT 4/22 phi pi/6, pairs tip": ("tension-panel", "in.panel", {"phi": "PI/6", "pairs": "tip"}),
    "beam": ("beam", "in.beam", {}),
    "biaxial (every 400, rule worst)": ("biaxial", "in.biaxial", {}),
}


def run(launcher, folder, deck, variables, skip):
    with tempfile.TemporaryDirectory() as tmp:
        ruptures = os.path.join(tmp, "ruptures")
        cmd = [launcher, "-in", deck, "-log", "none", "-var", "skip", skip, "-var", "ruptures", ruptures]
        for k, v in variables.items():
            cmd += ["-var", k, str(v)]
        p = subprocess.run(cmd, cwd=os.path.join(EX, folder), capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
        loops = LOOP.findall(p.stdout)
        main = max(loops, key=lambda m: int(m[2]))    # the run with the most steps
        skipped = [int(n) for n in SKIPPED.findall(p.stdout)]
        return {"loop_s": float(main[0]), "steps": int(main[2]), "skipped": max(skipped, default=0),
                "ruptures": open(ruptures).read(), "command": cmd}


def section(rows, label):
    """REPORT.md's section from the rows of one results file."""
    L = ["", "## Skipping checks that cannot break", "",
         "fix brittle/break `skip yes` leaves out every check it can prove would find no bond at K_IC "
         "(doc/fix_brittle_break.rst, `src/BRITTLE-DEM/brittle_check_skip.h`): each deck with `-var skip no` "
         f"and `yes`, one after the other (`/usr/bin/python3 benchmarks/check_skip.py`, results `{label}.json`). "
         "*identical*: the two rupture files are the same byte for byte.", "",
         "| scene | L/d | steps | checks left out | loop s, skip no | skip yes | speed-up | ruptures |",
         "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        no, yes = statistics.median(r["loop_no_s"]), statistics.median(r["loop_yes_s"])
        L.append(f"| {r['scene']} | {r['Ld']} | {r['steps']} | {r['skipped']} ({r['skipped'] / r['steps']:.1%}) | "
                 f"{no:.1f} | {yes:.1f} | {no / yes:.2f}x | {r['ruptures']}, "
                 f"{'identical' if r['same_ruptures'] else 'DIFFERENT'} |")
    return L


def write_section(rows, label):
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "section.md"), "w") as f:
        f.write("\n".join(section(rows, label)) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--sizes", type=int, nargs="+", default=[22, 44])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--scenes", nargs="+", default=list(SCENES))
    ap.add_argument("--label", default="latest")
    ap.add_argument("--report", metavar="LABEL", help="only write section.md from results LABEL.json")
    args = ap.parse_args()
    if args.report:
        with open(os.path.join(RESULTS, f"{args.report}.json")) as f:
            write_section(json.load(f)["rows"], args.report)
        return
    rows = []
    print("| scene | L/d | steps | checks left out | loop s, skip no | skip yes | speed-up | ruptures |")
    print("|---|---|---|---|---|---|---|---|")
    for name in args.scenes:
        folder, deck, variables = SCENES[name]
        for Ld in args.sizes:
            v = dict(variables, Ld=Ld)
            times = {"no": [], "yes": []}
            same = True
            for _ in range(args.repeats):
                r = {skip: run(args.launcher, folder, deck, v, skip) for skip in ("no", "yes")}
                same &= r["no"]["ruptures"] == r["yes"]["ruptures"]
                for skip in ("no", "yes"):
                    times[skip].append(r[skip]["loop_s"])
            no, yes = statistics.median(times["no"]), statistics.median(times["yes"])
            nrup = sum(1 for line in r["no"]["ruptures"].splitlines() if not line.startswith("#"))
            row = {"scene": name, "Ld": Ld, "steps": r["yes"]["steps"], "skipped": r["yes"]["skipped"],
                   "loop_no_s": times["no"], "loop_yes_s": times["yes"], "speedup": no / yes,
                   "ruptures": nrup, "same_ruptures": same}
            rows.append(row)
            print(f"| {name} | {Ld} | {row['steps']} | {row['skipped']} ({row['skipped'] / row['steps']:.1%}) | "
                  f"{no:.1f} | {yes:.1f} | {no / yes:.2f}x | {nrup}, {'identical' if same else 'DIFFERENT'} |",
                  flush=True)
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, f"{args.label}.json")
    with open(path, "w") as f:
        json.dump({"rows": rows, "sizes": args.sizes, "repeats": args.repeats}, f, indent=1)
    write_section(rows, args.label)
    print(f"wrote {path} and section.md")


if __name__ == "__main__":
    main()
