"""The kink-function table of src/BRITTLE-DEM/brittle_kink_functions.cpp is the
finite-element result of benchmarks/kink_functions.py (its results.json, l -> 0):
every node's six values within 1e-6 (theta 0: the exact identity, which the
finite elements give within 4.2e-5).

    python3 tests/test_kink_table.py SOURCE_DIR
"""
import json
import os
import re
import sys

root = sys.argv[1]
src = open(os.path.join(root, "src", "BRITTLE-DEM", "brittle_kink_functions.cpp")).read()
table = src[src.index("TABLE[] = {"):src.index("};", src.index("TABLE[] = {"))]
nodes = [(float(m.group(1)), [float(x) for x in m.group(2).split(",")])
         for m in re.finditer(r"\{([-0-9.]+), \{([-0-9., ]+)\}\}", table)]
fe = {round(e["theta_deg"], 4): e for e in json.load(open(os.path.join(
    root, "benchmarks", "results", "kink_functions", "results.json")))["extrapolated"]}
failed = 0
for theta, v in nodes:
    e = fe.get(round(theta, 4))
    if e is None:
        print(f"theta {theta}: not in results.json FAIL")
        failed += 1
        continue
    want = [e["F"][0][0], e["F"][0][1], e["F"][1][0], e["F"][1][1], e["G"][0], e["G"][1]]
    err = max(abs(a - b) for a, b in zip(v, want))
    ok = err < (5e-5 if theta == 0 else 1e-6)
    failed += not ok
    print(f"theta {theta:7.4f}: table against finite elements within {err:.1e}" + ("" if ok else " FAIL"))
if len(nodes) < 10:
    print(f"only {len(nodes)} nodes read FAIL")
    failed += 1
sys.exit(1 if failed else 0)
