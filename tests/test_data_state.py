#!/usr/bin/python3
"""Data files at any size (issue 18): the lattice state round-trips through
write_data / read_data exactly.

tests/decks/in.data_state builds 102,000 disks (6-digit atom IDs) of an
irregular lattice with a plain crack, a crack of face contacts, turned
disks and broken bonds dropped from the topology, writes a data file and
dumps every integer of the per-atom state array (the doubles are stored as
pairs of integers, so equal integers are equal bits). The data file is read
back on 1 and 2 ranks, written on 1 and on 2 ranks, and the state read must
equal the state written, integer for integer. The scene must hold what it
claims (6-digit IDs, broken, face and dropped slots, turned disks, full
mantissas), and no line of the data file may reach the 255 characters that
read_data reads. The data files of the first format (rows BRITTLE_STATE)
still read: the regular fixture's state equals the state it was written
from; the irregular fixture's rows are cut, which must stop with an error.

    test_data_state.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import time

lmp, mpiexec, src = sys.argv[1], sys.argv[2], sys.argv[3]
deck = os.path.join(src, "tests", "decks", "in.data_state")
failures = []

BROKEN, DROPPED, FACE = 1, 4, 8
MAX_LINE = 255    # read_data keeps the first 255 characters of a line


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(d, ranks, deck_file, *pairs, expect_ok=True):
    cmd = [lmp, "-in", deck_file, "-log", "none"] + (["-screen", "none"] if expect_ok else [])
    if ranks > 1:
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    for k, v in pairs:
        cmd += ["-var", k, str(v)]
    t = time.time()
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    if expect_ok and p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
    return p, time.time() - t


def rows(path):
    """the dump's atom rows (its header holds the step, which read_data does not keep)"""
    with open(path) as f:
        lines = f.read().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    return lines[start:]


def describe(state_rows):
    """what the state holds: counts over every atom's slots"""
    ids, broken, face, dropped, turned, mantissas, wide_partners = 0, 0, 0, 0, 0, set(), 0
    for line in state_rows:
        v = [int(x) for x in line.split()]
        ids = max(ids, v[0])
        turned += (v[1], v[2]) != (0, 0)
        for s in range(6):
            partner, flags, l0lo = v[3 + 6 * s], v[4 + 6 * s], v[5 + 6 * s]
            if partner == 0:
                continue
            wide_partners += partner >= 100000
            broken += bool(flags & BROKEN)
            face += bool(flags & FACE)
            dropped += bool(flags & DROPPED)
            mantissas.add(l0lo)
    return dict(max_id=ids, broken=broken, face=face, dropped=dropped, turned=turned,
                l0_low_words=len(mantissas), partners_6_digits=wide_partners)


def body(path):
    """the dump's bytes after its header"""
    with open(path, "rb") as f:
        data = f.read()
    return data[data.index(b"ITEM: ATOMS"):]


def compare(written, read, what):
    same = body(written) == body(read)
    detail = ""
    if not same:
        a, b = rows(written), rows(read)
        diff = sum(x != y for x, y in zip(a, b)) + abs(len(a) - len(b))
        first = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        detail = f": {diff} of {len(a)} atoms differ, first at row {first}"
    check(same, f"{what}: the state read equals the state written, every integer{detail}")


with tempfile.TemporaryDirectory() as d:
    for writers in (1, 2):
        out = f"w{writers}"
        _, t = run(d, writers, deck, ("out", out))
        print(f"written on {writers} rank(s) in {t:.1f} s", flush=True)
        data = os.path.join(d, out + ".data")
        with open(data) as f:
            longest = max(len(l.rstrip("\n")) for l in f)
        check(longest < MAX_LINE, f"written on {writers}: longest data-file line {longest} characters")
        if writers == 1:    # the scene (2 ranks build the same one, to round-off)
            have = describe(rows(os.path.join(d, out + ".before")))
            print(f"  state written: {have}")
            check(have["max_id"] >= 100000 and have["partners_6_digits"] > 0, "6-digit atom IDs")
            check(have["broken"] > 0 and have["face"] > 0 and have["dropped"] > 0,
                  "broken, face-contact and dropped slots")
            check(have["turned"] > 0.9 * have["max_id"], "turned disks")
            check(have["l0_low_words"] > 1000, "reference lengths with full mantissas")
        for readers in ((1, 2) if writers == 1 else (1,)):
            _, t = run(d, readers, deck, ("phase", "read"), ("out", out))
            os.replace(os.path.join(d, out + ".after"), os.path.join(d, f"{out}r{readers}.after"))
            compare(os.path.join(d, out + ".before"), os.path.join(d, f"{out}r{readers}.after"),
                    f"written on {writers} rank(s), read on {readers} (read in {t:.1f} s)")

    # the first format
    old = os.path.join(src, "tests", "decks", "in.old_rows")
    fixtures = os.path.join(src, "tests", "data")
    run(d, 1, old, ("data", fixtures), ("out", "old.read"))
    compare(os.path.join(fixtures, "old-rows.state"), os.path.join(d, "old.read"),
            "first format (BRITTLE_STATE rows), regular lattice")
    p, _ = run(d, 1, old, ("data", fixtures), ("file", "old-rows-long.data"), expect_ok=False)
    said = p.stdout + p.stderr
    refused = p.returncode != 0 and (
        "ERROR: Incorrect format in BRITTLE_STATE section" in said or
        "hold different states" in said)
    check(refused, "first format, rows longer than 255 characters: refused with an error")

print("FAIL" if failures else "all checks passed")
sys.exit(1 if failures else 0)
