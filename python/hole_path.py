#!/usr/bin/python3
"""Where the cracks of examples/hole start and run: from a fix brittle/break
rupture file, the first rupture's bond midpoint and its distance from the
equator (y = 0), and, over the ruptures between the hole's edge and 2R from
the centre, the largest distance from the equator. Writes LAMMPS variables
(x0 y0 dy0 nnear dymax) for `include`.

    hole_path.py ruptures.txt --R 10 --out hole_path.inc
"""
import argparse
import math


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("ruptures")
    ap.add_argument("--R", type=float, required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    mids = []
    with open(a.ruptures) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                w = line.split()
                mids.append((float(w[3]), float(w[4])))
    vals = {"x0": "none", "y0": "none", "dy0": "none", "nnear": 0, "dymax": "none"}
    if mids:
        x0, y0 = mids[0]
        near = [abs(y) for x, y in mids if math.hypot(x, y) <= 2.0 * a.R]
        vals.update(x0=f"{x0:.4f}", y0=f"{y0:.4f}", dy0=f"{abs(y0):.4f}", nnear=len(near),
                    dymax=f"{max(near):.4f}" if near else "none")
    with open(a.out, "w") as f:
        for k, v in vals.items():
            f.write(f"variable {k} string {v}\n")


if __name__ == "__main__":
    main()
