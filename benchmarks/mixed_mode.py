#!/usr/bin/python3
"""Mixed-mode benchmark (issue 4): the pre-cracked beam (examples/beam) and
the biaxial plate with an inclined crack (examples/biaxial), MODEL.md 5.2,
5.3 and 6.

Beam: each case runs at two loading rates (T and 2T transits); with the
deck's global viscous damping the rate error is linear, so the
rate-converged load is the Richardson extrapolation 2 v(2T) - v(T), for the
whole-run peak P_max and for the load at the first rupture. The kink angle
(0.15 L) is that of the slower run. Biaxial: one rate (affine start, as the
panels); kinks over 0.05 L at both tips and the direction over 0.05-0.15 L.

Each run works in a private folder with a private copy of its deck; the
decks call python/crack_path.py themselves (kink, crack faces). The driver
keeps each run's rupture file, load series and final lattice under
--keep (default benchmarks/results/mixed_mode/) and draws the crack path
PNG of the slower run.

    /usr/bin/python3 benchmarks/mixed_mode.py beam --Ld 44 88 --phi 0 PI/6 --jobs 2
    /usr/bin/python3 benchmarks/mixed_mode.py biaxial --Ld 88
    /usr/bin/python3 benchmarks/mixed_mode.py beam --Ld 44 --ranks 2 --single-rate
"""
import argparse
import concurrent.futures as cf
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TOOL = os.path.join(ROOT, "python", "crack_path.py")
DECKS = {"beam": os.path.join(ROOT, "examples", "beam", "in.beam"),
         "biaxial": os.path.join(ROOT, "examples", "biaxial", "in.biaxial")}
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))
import crack_path  # noqa: E402
import references  # noqa: E402


def run(launcher, scene, Ld, phi, transits, extra, keep, ranks):
    tag = f"{scene}-Ld{Ld}-phi{phi}-T{transits:g}-np{ranks}".replace("/", "_")
    work = tempfile.mkdtemp(prefix=f"mixed_mode.{tag}.")
    deck = shutil.copy(DECKS[scene], work)
    result = os.path.join(work, "result.jsonl")
    cmd = [launcher, "-in", deck, "-log", "log.lammps", "-screen", "none", "-var", "Ld", str(Ld),
           "-var", "transits", str(transits), "-var", "tool", TOOL, "-var", "result", result] + extra
    if scene == "beam":
        cmd += ["-var", "phi", str(phi)]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] + cmd
    t0 = time.time()
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    if proc.returncode != 0 or not os.path.exists(result):
        raise RuntimeError(f"{' '.join(cmd)} failed in {work}:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    with open(result) as f:
        line = json.loads(f.read().strip().splitlines()[-1])
    line["wall_driver_s"] = round(time.time() - t0, 1)
    dest = os.path.join(keep, tag)
    os.makedirs(dest, exist_ok=True)
    for name in ("ruptures.txt", "series.txt", "lattice.dump", "log.lammps"):
        if os.path.exists(os.path.join(work, name)):
            shutil.copy(os.path.join(work, name), dest)
    line["files"] = os.path.relpath(dest, ROOT)
    shutil.rmtree(work, ignore_errors=True)
    return line


def picture(scene, line, png):
    d = os.path.join(ROOT, line["files"])
    r = crack_path.read_ruptures(os.path.join(d, "ruptures.txt"))
    atoms = crack_path.read_atoms(os.path.join(d, "lattice.dump"))
    L = line["Ld"]
    if scene == "beam":
        tips, radius, pre = [(line["xc"], line["ytip"], 90.0)], 0.15 * L, [(line["xc"], -1.0, line["xc"], line["ytip"])]
        title = (f"beam L/d {L}, phi {line['phi']:.4f}: P_max/P_ref {line['ratio']:.3f}, "
                 f"kink {line['kink_deg']} deg over 0.15 L (MTS -41.4)")
    else:
        tips = [(line["x2"], line["y2"], 90.0 - line["alpha"]), (line["x1"], line["y1"], 270.0 - line["alpha"])]
        radius, pre = 0.05 * L, [(line["x1"], line["y1"], line["x2"], line["y2"])]
        title = (f"biaxial L/d {L}, alpha {line['alpha']}, a/L {line['aL']}: kinks {line['kink1_deg']}, "
                 f"{line['kink2_deg']} deg over 0.05 L (MTS -70.5)")
    res = crack_path.analyse(r, tips, radius)
    crack_path.picture(png, r, tips, res, atoms, pre, title, dpi=100)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", choices=["beam", "biaxial"])
    ap.add_argument("--Ld", type=int, nargs="+", default=[22])
    ap.add_argument("--phi", nargs="+", default=["0"], help="beam lattice angles: 0, PI/6")
    ap.add_argument("--transits", type=float, default=None, help="T (default 80 beam, 40 biaxial)")
    ap.add_argument("--single-rate", action="store_true")
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(ROOT, "benchmarks", "results", "mixed_mode.jsonl"))
    ap.add_argument("--keep", default=os.path.join(ROOT, "benchmarks", "results", "mixed_mode"))
    ap.add_argument("--png", action="store_true", help="draw the crack path of the slower run into examples/<scene>/")
    ap.add_argument("--launcher", default=os.path.join(ROOT, "build", "lmp_brittle"))
    ap.add_argument("--extra", nargs=argparse.REMAINDER, default=[])
    args = ap.parse_args()
    T = args.transits or (80.0 if args.scene == "beam" else 40.0)
    rates = (T,) if (args.single_rate or args.scene == "biaxial") else (T, 2 * T)
    phis = args.phi if args.scene == "beam" else ["0"]
    cases = [(L, p) for L in args.Ld for p in phis]
    jobs = sorted([(c, t) for c in cases for t in rates], key=lambda j: -j[0][0] ** 3 * j[1])
    out = {}
    start = time.time()
    with cf.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = {pool.submit(run, args.launcher, args.scene, c[0], c[1], t, args.extra, args.keep, args.ranks): (c, t)
                for (c, t) in jobs}
        for n, fut in enumerate(cf.as_completed(futs), 1):
            c, t = futs[fut]
            out[(c, t)] = fut.result()
            print(f"[{n}/{len(jobs)}] {args.scene} L/d {c[0]} phi {c[1]} transits {t:g} done, "
                  f"{time.time() - start:.0f} s", flush=True)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    raw = args.out.replace(".jsonl", ".runs.jsonl")
    rows = []
    with open(raw, "a") as fr:
        for c in cases:
            lines = [out[(c, t)] for t in rates]
            for x in lines:
                fr.write(json.dumps(x) + "\n")
            fast, slow = lines[0], lines[-1]
            row = dict(slow)
            if args.scene == "beam":
                two = len(lines) == 2
                row.update(
                    ratio_fast=fast["ratio"], ratio_slow=slow["ratio"],
                    ratio_first_fast=fast["ratio_first"], ratio_first_slow=slow["ratio_first"],
                    ratio_extrap=round(2 * slow["ratio"] - fast["ratio"], 6) if two else None,
                    ratio_first_extrap=round(2 * slow["ratio_first"] - fast["ratio_first"], 6) if two else None,
                    # MODEL.md 6's value, for its own tips (lean away at L/d 22 and 44)
                    exact_model=references.EXACT_BEAM.get(c[0]) if c[1] == "0" else None,
                    transits_pair=list(rates))
            row["steps"] = sum(x["steps"] for x in lines)
            row["wall_s"] = round(sum(x["wall_s"] for x in lines), 1)
            rows.append(row)
            if args.png:
                png = os.path.join(ROOT, "examples", args.scene,
                                   f"path_Ld{c[0]}_phi{c[1]}.png".replace("/", "_").replace("PI_6", "pi6"))
                picture(args.scene, slow, png)
                row["png"] = os.path.relpath(png, ROOT)
    with open(args.out, "a") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")
    for r in rows:
        if args.scene == "beam":
            print(f"beam L/d {r['Ld']} phi {r['phi']:.4f} ranks {r['ranks']}: P_max/P_ref {r['ratio_fast']:.4f} (T) "
                  f"{r['ratio_slow']:.4f} (2T) -> {r['ratio_extrap']}; first rupture {r['ratio_first_fast']:.4f} "
                  f"{r['ratio_first_slow']:.4f} -> {r['ratio_first_extrap']}; MODEL.md 6 (its tips) {r['exact_model']}; "
                  f"kink {r['kink_deg']} deg; wall {r['wall_s']} s")
        else:
            print(f"biaxial L/d {r['Ld']} alpha {r['alpha']} a/L {r['aL']}: kinks {r['kink1_deg']} {r['kink2_deg']} deg "
                  f"(0.05 L); direction from +x, first 0.05 L {r['dir_first_x1_deg']} {r['dir_first_x2_deg']}, "
                  f"0.05-0.15 L {r['dir_annulus_x1_deg']} {r['dir_annulus_x2_deg']}; overlap {r['overlap']}, "
                  f"Sigma_y,max sqrt(L) {r['value']}; wall {r['wall_s']} s")
    print(f"results: {args.out}")


if __name__ == "__main__":
    sys.exit(main())
