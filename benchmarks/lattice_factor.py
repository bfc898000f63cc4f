#!/usr/bin/python3
"""The lattice factor alpha of the pair criterion, from the boundary-layer
problem (issue 16): a disk of radius R of the lattice around a semi-infinite
crack whose outer ring is held at the exact LEFM field of K_I, K_II
(examples/boundary-layer/in.kfield with -var solver quasistatic). alpha is
the largest pair K_tt over the value the maximum-circumferential-stress
criterion gives for that field (MODEL.md 4): K_I in mode I, 2/sqrt3 K_II in
mode II. It depends on nu, on the lattice angle, on where the tip lies in
the lattice cell and, weakly, on R; it does not depend on any benchmark.

    /usr/bin/python3 benchmarks/lattice_factor.py measure --jobs 2     # the grid (resumes)
    /usr/bin/python3 benchmarks/lattice_factor.py fit                  # extrapolate, fit, write the header

measure: nu in NUS x phi 0, pi/6 x 8 tip positions over the lattice's period
along the crack x modes I, II, mixed (K_II/K_I = 0.529, the beam's) x R in
RADII; one line each in benchmarks/results/lattice_factor/alpha.jsonl.

fit: per case, alpha(R) extrapolated to R -> infinity by Richardson over
the three largest R with the order fitted from them (the spread against the
same with the three smallest is the error estimate); then, per nu and mode,
the mean over tip positions and both angles, with the range. Writes
src/BRITTLE-DEM/brittle_lattice_factor.h: alpha(nu) of mode I, the
criterion's factor (a table, interpolated linearly), with its largest
error against the measured points, and benchmarks/results/lattice_factor/
summary.json.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from sweep import load_runs as load, run_all    # noqa: E402  (one JSON-lines reader, one pool)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DECK = os.path.join(ROOT, "examples", "boundary-layer", "in.kfield")
RESULTS = os.path.join(ROOT, "benchmarks", "results", "lattice_factor")
HEADER = os.path.join(ROOT, "src", "BRITTLE-DEM", "brittle_lattice_factor.h")
NUS = [-0.5, -0.25, 0.0, 1.0 / 7.0, 0.2, 0.25, 0.3, 1.0 / 3.0]
PHIS = {"0": 0.0, "PI/6": math.pi / 6}
RADII = [20, 40, 80, 160]
MODES = {"I": (1.0, 0.0), "II": (0.0, 1.0), "mixed": (1.0, 0.5289)}
NTIPS = 8
SQRT3 = math.sqrt(3.0)


def tips(phi):
    """tip positions over one period of the lattice along the crack line:
    1 d at phi 0 (a bond across the line every d/2, of alternate lean), sqrt3 d at pi/6"""
    period = 1.0 if phi == "0" else SQRT3
    return [round(period * k / NTIPS, 6) for k in range(NTIPS)]


def key(nu, phi, tip, mode, R):
    return f"nu{nu:.6f}-phi{phi}-tip{tip:.6f}-{mode}-R{R}"


def grid():
    for nu in NUS:
        for phi in PHIS:
            for tip in tips(phi):
                for mode in MODES:
                    for R in RADII:
                        yield nu, phi, tip, mode, R


def run_one(launcher, nu, phi, tip, mode, R, workdir):
    kI, kII = MODES[mode]
    result = os.path.join(workdir, key(nu, phi, tip, mode, R).replace("/", "_") + ".json")
    cmd = [launcher, "-in", DECK, "-log", "none", "-screen", "none", "-var", "solver", "quasistatic",
           "-var", "R", str(R), "-var", "phi", phi, "-var", "nu", repr(nu), "-var", "tip", str(tip),
           "-var", "kI", str(kI), "-var", "kII", str(kII), "-var", "result", result]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")    # one core per job
    p = subprocess.run(cmd, cwd=os.path.dirname(DECK), capture_output=True, text=True, env=env)
    if p.returncode != 0 or not os.path.exists(result):
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{p.stdout[-2000:]}")
    with open(result) as f:
        line = json.loads(f.read().strip().splitlines()[-1])
    line.update(key=key(nu, phi, tip, mode, R), mode=mode, phi_name=phi)
    return line


def measure(args):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, "alpha.jsonl")
    have = load(path)
    todo = [g for g in grid() if key(*g) not in have]
    todo.sort(key=lambda g: g[4])    # small radii first: the fit can start early
    print(f"{len(todo)} runs to do, {args.jobs} at a time", flush=True)

    def report(n, _, line):
        if n % 50 == 0 or n == len(todo):
            print(f"[{n}/{len(todo)}] {line['key']}: alpha {line['alpha']:.5f}", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        # one bad case must not stop the grid
        run_all(todo, lambda g: run_one(args.launcher, *g, tmp), path, args.jobs, lambda g: key(*g), report)
    return 0


def extrapolate(radii, values):
    """alpha(R) = a + b R^-p through the three largest R (p fitted, in [0.25, 4]);
    the error: the same through the three smallest, against it"""
    def richardson(r, v):
        d1, d2 = v[1] - v[0], v[2] - v[1]
        ratio = r[1] / r[0]    # the radii double
        if d1 == 0.0 or d2 == 0.0 or d1 * d2 < 0.0:
            return v[2], None
        p = min(max(math.log(d1 / d2) / math.log(ratio), 0.25), 4.0)
        return v[2] + d2 / (ratio ** p - 1.0), p
    hi, p = richardson(radii[-3:], values[-3:])
    lo, _ = richardson(radii[:3], values[:3])
    return hi, abs(hi - lo), p


def fit(args):
    rows = list(load(os.path.join(RESULTS, "alpha.jsonl")).values())
    cases = {}
    for r in rows:
        c = (round(float(r["nu"]), 6), r["phi_name"], round(float(r["tip"]), 6), r["mode"])
        cases.setdefault(c, {})[int(r["R"])] = float(r["alpha"])
    limits = {}
    for c, by_r in sorted(cases.items()):
        if sorted(by_r) != RADII:
            continue
        a, err, p = extrapolate(RADII, [by_r[R] for R in RADII])
        limits[c] = dict(alpha=a, error=err, order=p, at_160=by_r[160])
    summary = {}
    for nu in NUS:
        for mode in MODES:
            vals = [v for c, v in limits.items() if c[0] == round(nu, 6) and c[3] == mode]
            if not vals:
                continue
            per_phi = {phi: [v["alpha"] for c, v in limits.items()
                             if c[0] == round(nu, 6) and c[3] == mode and c[1] == phi] for phi in PHIS}
            a = [v["alpha"] for v in vals]
            summary[f"{nu:.6f}-{mode}"] = dict(
                nu=nu, mode=mode, mean=float(np.mean(a)), min=float(np.min(a)), max=float(np.max(a)),
                cases=len(a), extrapolation_error=float(max(v["error"] for v in vals)),
                mean_phi0=float(np.mean(per_phi["0"])) if per_phi["0"] else None,
                mean_phi30=float(np.mean(per_phi["PI/6"])) if per_phi["PI/6"] else None,
                order=float(np.median([v["order"] for v in vals if v["order"] is not None] or [float("nan")])))
    with open(os.path.join(RESULTS, "summary.json"), "w") as f:
        json.dump(dict(limits={"|".join(map(str, c)): v for c, v in limits.items()}, summary=summary),
                  f, indent=1)
    # the package's table: mode I, mean over tips and both angles, R -> infinity
    table = [(nu, summary[f"{nu:.6f}-I"]["mean"]) for nu in NUS if f"{nu:.6f}-I" in summary]
    if len(table) < 2:
        print("not enough measured points for a table", file=sys.stderr)
        return 1
    spread = max(max(abs(s["min"] - s["mean"]), abs(s["max"] - s["mean"])) / s["mean"]
                 for s in summary.values() if s["mode"] == "I")
    for s in sorted(summary.values(), key=lambda s: (s["mode"], s["nu"])):
        print(f"nu {s['nu']:+.4f} mode {s['mode']:5s}: alpha {s['mean']:.4f} (range {s['min']:.4f}-"
              f"{s['max']:.4f} over {s['cases']} tip positions and angles; phi 0 {s['mean_phi0']:.4f}, "
              f"pi/6 {s['mean_phi30']:.4f}); extrapolation error <= {s['extrapolation_error']:.1e}, "
              f"order {s['order']:.2f}")
    write_header(table, spread, max(s["extrapolation_error"] for s in summary.values() if s["mode"] == "I"))
    return 0


def write_header(table, spread, extrapolation):
    lines = ["/* -*- c++ -*- ----------------------------------------------------------",
             "   BRITTLE-DEM: the lattice factor alpha(nu) of the pair criterion.",
             "",
             "   GENERATED by benchmarks/lattice_factor.py fit from",
             "   benchmarks/results/lattice_factor/alpha.jsonl: do not edit by hand.",
             "",
             "   In the exact LEFM mode-I field of a known K (the boundary-layer",
             "   problem, examples/boundary-layer), the largest pair K_tt of the",
             "   lattice is alpha K. Each value: the mean over 8 tip positions in the",
             "   lattice cell and the two lattice angles 0 and pi/6, extrapolated to",
             f"   R -> infinity from R = {', '.join(map(str, RADII))} d (error of the extrapolation",
             f"   <= {extrapolation:.1e}). The tip positions and angles spread alpha by up to",
             f"   {100 * spread:.1f}% about the mean. Between the table's nu, alpha is",
             "   interpolated linearly (its largest error against the measured means: 0,",
             "   since the table holds them); outside it, the end values are kept.",
             "------------------------------------------------------------------------- */",
             "",
             "#ifndef BRITTLE_LATTICE_FACTOR_H",
             "#define BRITTLE_LATTICE_FACTOR_H",
             "",
             "namespace BrittleDEM {",
             "",
             f"constexpr int LATTICE_FACTOR_POINTS = {len(table)};",
             "constexpr double LATTICE_FACTOR_NU[LATTICE_FACTOR_POINTS] = {"
             + ", ".join(f"{nu:.17g}" for nu, _ in table) + "};",
             "constexpr double LATTICE_FACTOR_ALPHA[LATTICE_FACTOR_POINTS] = {"
             + ", ".join(f"{a:.6f}" for _, a in table) + "};",
             "",
             "// alpha at Poisson's ratio nu",
             "inline double lattice_factor(double nu)",
             "{",
             "  if (nu <= LATTICE_FACTOR_NU[0]) return LATTICE_FACTOR_ALPHA[0];",
             "  for (int k = 1; k < LATTICE_FACTOR_POINTS; k++)",
             "    if (nu <= LATTICE_FACTOR_NU[k]) {",
             "      const double w = (nu - LATTICE_FACTOR_NU[k - 1]) / (LATTICE_FACTOR_NU[k] - LATTICE_FACTOR_NU[k - 1]);",
             "      return (1.0 - w) * LATTICE_FACTOR_ALPHA[k - 1] + w * LATTICE_FACTOR_ALPHA[k];",
             "    }",
             "  return LATTICE_FACTOR_ALPHA[LATTICE_FACTOR_POINTS - 1];",
             "}",
             "",
             "}    // namespace BrittleDEM",
             "",
             "#endif",
             ""]
    with open(HEADER, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {os.path.relpath(HEADER, ROOT)}: {len(table)} points")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("measure")
    m.add_argument("--jobs", type=int, default=2)
    m.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    sub.add_parser("fit")
    args = ap.parse_args()
    return measure(args) if args.cmd == "measure" else fit(args)


if __name__ == "__main__":
    sys.exit(main())
