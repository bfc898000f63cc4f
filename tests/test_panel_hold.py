"""The tension panel's hold protocol (examples/tension-panel/in.panel -var
hold 1) against the exact quasi-static growth (brittle/quasistatic) of the
same deck: MT 4/22 at L/d 22, phi PI/12, pairs track, where the standard
dynamic run leaves the exact sequence after 8 ruptures of one front
(benchmarks/track_dynamics.py). Held at each rupture and checked at rest
(rule worst, a check every 1500 steps, drag 1/transit while held), the run
must break the exact solver's bonds in the exact order along each front,
on 1 and on 2 ranks (each against the exact solver on as many ranks: atom
IDs follow the decomposition), and find the first rupture's load within 0.3%.

    python3 tests/test_panel_hold.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import os
import sys
import tempfile

lmp, mpiexec, root = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
sys.path.insert(0, os.path.join(root, "benchmarks"))
import track_dynamics as td    # noqa: E402  (its deck runner, rupture-file reader and sequence comparison)


def run(tmp, name, ranks, solver, protocol="standard"):
    mpi = [mpiexec, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] if ranks > 1 else []
    line, recs, _ = td.run_deck(lmp, "mt", 22, "PI/12", solver, tmp, mpi=mpi, name=name, protocol=protocol)
    return recs, line


failed = 0
with tempfile.TemporaryDirectory() as tmp:
    for ranks in (1, 2):
        # (atom IDs follow the ranks' decomposition: the exact solver on as many)
        exact, qs = run(tmp, f"exact{ranks}", ranks, "quasistatic")
        fronts = td.fronts(exact, "mt", 22)
        recs, line = run(tmp, f"hold{ranks}", ranks, "dynamic", protocol="hold")
        held = td.fronts(recs, "mt", 22)
        for side, seq in fronts.items():
            n, want, got = td.common_prefix([r[:2] for r in seq], [r[:2] for r in held.get(side, [])], recs)
            ok = n == len(seq)
            failed += not ok
            print(f"{ranks} rank(s), {side} front: {n} of the exact solver's {len(seq)} ruptures in order"
                  + ("" if ok else f" (then exact {want}, run {got}) FAIL"))
        err = line["value_first"] / qs["value_first"] - 1.0
        ok = abs(err) < 3e-3
        failed += not ok
        print(f"{ranks} rank(s): first rupture Sigma sqrt(L)/K_IC {line['value_first']:.5f}, exact "
              f"{qs['value_first']:.5f} ({100 * err:+.3f}%, bar 0.3%)" + ("" if ok else " FAIL"))
print("FAIL" if failed else "panel hold protocol: the exact sequence on 1 and 2 ranks")
sys.exit(1 if failed else 0)
