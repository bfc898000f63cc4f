#!/usr/bin/python3
"""fix brittle/break's pairs track (issue 14) with the exact quasi-static
solver, against exact answers:
- the boundary-layer disk (examples/boundary-layer/in.kfield, R 30): its ring
  held at the exact LEFM field of K_I = 1 (and K_II = 0.5); the tip's K_eq
  over the field's MTS value is 1 to the lattice's discretisation at every
  lattice angle (measured 0.998-1.006 for mode I, 0.978-1.001 mixed);
- the MT panel 4/22 at L/d 44 at phi 0, pi/12, pi/6: no arrest (the peak is
  the first rupture), and the peaks within 3% of phi 0's (the bar issue 14 sets at L/d 88), where the paper's
  rule (pairs intact) arrests at pi/6.

    test_tip_track.py LAUNCHER SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

lmp, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(deck, variables, d, name):
    res = os.path.join(d, name + ".json")
    cmd = [lmp, "-in", deck, "-log", "none", "-screen", "none", "-var", "solver", "quasistatic",
           "-var", "pairs", "track", "-var", "result", res]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=os.path.dirname(deck), capture_output=True, text=True)
    if p.returncode != 0 or not os.path.exists(res):
        check(False, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}")
        return None
    with open(res) as f:
        return json.loads(f.read().strip().splitlines()[-1])


kfield = os.path.join(src, "examples", "boundary-layer", "in.kfield")
panel = os.path.join(src, "examples", "tension-panel", "in.panel")
with tempfile.TemporaryDirectory() as d:
    for phi in ("0", "PI/12", "PI/6", "0.3"):
        for kII, tol in ((0.0, 0.01), (0.5, 0.03)):
            r = run(kfield, {"R": 30, "phi": phi, "kII": kII}, d, f"k-{phi.replace('/', '_')}-{kII}")
            if r:
                check(abs(r["alpha"] - 1.0) < tol,
                      f"kfield phi {phi}, K_II {kII}: K_eq / K_MTS = {r['alpha']:.4f} (within {tol})")
    peaks = {}
    for phi in ("0", "PI/12", "PI/6"):
        r = run(panel, {"scene": "mt", "Ld": 44, "phi": phi, "drop": 0.9}, d, f"p-{phi.replace('/', '_')}")
        if r:
            peaks[phi] = r["value"]
            check(abs(r["value"] / r["value_first"] - 1.0) < 1e-9,
                  f"MT L/d 44 phi {phi}: peak {r['value']:.4f} = first rupture {r['value_first']:.4f}")
    if "0" in peaks:
        for phi, v in peaks.items():
            check(abs(v / peaks["0"] - 1.0) < 0.03, f"MT L/d 44 phi {phi}: peak {v:.4f} within 3% of phi 0's {peaks['0']:.4f}")
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
