"""Checkpoints of a cracking panel on 2 ranks (issue 13, items 1 and 2).

The panel of tests/decks/in.checkpoint, with every package fix and compute
defined, breaks through between steps 400 and 500. The run on 2 ranks
writes restart files every 50 steps (restart N file.*). Then:
  - each checkpoint is a complete restart file (it had been left at 0 bytes:
    the fixes wrote to a null file on rank 1 and crashed);
  - continued from the checkpoint at step 450, inside the cascade, on 1 and on
    2 ranks, with the rupture file of the whole 2-rank run, the rupture file
    ends as the unsplit run's: records up to 450 kept, later ones dropped and
    written again, no gap and no repeat;
  - a run killed (SIGKILL) at step 470 loses nothing before its last
    checkpoint: continued from step 450, its rupture file is the unsplit one.
Usage: test_checkpoint.py LMP MPIEXEC
"""
import os
import shutil
import subprocess
import sys
import tempfile

lmp, mpiexec = os.path.abspath(sys.argv[1]), sys.argv[2]
deck = os.path.join(os.path.dirname(os.path.abspath(__file__)), "decks", "in.checkpoint")
mpi2 = [mpiexec, "-np", "2", "--allow-run-as-root", "--oversubscribe"]
failed = checks = 0


def check(ok, what):
    global failed, checks
    print(f"{'ok  ' if ok else 'FAIL'} {what}")
    failed += not ok
    checks += 1


def run(ranks, *vars_, expect_ok=True):
    cmd = (mpi2 if ranks == 2 else []) + [lmp, "-log", "none", "-in", deck]
    for name, value in vars_:
        cmd += ["-var", name, str(value)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if expect_ok and p.returncode != 0:
        print(p.stdout[-3000:], p.stderr[-3000:])
    return p


def records(path):
    """(step, id1, id2) of each rupture record"""
    with open(path) as f:
        return [tuple(int(v) for v in line.split()[:3]) for line in f if not line.startswith("#")]


with tempfile.TemporaryDirectory() as tmp:
    os.chdir(tmp)
    run(1, ("out", "ref"))
    ref = records("ref.ruptures")
    steps = sorted({r[0] for r in ref})
    print(f"unsplit run on 1 rank: {len(ref)} ruptures at steps {steps[0]}..{steps[-1]}")
    check(len(ref) > 10 and steps[0] < 450 < steps[-1], "ruptures before and after step 450")

    p = run(2, ("out", "ck"))
    check(p.returncode == 0, "2 ranks with restart every 50 steps: no crash")
    check(records("ck.ruptures") == ref, "2 ranks: the same rupture sequence as 1 rank")
    sizes = {s: os.path.getsize(f"ck.{s}") for s in range(50, 1001, 50) if os.path.exists(f"ck.{s}")}
    check(len(sizes) == 20 and min(sizes.values()) > 1000,
          f"20 checkpoints written, smallest {min(sizes.values()) if sizes else 0} bytes")
    for ranks in (1, 2):
        shutil.copy("ck.ruptures", f"cont{ranks}.ruptures")    # holds the records to step 1000
        p = run(ranks, ("phase", "resume"), ("from", "ck.450"), ("out", f"cont{ranks}"))
        kept = [l for l in p.stdout.splitlines() if "continued at step" in l]
        print("   ", kept[0] if kept else "(no continuation message)")
        check(p.returncode == 0 and records(f"cont{ranks}.ruptures") == ref,
              f"written on 2 ranks, continued from step 450 on {ranks}: rupture file = unsplit run's")

    # restart N a b on 2 ranks: the two files in turn, the last at step 1000 in ck2.b
    p = run(2, ("out", "ck2"), ("toggle", "yes"))
    sizes = [os.path.getsize(f) for f in ("ck2.a", "ck2.b") if os.path.exists(f)]
    check(p.returncode == 0 and len(sizes) == 2 and min(sizes) > 1000,
          f"restart 50 a b on 2 ranks: both files written, {sizes} bytes")
    shutil.copy("ck.ruptures", "tog.ruptures")
    p = run(1, ("phase", "resume"), ("from", "ck2.b"), ("out", "tog"), ("steps", 1050))
    check(p.returncode == 0 and records("tog.ruptures") == ref,
          "continued from the toggled file (step 1000): the records stay the unsplit run's")

    p = run(2, ("out", "killed"), ("kill", 470), expect_ok=False)
    before = [r for r in records("killed.ruptures")]
    check(p.returncode != 0 and before == [r for r in ref if r[0] <= 470],
          f"killed at step 470 (exit {p.returncode}): its {len(before)} records are the unsplit "
          "run's up to 470")
    p = run(2, ("phase", "resume"), ("from", "killed.450"), ("out", "killed"))
    check(p.returncode == 0 and records("killed.ruptures") == ref,
          "continued from its checkpoint at 450: nothing lost, nothing repeated")
    os.chdir("/")
print(f"{checks - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
