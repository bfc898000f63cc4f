"""brittle/result writes valid JSON whatever the deck passes (issue 13,
item 6): only JSON's own number grammar becomes a number, everything else
is a string holding exactly the text given, and keys are escaped."""
import json
import os
import subprocess
import sys
import tempfile

lmp = sys.argv[1]
cases = [  # (text in the deck, expected JSON value)
    ("0x10", "0x10"), ("1.", "1."), (".5", ".5"), ("+1", "+1"), ("007", "007"),
    ("inf", "inf"), ("nan", "nan"), ("1e400", "1e400"), ("-", "-"), ("1e", "1e"),
    ("0", 0), ("-0.25", -0.25), ("12", 12), ("1.5e-3", 1.5e-3), ("2E+05", 2e5),
    ("-7.00", -7.0), ("hello", "hello"),
]
keys = ['a"b', "a\\b", "tab\there"]
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "r.jsonl")
    pairs = " ".join(f"k{n} {text}" for n, (text, _) in enumerate(cases))
    # LAMMPS's quotes: a key with a double quote goes inside single quotes
    deck = (f"brittle/result {out} {pairs}\n"
            f"brittle/result {out} 'a\"b' 1 a\\b 2 \"tab\there\" x\n")
    deck_file = os.path.join(tmp, "in.json")
    with open(deck_file, "w") as f:
        f.write(deck)
    run = subprocess.run([lmp, "-log", "none", "-in", deck_file], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    # the command itself owns "ranks" and "wall_s"
    with open(deck_file, "w") as f:
        f.write(f"brittle/result {out} ranks 3\n")
    bad = subprocess.run([lmp, "-log", "none", "-in", deck_file], capture_output=True, text=True)
    with open(out) as f:
        lines = f.read().splitlines()

failed = 0
first = json.loads(lines[0])  # raises on invalid JSON
for n, (text, want) in enumerate(cases):
    got = first[f"k{n}"]
    ok = got == want and type(got) is type(want)
    print(f"{'ok  ' if ok else 'FAIL'} value {text!r:10} -> {got!r}")
    failed += not ok
second = json.loads(lines[1])
for k, v in zip(keys, [1, 2, "x"]):
    ok = second.get(k) == v
    print(f"{'ok  ' if ok else 'FAIL'} key {k!r} -> {second.get(k)!r}")
    failed += not ok
ok = "key ranks is added by the command itself" in bad.stdout + bad.stderr and len(lines) == 2
print(f"{'ok  ' if ok else 'FAIL'} a 'ranks' key is refused")
failed += not ok
print(f"{len(cases) + len(keys) + 1 - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
