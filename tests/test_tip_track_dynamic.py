#!/usr/bin/python3
"""pairs track in a run (fix brittle/break, brittle_tip_track.h) against
the exact quasi-static solver: the MT panel 4/22 at L/d 22, loaded over 40
wave transits, at a general lattice angle (0.3 rad; benchmarks/track_dynamics.py
measures phi = 0 and L/d 44).
- The load at the first rupture is the exact solver's within 0.1%.
- Every rupture of the exact solver's growth comes in the same order along
  its front (the two tips of a middle crack grow at once in a run, one
  after the other in the exact solver: only each front's order compares),
  until the front comes within 2 d of its free side
  (benchmarks/track_dynamics.py).
- On 2 ranks the run breaks the same bonds at the same steps as on 1.

    test_tip_track_dynamic.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import os
import sys
import tempfile

lmp, mpiexec, src = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
sys.path.insert(0, os.path.join(src, "benchmarks"))
import track_dynamics as td  # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


with tempfile.TemporaryDirectory() as tmp:
    Ld, phi = 22, "0.3"    # a general angle: the crack line passes through no disk centre
    qs, qs_recs, _ = td.run_deck(lmp, "mt", Ld, phi, "quasistatic", tmp)
    dyn, dyn_recs, _ = td.run_deck(lmp, "mt", Ld, phi, "dynamic", tmp)
    err = dyn["value_first"] / qs["value_first"] - 1.0
    check(abs(err) < 1e-3, f"MT L/d {Ld} phi {phi}: first rupture {dyn['value_first']:.5f} against the "
                           f"exact {qs['value_first']:.5f} ({100 * err:+.3f}%)")
    fq, fd = td.fronts(qs_recs, "mt", Ld), td.fronts(dyn_recs, "mt", Ld)
    check(len(fq) == 2, f"   ... the exact crack has {len(fq)} fronts (2)")
    for side, seq in sorted(fq.items()):
        n, want, got = td.common_prefix([r[:2] for r in seq], [r[:2] for r in fd.get(side, [])], dyn_recs)
        check(n == len(seq) and n >= 8, f"   ... {side} front: {n} of the exact solver's {len(seq)} ruptures in "
                                        f"its order" + ("" if n == len(seq) else f" (then {want}, the run {got})"))

    # the same run on 2 ranks: the tips read their ghosts as they read owned disks
    mpi = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", "2"]
    _, two, _ = td.run_deck(lmp, "mt", Ld, phi, "dynamic", tmp, mpi=mpi, name="np2")
    # create_atoms numbers the disks by rank: the bonds by their midpoints (to 1e-6 d)
    where = lambda recs: [(r[0], round(r[3], 6), round(r[4], 6)) for r in recs]
    one = where(dyn_recs)
    check(len(one) > 10 and one == where(two),
          f"MT L/d {Ld} phi {phi}: {len(one)} ruptures on 1 rank; on 2, the same bonds at the same steps")
print("FAILED: " + str(len(failures)) if failures else "all passed")
sys.exit(1 if failures else 0)
