#!/usr/bin/python3
"""fix brittle/break skip yes changes nothing but the time (brittle_check_skip.h):
each deck below run with skip no and skip yes must write the same rupture
file, byte for byte, and print the same results (every line the deck
prints about its scene), while skip leaves out checks. Timing crossing
(the panels' and the beam's default) and timing check, pairs intact and
tip, a lattice at pi/6 whose damage spreads, 2 ranks, and a sudden load
whose first rupture comes at the check after a skipped one.

    test_check_skip.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import os
import re
import subprocess
import sys
import tempfile
import time

lmp, mpiexec, root = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
ex = os.path.join(root, "examples")
CASES = [
    # name, deck folder, deck, ranks, variables
    ("panel MT 4/22 phi pi/6 pairs tip, timing crossing", "tension-panel", "in.panel", 1,
     {"Ld": 22, "phi": "PI/6", "pairs": "tip"}),
    ("panel MT 4/22 pairs intact, timing check, 2 ranks", "tension-panel", "in.panel", 2,
     {"Ld": 22, "timing": "check"}),
    ("panel DENT 6/22 pairs tip, timing crossing, 2 ranks", "tension-panel", "in.panel", 2,
     {"Ld": 22, "scene": "dent", "aL": "6/22", "pairs": "tip"}),
    ("beam, timing crossing", "beam", "in.beam", 1, {"Ld": 22}),
    ("biaxial plate, every step, rule all", "biaxial", "in.biaxial", 1, {"Ld": 22, "every": 1, "rule": "all"}),
]
SCENE_LINE = re.compile(r"^(panel|beam|biaxial):.*$", re.M)
SKIPPED = re.compile(r"skip left out (\d+) checks so far")

failed = 0
for name, folder, deck, ranks, variables in CASES:
    out = {}
    for skip in ("no", "yes"):
        with tempfile.TemporaryDirectory() as tmp:
            ruptures = os.path.join(tmp, "ruptures")
            cmd = [lmp, "-in", deck, "-log", "none", "-var", "skip", skip, "-var", "ruptures", ruptures]
            if ranks > 1:
                cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
            for k, v in variables.items():
                cmd += ["-var", k, str(v)]
            start = time.time()
            run = subprocess.run(cmd, cwd=os.path.join(ex, folder), capture_output=True, text=True)
            wall = time.time() - start
            if run.returncode != 0 or not os.path.exists(ruptures):
                print(f"FAIL {name}, skip {skip}: the deck stopped\n{run.stdout[-3000:]}\n{run.stderr[-2000:]}")
                failed += 1
                break
            skipped = [int(n) for n in SKIPPED.findall(run.stdout)]
            lines = [m.group(0) for m in SCENE_LINE.finditer(run.stdout)]
            out[skip] = (open(ruptures).read(), lines, max(skipped, default=0), wall)
    if len(out) < 2:
        continue
    (rec_no, lines_no, _, wall_no), (rec_yes, lines_yes, skipped, wall_yes) = out["no"], out["yes"]
    nrec = sum(1 for line in rec_no.splitlines() if not line.startswith("#"))
    ok_rec = rec_no == rec_yes and nrec > 0
    ok_lines = lines_no == lines_yes and len(lines_no) > 0
    ok_skip = skipped > 0
    print(f"{'ok  ' if ok_rec and ok_lines and ok_skip else 'FAIL'} {name}: {nrec} ruptures "
          f"{'the same' if ok_rec else 'DIFFER'}, {len(lines_no)} result lines "
          f"{'the same' if ok_lines else 'DIFFER'}; {skipped} checks left out; {wall_no:.1f} s -> {wall_yes:.1f} s")
    if not ok_lines:
        for a, b in zip(lines_no, lines_yes):
            if a != b:
                print(f"    skip no : {a}\n    skip yes: {b}")
    failed += not (ok_rec and ok_lines and ok_skip)

# a skipped check followed at once by a rupture (tests/decks/in.skip_jump: a
# sudden load): the check after it interpolates from the ratios of the skipped
# step, which skip takes from that step's samples. Left out, the rupture
# records and the final state differ (measured when this test was written)
with tempfile.TemporaryDirectory() as tmp:
    got = {}
    for skip in ("no", "yes"):
        run = subprocess.run([lmp, "-in", os.path.join(root, "tests", "decks", "in.skip_jump"), "-log", "none",
                              "-var", "skip", skip, "-var", "out", skip], cwd=tmp, capture_output=True, text=True)
        if run.returncode != 0:
            print(f"FAIL jump, skip {skip}: the deck stopped\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}")
            failed += 1
            break
        got[skip] = (open(os.path.join(tmp, f"{skip}.ruptures")).read(), open(os.path.join(tmp, f"{skip}.final")).read(),
                     max([int(n) for n in SKIPPED.findall(run.stdout)], default=0))
    if len(got) == 2:
        nrec = sum(1 for line in got["no"][0].splitlines() if not line.startswith("#"))
        ok = got["no"][:2] == got["yes"][:2] and nrec > 0 and got["yes"][2] > 0
        print(f"{'ok  ' if ok else 'FAIL'} sudden load, timing crossing every 4 steps: {nrec} ruptures and the final "
              f"state {'the same' if ok else 'DIFFER (or nothing skipped)'}; {got['yes'][2]} checks left out")
        failed += not ok

# the same deck undamped, its run ended by fix halt at step 200, whose check
# skip left out, and continued by a second run: the second run's first check
# (step 204, 41 ruptures) needs the ratios of step 200, which only the second
# run's setup has sampled. The same rupture sequence (steps, atoms), and the
# positions within 1e-10 d of the single run's (a second run sorts the atoms,
# so forces are summed in another order: 1e-12 d measured; without the
# ratios of step 200 the runs part at step 216, by 12 d)
def state(path):
    with open(path) as f:
        rows = [line.split() for line in f.readlines()[9:]]
    return {r[0]: (float(r[1]), float(r[2])) for r in rows}


with tempfile.TemporaryDirectory() as tmp:
    for name, extra in (("one", []), ("two", ["-var", "halt", "200"])):
        subprocess.run([lmp, "-in", os.path.join(root, "tests", "decks", "in.skip_jump"), "-log", "none", "-screen",
                        "none", "-var", "damp", "0.0", "-var", "out", name] + extra, cwd=tmp, check=True)
    seq = [[line.split()[:3] for line in open(os.path.join(tmp, f"{n}.ruptures")) if not line.startswith("#")]
           for n in ("one", "two")]
    a, b = state(os.path.join(tmp, "one.final")), state(os.path.join(tmp, "two.final"))
    dx = max(max(abs(a[k][0] - b[k][0]), abs(a[k][1] - b[k][1])) for k in a)
    ok = seq[0] == seq[1] and len(seq[0]) > 0 and dx < 1e-10
    print(f"{'ok  ' if ok else 'FAIL'} sudden load, a run ended by fix halt at a skipped check and continued: "
          f"{len(seq[0])} ruptures {'in the same sequence' if seq[0] == seq[1] else 'in ANOTHER sequence'}, "
          f"positions within {dx:.1e} d (bar 1e-10)")
    failed += not ok

# bad values stop with a message naming them
with tempfile.TemporaryDirectory() as tmp:
    for args, want in ((["-var", "skip", "maybe"], "skip must be auto, yes or no, got maybe"),
                       (["-var", "skip", "yes", "-var", "pairs", "track"], "skip yes needs pairs intact or tip")):
        run = subprocess.run([lmp, "-in", "in.panel", "-log", "none", "-var", "Ld", "11"] + args,
                             cwd=os.path.join(ex, "tension-panel"), capture_output=True, text=True)
        ok = run.returncode != 0 and want in run.stdout + run.stderr
        print(f"{'ok  ' if ok else 'FAIL'} {' '.join(args)}: stops with '{want}'")
        failed += not ok
# two fixes that skip would share the bond style's one reference: refused
TWO_FIXES = """units lj
dimension 2
boundary p p p
atom_style hybrid sphere bond
newton on off
atom_modify map array
lattice hex 1.1547005383792515
region box block 0 6 0 6 -0.5 0.5
create_box 1 box bond/types 1 extra/bond/per/atom 6
create_atoms 1 box
set type 1 diameter 1.0
set type 1 density/disc 1.2732
mass 1 1.0
pair_style zero 1.5
pair_coeff * *
bond_style brittle
bond_coeff 1 1.0e4 0.142857 h 1.0
create_bonds many all all 1 0.9 1.1
fix integrate all nve/sphere disc
fix b1 all brittle/break 1 kic 1.0 skip yes
fix b2 all brittle/break 2 kic 1.0 skip yes
run 10
"""
with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(tmp, "in.two"), "w") as f:
        f.write(TWO_FIXES)
    run = subprocess.run([lmp, "-in", "in.two", "-log", "none"], cwd=tmp, capture_output=True, text=True)
    want = "skip yes in one fix brittle/break only (fix b2 skips too)"
    ok = run.returncode != 0 and want in run.stdout + run.stderr
    print(f"{'ok  ' if ok else 'FAIL'} two fixes with skip yes: stops with '{want}'")
    failed += not ok
print("all passed" if not failed else f"{failed} FAILED")
sys.exit(1 if failed else 0)
