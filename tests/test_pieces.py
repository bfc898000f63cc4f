#!/usr/bin/python3
"""compute brittle/pieces, the scene-level stop (issue 19):
- cuts whose pieces the geometry gives (tests/decks/in.pieces) on 1, 2 and
  4 ranks: no cut, a cut through (apart, 2 pieces), half a cut (joined), an
  island cut out (2 pieces, still joined), one disk cut free (2 pieces, one
  of two disks or more); the groups and the line form;
- a separating panel (examples/tension-panel, DENT 4/22, L/d 11) under
  "stop separation" halts through fix halt before its step limit, on 1 and
  2 ranks at the same step, and its final data file, read here with a
  union-find over the bonds that the bond state does not mark broken, has
  its top and bottom rows apart; before the halt every thermo line counts
  one piece.

    test_pieces.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import os
import re
import subprocess
import sys
import tempfile

lmp, mpiexec, src = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def launch(ranks, args, cwd):
    pre = [mpiexec, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] if ranks > 1 else []
    return subprocess.run(pre + [lmp, "-log", "none"] + args, cwd=cwd, capture_output=True, text=True)


def read_data(path):
    """atoms (x, y), bonds, and the broken flags of the BRITTLE_BONDS section (or of the
    first format's BRITTLE_STATE rows)"""
    sec, atoms, bonds, broken = None, {}, [], set()
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] in ("forces", "track", "tipline", "crossing", "pretips", "pretip", "dissipated", "released", "boundary") and sec == "BRITTLE_BONDS":
            continue    # the section's global lines (fix brittle/break's: brittle_break_data.h)
        if not re.match(r"^-?[0-9]", t[0]):
            sec = t[0]
            continue
        if sec == "Atoms":
            atoms[int(t[0])] = (float(t[2]), float(t[3]))
        elif sec == "Bonds":
            bonds.append((int(t[2]), int(t[3])))
        elif sec == "BRITTLE_BONDS" and len(t) == 6 and int(t[1]) > 0:
            # atom-ID slot partner-ID flags l0 a0
            a, partner, flags = int(t[0]), int(t[2]), int(t[3])
            if partner > 0 and flags & 1:
                broken.add((min(a, partner), max(a, partner)))
        elif sec == "BRITTLE_STATE":
            v = list(map(int, t))    # id, theta (2 ints), then 6 ints a slot: partner, flags, ...
            for s in range((len(v) - 3) // 6):
                partner, flags = v[3 + 6 * s], v[4 + 6 * s]
                if partner > 0 and flags & 1:
                    broken.add((min(v[0], partner), max(v[0], partner)))
    return atoms, bonds, broken


def top_bottom_joined(path):
    atoms, bonds, broken = read_data(path)
    parent = {i: i for i in atoms}

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for a, b in bonds:
        if (min(a, b), max(a, b)) not in broken:
            parent[find(a)] = find(b)
    ys = [p[1] for p in atoms.values()]
    top = {find(i) for i, p in atoms.items() if p[1] > max(ys) - 0.3}
    bot = {find(i) for i, p in atoms.items() if p[1] < min(ys) + 0.3}
    return bool(top & bot), len({find(i) for i in atoms}), len(broken)


# --- known cuts
deck = os.path.join(src, "tests", "decks", "in.pieces")
known = {"none": (0, 1, 1, 0), "through": (1, 2, 2, 1), "half": (0, 1, 1, 0),
         "island": (0, 2, 2, 0), "single": (0, 2, 1, 0)}
with tempfile.TemporaryDirectory() as tmp:
    for case, want in known.items():
        for ranks in (1, 2, 4):
            p = launch(ranks, ["-in", deck, "-var", "case", case], tmp)
            m = re.search(r"pieces \w+: separated (\d+) pieces (\d+) multi (\d+) line (\d+)", p.stdout)
            got = tuple(int(g) for g in m.groups()) if m else None
            check(got == want, f"cut {case} on {ranks} rank(s): (separated, pieces, of 2+, line) "
                  f"{got}, expected {want}")

# --- a separating panel stops at separation
panel_dir = os.path.join(src, "examples", "tension-panel")
steps = {}
with tempfile.TemporaryDirectory() as tmp:
    for ranks in (1, 2):
        data = os.path.join(tmp, f"panel{ranks}.data")
        p = launch(ranks, ["-in", "in.panel", "-var", "scene", "dent", "-var", "Ld", "11",
                           "-var", "stop", "separation", "-var", "data", "yes", "-var", "datafile", data],
                   panel_dir)
        m = re.search(r"top and bottom apart: (\d+), at step (\d+); (\d+) pieces", p.stdout)
        if p.returncode != 0 or not m:
            check(False, f"panel on {ranks} rank(s) ran (exit {p.returncode})\n{p.stdout[-1500:]}")
            continue
        apart, step, pieces = (int(g) for g in m.groups())
        steps[ranks] = step
        check(apart == 1 and pieces >= 2, f"panel on {ranks} rank(s): apart {apart}, {pieces} pieces at step {step}")
        check("Fix halt condition for fix-id stop met on step" in p.stdout,
              f"panel on {ranks} rank(s): fix halt stopped the run")
        joined, npieces, nbroken = top_bottom_joined(data)
        check(not joined, f"panel on {ranks} rank(s): the data file's top and bottom rows are apart "
              f"({npieces} pieces, {nbroken} broken bonds, found independently)")
        # thermo lines before the halt: one piece (columns: ... c_pieces[2] c_pieces[3] ...)
        lines = [l.split() for l in p.stdout.splitlines()
                 if re.match(r"^\s+\d+\s+[-0-9.e+]+\s", l) and len(l.split()) == 12]
        before = [int(float(l[6])) for l in lines if int(l[0]) < step]
        check(before and all(n == 1 for n in before),
              f"panel on {ranks} rank(s): one piece on every thermo line before the halt ({len(before)} lines)")
check(len(steps) == 2 and steps[1] == steps[2], f"the panel halts at the same step on 1 and 2 ranks: {steps}")

print("FAIL" if failures else "all passed", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
