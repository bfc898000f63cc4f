#!/usr/bin/python3
"""A restart is a continuation (issue 18): the cracking L/d 11 panel of
tests/decks/in.checkpoint run to step 1000 in one go, against the same run
split by a restart file written at a step on which a bond broke (and at one
on which none did), damped and undamped, on 1 and 2 ranks and written on 2
ranks read on 1. The continued run must end with the unsplit run's
positions to 1e-12 d and write the same rupture records after the split,
digit for digit. Not bit for bit: the continued run holds its atoms in
another order, so each disk's bond forces are summed in another order
(the first step after the split is exact in positions, its velocities
differ by 1 ulp); the velocities' difference is printed.

    test_continuation.py LAUNCHER MPIEXEC SOURCE_DIR [data]

With "track" the deck's fix brittle/break uses pairs track (crack tips by
the interaction integral, brittle_tip_track.h): its reference positions
and tip lines must come back from the restart file, damped only. A tip's
K reads displacements of 1e-3 d, so the continued run's 1e-14 d in
positions move it by about 1e-11: the records must have the same steps
and atoms, and K within one unit of the last of their 10 printed digits.

With "data_track" (or "data_crossing") pairs track (timing crossing) is
split by a data file, which must carry the reference positions and tip
lines (the last check's step and ratios) as restart files do.

With "second_run" the split is a second run command in the same input
(pairs intact, track and timing crossing; undamped, at a step without a
rupture); with skip yes, a first run ended by fix halt at the check before
the first rupture's, a step without output (tests/test_check_skip.py has
the case where that step's check was left out and the next one breaks).

With "crossing_skip" (or "data_crossing_skip") the same with fix
brittle/break skip yes: the checks it leaves out must not change the
continuation either.

With "crossing" it uses timing crossing, checked every 4 steps (and
splits at the step before a rupture too, between two checks): each disk's
bond ratios at the
last check and that check's step must come back from the restart file.

With "data" the run is split by write_data / read_data instead (the data
file carries the lattice state, velocities, spins and the last step's
forces; the deck sets the step again with reset_timestep). read_data
holds the atoms and their bond lists in the file's order, so the bond
forces are summed in yet another order: the rupture sequence (step, atoms)
must be the unsplit run's, and its values are compared digit for digit
only for a file written and read on 1 rank. For a file written on 2 ranks
the positions must agree to 1e-12 d or to twice what the change from 1 to
2 ranks does to the unsplit run, whichever is larger (timing crossing's
interpolation magnifies round-off: 2.7e-12 d between the unsplit runs).
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

lmp, mpiexec, src = sys.argv[1], sys.argv[2], sys.argv[3]
mode = sys.argv[4] if len(sys.argv) > 4 else ""

skip = mode.endswith("_skip")
mode = mode[: -len("_skip")] if skip else mode
via_data = mode in ("data", "data_track", "data_crossing")
track = mode in ("track", "data_track")
crossing = mode in ("crossing", "data_crossing")
deck = os.path.join(src, "tests", "decks", "in.checkpoint")
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(d, ranks, *pairs):
    cmd = [lmp, "-in", deck, "-log", "none", "-screen", "none"]
    if ranks > 1:
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    # timing crossing checks every 4 steps, so that a split between checks needs the last check's ratios
    for k, v in (pairs + ((("pairs", "track"),) if track else ()) + ((("timing", "crossing"), ("check", 4)) if crossing else ())
                 + ((("skip", "yes"),) if skip else ())):
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")


def records(path, after=-1):
    with open(path) as f:
        return [l for l in f if l.strip() and not l.startswith("#") and int(l.split()[0]) > after]


def sequence(lines):
    """step, bond and disks of each rupture record"""
    return [(l.split()[:3], l.split()[-2:]) for l in lines]


def state(path):
    return np.loadtxt(path, skiprows=9)


# the final energy account against the unsplit run's, relative to the boundaries' work:
# positions agree to 1e-12 d, an account that lost its sums before the split is off by O(1)
ENERGY_BAR = 1e-9


def energy(final):
    """the deck's final account: scalar, dissipated, released, boundary work"""
    with open(final + ".energy") as f:
        return np.array([float(v) for v in f.read().split()])


def units(a, b):
    """two records' K apart, in units of the last of its 10 printed digits"""
    x, y = float(a.split()[5]), float(b.split()[5])
    return abs(x - y) / 10 ** (math.floor(math.log10(abs(y))) - 9)


def second_run():
    """A run split by a second run command in the same input, undamped, at a step without a
    rupture: under each rule the end positions within 1e-12 d of the single run's and the
    same rupture records. pairs track's crack tracker must be built anew at the second
    run's setup, which sorts the atoms (and sets neighbor->ncalls back to 0). A second run
    recomputes the forces at its setup, as LAMMPS does: with damping (full-step velocities)
    or after a rupture at the split (the bond no longer acts in the next half kick) it is
    not the single run; restart and data files are (fix brittle/continue)."""
    with tempfile.TemporaryDirectory() as d:
        for opts in ((("pairs", "intact"),), (("pairs", "track"),), (("timing", "crossing"), ("check", 4)),
                     (("timing", "crossing"), ("check", 4), ("skip", "yes"))):
            opts = (("damp", 0.0),) + opts
            name = "_".join(str(v) for _, v in opts).replace(".", "")
            run(d, 1, ("out", f"one{name}"), ("every", 1000), ("final", f"one{name}_final"), *opts)
            steps = [int(l.split()[0]) for l in records(os.path.join(d, f"one{name}.ruptures"))]
            split = next((s for s in range(steps[len(steps) // 2], 1000) if s not in steps), 500) if steps else 500
            if "yes" in name:    # skip: the first run ended by fix halt at the check before the first rupture's
                split = steps[0] - 4
                run(d, 1, ("out", f"two{name}"), ("every", 1000), ("halt", split),
                    ("final", f"two{name}_final"), *opts)
            else:
                run(d, 1, ("out", f"two{name}"), ("every", 1000), ("split", split),
                    ("final", f"two{name}_final"), *opts)
            dx = np.abs(state(os.path.join(d, f"one{name}_final"))[:, 1:3] -
                        state(os.path.join(d, f"two{name}_final"))[:, 1:3]).max()
            check(dx < 1e-12 and len(steps) > 3, f"{name}: two runs split at step {split} end within {dx:.1e} d of one run "
                                                  f"({len(steps)} ruptures)")
            a, b = records(os.path.join(d, f"one{name}.ruptures")), records(os.path.join(d, f"two{name}.ruptures"))
            if "track" in name and a != b:
                # the second run's setup sorts the atoms: forces summed in another order move
                # positions by 1e-14 d, a tip's K (from u = x - X) by 1e-11: its 10th digit
                worst = max((units(p, q) for p, q in zip(a, b)), default=0.0)
                check(sequence(a) == sequence(b) and worst < 1.01,
                      f"{name}: ... the same ruptures (steps, atoms), K apart by at most {worst:.2f} of its last printed digit")
            else:
                check(a == b, f"{name}: ... with the same rupture records")
    print(f"{'FAILED: ' + str(len(failures)) if failures else 'all passed'}")
    sys.exit(1 if failures else 0)


if mode == "second_run":
    second_run()

with tempfile.TemporaryDirectory() as d:
    for damp in ((0.05,) if track else (0.05, 0.0)):
        unsplit = {}
        for ranks in (1, 2):
            tag = f"d{round(damp * 100)}n{ranks}"    # no dots: the deck tests the name in an if
            # where bonds break: the unsplit run's records
            run(d, ranks, ("damp", damp), ("out", f"u{tag}"), ("every", 1000), ("final", f"u{tag}_final"))
            steps = [int(l.split()[0]) for l in records(os.path.join(d, f"u{tag}.ruptures"))]
            if len(steps) < 4:
                check(False, f"{tag}: the unsplit run breaks {len(steps)} bonds (want a cascade)")
                continue
            with_rupture = steps[len(steps) // 2]
            without = next(s for s in range(with_rupture + 1, 1000) if s not in steps)
            ref = state(os.path.join(d, f"u{tag}_final"))
            unsplit[ranks] = ref
            # what a change of decomposition alone does to this run (forces summed in
            # another order): a data file written on 2 ranks reorders the atoms as much
            control = np.abs(unsplit[2][:, 1:3] - unsplit[1][:, 1:3]).max() if ranks == 2 else 0.0
            e_unsplit = {r: energy(os.path.join(d, f"ud{round(damp * 100)}n{r}_final")) for r in unsplit}
            e_control = np.abs(e_unsplit[2] - e_unsplit[1]).max() / abs(e_unsplit[1][3]) if ranks == 2 else 0.0
            splits = [with_rupture, without]
            if crossing:    # the first check after the split breaks a bond: its crossing needs the last ratios
                splits.append(with_rupture - 1)
            for split in splits:
                # written on `ranks`, read on the same and (from 2) on 1
                if via_data:
                    run(d, ranks, ("damp", damp), ("out", f"w{tag}s{split}"), ("data", split))
                    resume = (("phase", "resume_data"), ("from", f"w{tag}s{split}.data"), ("data", split))
                else:
                    run(d, ranks, ("damp", damp), ("out", f"w{tag}s{split}"), ("every", split))
                    resume = (("phase", "resume"), ("from", f"w{tag}s{split}.{split}"))
                for readers in sorted({ranks, 1}):
                    out = f"c{tag}s{split}r{readers}"
                    run(d, readers, ("damp", damp), *resume, ("out", out), ("final", f"{out}_final"))
                    got = state(os.path.join(d, f"{out}_final"))
                    dx = np.abs(got[:, 1:3] - ref[:, 1:3]).max()
                    dv = np.abs(got[:, 3:] - ref[:, 3:]).max()
                    kind = ("a step with a rupture" if split == with_rupture else
                            "the step before a rupture" if split == with_rupture - 1 else "a step without")
                    bar = max(1e-12, 2.0 * control) if via_data and (ranks, readers) != (1, 1) else 1e-12
                    check(dx < bar,
                          f"damp {damp}, written on {ranks} read on {readers}, split at {split} ({kind}): "
                          f"final positions off by {dx:.1e} (bar {bar:.1e}"
                          + (f": twice the unsplit runs' 1 against 2 ranks, {control:.1e}" if bar > 1e-12 else "")
                          + f"), velocities by {dv:.1e}")
                    got_records = records(os.path.join(d, f"{out}.ruptures"))
                    want_records = records(os.path.join(d, f"u{tag}.ruptures"), split)
                    same = got_records == want_records
                    if via_data and (ranks, readers) != (1, 1):
                        print(f"         (rupture records digit for digit: {same})")
                        check(sequence(got_records) == sequence(want_records) and len(want_records) > 0,
                              f"   ... the {len(want_records)} ruptures after step {split} are the unsplit run's (steps, atoms)")
                    elif track and not same:
                        # a tip's K reads u = x - X (x about 10 d, u about 1e-3 d), so the
                        # continued run's 1e-14 d in positions (forces summed in another
                        # order, on 1 rank too) are 1e-11 of K (measured: 3e-12 on 1
                        # rank, 1.0084976434796 against 1.0084976435117), so the 10
                        # printed digits may round apart: in units of the last of them
                        worst = max((units(a, b) for a, b in zip(got_records, want_records)), default=0.0)
                        check(sequence(got_records) == sequence(want_records) and len(want_records) > 0
                              and worst < 1.01,
                              f"   ... the {len(want_records)} ruptures after step {split} are the unsplit run's "
                              f"(steps, atoms), K apart by at most {worst:.2f} of its last printed digit")
                    else:
                        check(same, f"   ... the rupture records after step {split} are the unsplit run's")
                    # the energy account goes on: the dampers', ruptures' and boundaries' sums
                    # before the split come back with the file (the scalar holds them too)
                    e_got, e_want = energy(os.path.join(d, f"{out}_final")), energy(os.path.join(d, f"u{tag}_final"))
                    gap = np.abs(e_got - e_want).max() / abs(e_want[3])
                    # a data file written on 2 ranks: as for positions, what 1 against 2 ranks does
                    e_bar = max(ENERGY_BAR, 2.0 * e_control) if via_data and (ranks, readers) != (1, 1) else ENERGY_BAR
                    check(gap < e_bar and e_want[3] > 0 and (damp == 0.0 or e_want[1] > 0) and e_want[2] > 0,
                          f"   ... its energy account (scalar, dissipated, released, work) ends within {gap:.1e} "
                          f"of the unsplit run's, relative to the work {e_want[3]:.4g} (bar {e_bar:.1e}"
                          + (f": twice the unsplit runs' 1 against 2 ranks, {e_control:.1e}" if e_bar > ENERGY_BAR else "")
                          + ")")
print(f"{'FAILED: ' + str(len(failures)) if failures else 'all passed'}")
sys.exit(1 if failures else 0)
