#!/usr/bin/python3
"""fix brittle/break's pairs tip against the paper's pairs intact on the
tension panel at lattice angles (issue 14), with the exact quasi-static
solver, MT 4/22, L/d 22:
- phi 0: both rules give the same peak (tip pairs never become critical first);
- phi pi/6: intact arrests (peak at least 20% above the first rupture: the
  tip's second bond is flagged by no pair), tip does not (peak = first rupture);
- a general angle (pi/12): the deck builds, and the run ends with a peak.

    test_orientation.py LAUNCHER SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

lmp, src = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
deck = os.path.join(src, "examples", "tension-panel", "in.panel")
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def panel(phi, pairs, d):
    res = os.path.join(d, f"r-{phi.replace('/', '_')}-{pairs}.json")
    cmd = [lmp, "-in", deck, "-log", "none", "-screen", "none", "-var", "solver", "quasistatic",
           "-var", "scene", "mt", "-var", "Ld", "22", "-var", "phi", phi, "-var", "pairs", pairs,
           "-var", "drop", "0.9", "-var", "result", res]
    p = subprocess.run(cmd, cwd=os.path.dirname(deck), capture_output=True, text=True)
    if p.returncode != 0:
        check(False, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}")
        return None
    with open(res) as f:
        return json.loads(f.read().strip().splitlines()[-1])


with tempfile.TemporaryDirectory() as d:
    r = {(phi, pairs): panel(phi, pairs, d) for phi in ("0", "PI/12", "PI/6") for pairs in ("intact", "tip")}
if all(r.values()):
    a, b = r[("0", "intact")], r[("0", "tip")]
    check(a["value"] == b["value"], f"phi 0: peak {a['value']} (intact) = {b['value']} (tip)")
    a, b = r[("PI/6", "intact")], r[("PI/6", "tip")]
    check(a["value"] > 1.2 * a["value_first"],
          f"phi pi/6, intact: peak {a['value']} > 1.2 x first rupture {a['value_first']} (the arrest)")
    check(abs(b["value"] / b["value_first"] - 1.0) < 1e-9,
          f"phi pi/6, tip: peak {b['value']} = first rupture {b['value_first']} (no arrest)")
    for pairs in ("intact", "tip"):
        g = r[("PI/12", pairs)]
        check(g["particles"] > 0.95 * r[("0", pairs)]["particles"] and g["value"] > 0,
              f"phi pi/12, {pairs}: {g['particles']} disks, peak {g['value']}")
print(f"{'FAILED: ' + str(len(failures)) if failures else 'all passed'}")
sys.exit(1 if failures else 0)
