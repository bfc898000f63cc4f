"""The tension panels at L/d 22 against the reference recorded from the code
before issue 17's speed-up (tests/data/panel22/README.md): the same rupture
sequence (step, bond, disk of the pair, the pair's other partner) and the
same K_tt and midpoints to the rupture file's 10 digits, and Sigma_max
within 1e-12 relative.

    python3 tests/test_panel_reference.py LAUNCHER SOURCE_DIR [CASE ...]

CASE_skip (e.g. mt_intact_skip): the same case with fix brittle/break skip
yes, against the same records.
"""
import os
import re
import subprocess
import sys
import tempfile

lmp, root = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
CASES = {
    "mt_intact": dict(scene="mt", aL="4/22", pairs="intact"),
    "mt_tip": dict(scene="mt", aL="4/22", pairs="tip"),
    "dent_tip": dict(scene="dent", aL="6/22", pairs="tip"),
}
names = sys.argv[3:] or list(CASES)
deck_dir = os.path.join(root, "examples", "tension-panel")
data = os.path.join(root, "tests", "data", "panel22")


def records(path):
    with open(path) as f:
        return [line.split() for line in f if not line.startswith("#")]


failed = 0
for name in names:
    skip = name.endswith("_skip")
    base = name[: -len("_skip")] if skip else name
    with tempfile.TemporaryDirectory() as tmp:
        ruptures = os.path.join(tmp, "ruptures")
        # timing check: the records were made before timing crossing existed
        cmd = [lmp, "-in", "in.panel", "-log", "none", "-var", "Ld", "22", "-var", "ruptures", ruptures,
               "-var", "timing", "check"]
        for k, v in CASES[base].items():
            cmd += ["-var", k, v]
        cmd += ["-var", "skip", "yes" if skip else "no"]
        run = subprocess.run(cmd, cwd=deck_dir, capture_output=True, text=True)
        if run.returncode != 0:
            print(f"FAIL {name}: the deck stopped\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
            failed += 1
            continue
        m = re.findall(r"^panel: Sigma_max sqrt\(L\)/K_IC to all digits (\S+)$", run.stdout, re.M)
        got_rec = records(ruptures)
    want = float(open(os.path.join(data, f"{base}.sigma_max")).read())
    got = float(m[-1])
    rel = abs(got / want - 1.0)
    ok_sigma = rel <= 1e-12
    want_rec = records(os.path.join(data, f"{base}.ruptures"))
    ok_seq = len(got_rec) == len(want_rec)
    worst = 0.0
    for g, w in zip(got_rec, want_rec):
        # step, id1, id2, disk, other exactly; xmid, ymid, K, K/K_IC to the 10 printed digits
        if [g[i] for i in (0, 1, 2, 7, 8)] != [w[i] for i in (0, 1, 2, 7, 8)]:
            ok_seq = False
            print(f"  {name}: rupture {' '.join(g)} where the reference has {' '.join(w)}")
            break
        for i in (3, 4, 5, 6):
            worst = max(worst, abs(float(g[i]) - float(w[i])) / max(abs(float(w[i])), 1e-300))
    ok_seq = ok_seq and worst <= 1e-9
    status = "ok" if ok_sigma and ok_seq else "FAIL"
    print(f"{status} {name}: {len(got_rec)} ruptures (reference {len(want_rec)}), values within "
          f"{worst:.1e}; Sigma_max {got!r} against {want!r}: {rel:.1e} relative")
    failed += status != "ok"
sys.exit(1 if failed else 0)
