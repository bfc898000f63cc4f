#!/usr/bin/python3
"""Time-step convergence of dynamic fracture (issue 18): the energy balance
through rupture, the rupture count, the peak, the crack speed and the branch
positions against the time step, on the hole plate (examples/hole/in.hole,
SI, granite) and a dynamic tension panel (examples/tension-panel/in.panel).

  /usr/bin/python3 benchmarks/timestep_convergence.py run              # the hole at d = 2 mm and the panel
  /usr/bin/python3 benchmarks/timestep_convergence.py run --scenes hole --factors 0.3 0.15 --seeds 1 2 3
  /usr/bin/python3 benchmarks/timestep_convergence.py run --scenes hole --d 1e-3 --factors 0.3 0.15
  /usr/bin/python3 benchmarks/timestep_convergence.py report           # results/timestep/section.md

The hole runs the example deck as shipped, with its `brittle/timestep`
line set to each fraction F of the critical step and a few lines added
before its run (compute brittle/energy, the first rupture's load) and after
it (one line of results). `--seeds 1 2` repeats a step with the disks
displaced at random by 1e-9 d before the bonds take their reference state:
the spread this gives is the pattern's sensitivity to a perturbation far
below anything the time step changes. One line per run in
results/timestep/runs.jsonl; the report (REPORT.md "Time-step convergence",
through benchmarks/report.py) is written from those lines.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LMP = os.environ.get("BRITTLE_LMP", os.path.join(ROOT, "build", "lmp_brittle"))    # BRITTLE_LMP: another build
OUT = os.path.join(ROOT, "benchmarks", "results", "timestep")
RUNS = os.path.join(OUT, "runs.jsonl")

# the energy account the balance is of: "modified" (compute brittle/energy's scalar with its
# 7th term, the integrator's); runs without the key were made with the 6 terms alone and an
# earlier rupture booking, and their balance is not shown
ACCOUNT = "modified"
HOLE_BEFORE_RUN = """compute E all brittle/energy
variable before equal v_sigma*(f_break[2]<1)
fix peak_first all brittle/peak 20 v_before
thermo_style custom step time v_sigma f_peak[2] f_break[2] f_break[4] f_kmax c_E c_E[6]
run 0 post no
variable E0 equal $(c_E)
"""
HOLE_AFTER_RUN = """run 0 post no
print "dtconv: steps $(step) dt $(dt:%.10g) ruptures $(f_break[2]) peak $(f_peak[2]:%.10g) first $(f_peak_first[2]:%.10g) work $(c_E[6]:%.10g) balance $((c_E-v_E0)/c_E[6]:%.6e) damped $(c_E[4]:%.6g) released $(c_E[5]:%.6g)"
"""


def hole_deck(factor, perturb_seed, d, every=1, amplitude=1e-9, timing="check"):
    """examples/hole/in.hole with its time step (and the check interval) set and the measuring
    lines added"""
    with open(os.path.join(ROOT, "examples", "hole", "in.hole")) as f:
        text = f.read()
    assert re.search(r"^brittle/timestep [0-9.]+", text, re.M) and "\nrun 1000000" in text \
        and " brittle/break 1 kic" in text
    text = re.sub(r"^brittle/timestep [0-9.]+", f"brittle/timestep {factor!r}", text, count=1, flags=re.M)
    text = text.replace(" brittle/break 1 kic", f" brittle/break {every} kic")
    # always named: the fix's default (auto) is crossing under rule all
    assert " file ruptures.txt" in text
    text = text.replace(" file ruptures.txt", f" timing {timing} file ruptures.txt", 1)
    if perturb_seed:
        # before the first run: the bonds take the displaced lattice as their reference
        text = text.replace("region top block", f"displace_atoms all random {amplitude * d!r} {amplitude * d!r} 0 "
                            f"{perturb_seed} units box\nregion top block", 1)
    text = text.replace("\nrun 1000000", "\n" + HOLE_BEFORE_RUN + "run 1000000") + "\n" + HOLE_AFTER_RUN
    return text


def read_ruptures(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            p = line.split()
            rows.append((int(p[0]), int(p[1]), int(p[2]), float(p[3]), float(p[4])))
    return rows


def per_check(rows):
    """the share of ruptures that broke in a check with other ruptures, and the most in one check"""
    count = {}
    for step, *_ in rows:
        count[step] = count.get(step, 0) + 1
    shared = sum(n for n in count.values() if n > 1)
    return shared / max(1, len(rows)), max(count.values(), default=0)


def crack_measures(rows, dt, d, r_hole, r_edge):
    """crack speed: the farthest rupture from the centre against time, fitted
    between r_hole + 3 d and r_edge - 3 d; branch: per side, |x| of the first
    rupture beyond r_hole + 2 d that lies more than 3 d off the equator"""
    rmax, pts = 0.0, []
    for step, _, _, x, y in sorted(rows):
        r = math.hypot(x, y)
        if r > rmax:
            rmax = r
            if r_hole + 3 * d <= r <= r_edge - 3 * d:
                pts.append((step * dt, r))
    speed = None
    if len(pts) >= 3:
        n = len(pts)
        mt = sum(t for t, _ in pts) / n
        mr = sum(r for _, r in pts) / n
        stt = sum((t - mt) ** 2 for t, _ in pts)
        speed = sum((t - mt) * (r - mr) for t, r in pts) / stt if stt > 0 else None
    branch = {}
    for side, sign in (("right", 1.0), ("left", -1.0)):
        for step, _, _, x, y in sorted(rows):
            if sign * x > 0 and math.hypot(x, y) > r_hole + 2 * d and abs(y) > 3 * d:
                branch[side] = abs(x)
                break
    return speed, branch


def run_hole(factor, d, seed, every=1, amplitude=1e-9, timing="check"):
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = os.path.join(tmp, "a", "b")    # ../../potentials is the repository's
        os.makedirs(run_dir)
        os.symlink(os.path.join(ROOT, "potentials"), os.path.join(tmp, "potentials"))
        deck = os.path.join(run_dir, "in.dtconv")
        with open(deck, "w") as f:
            f.write(hole_deck(factor, seed, d, every, amplitude, timing))
        cmd = [LMP, "-log", "none", "-in", deck, "-var", "d", repr(d)]
        t0 = time.time()
        out = subprocess.run(cmd, cwd=run_dir, capture_output=True, text=True)
        wall = time.time() - t0
        m = re.search(r"dtconv: (.*)", out.stdout)
        if out.returncode != 0 or not m:
            sys.stderr.write(out.stdout[-3000:] + out.stderr[-2000:])
            raise RuntimeError(f"hole run failed: {' '.join(cmd)}")
        vals = m.group(1).split()
        res = {vals[i]: float(vals[i + 1]) for i in range(0, len(vals), 2)}
        rows = read_ruptures(os.path.join(run_dir, "ruptures.txt"))
    speed, branch = crack_measures(rows, res["dt"], d, 0.005, 0.06)
    return dict(scene="hole", d=d, factor=factor, every=every, timing=timing, seed=seed, account=ACCOUNT,
                amplitude=amplitude if seed else 0.0, steps=int(res["steps"]), dt=res["dt"],
                ruptures=int(res["ruptures"]), peak=res["peak"], first=res["first"], work=res["work"],
                balance=res["balance"], damped=res["damped"], released=res["released"],
                speed=speed, branch_right=branch.get("right"), branch_left=branch.get("left"),
                shared_check=per_check(rows)[0], max_per_check=per_check(rows)[1],
                bonds=sorted([min(a, b), max(a, b)] for _, a, b, _, _ in rows), wall_s=round(wall, 1),
                command=" ".join(cmd) + f"  (examples/hole/in.hole with brittle/timestep {factor}"
                + (f", displaced by {amplitude:g} d, seed {seed}" if seed else "")
                + (f", fix brittle/break every {every}" if every != 1 else "")
                + (f", timing {timing}" if timing != "check" else "") + ")")


def run_panel(factor, Ld, seed, transits, timing="check"):
    with tempfile.TemporaryDirectory() as tmp:
        rup = os.path.join(tmp, "ruptures.txt")
        res_file = os.path.join(tmp, "result.json")
        cmd = [LMP, "-log", "none", "-in", os.path.join(ROOT, "examples", "tension-panel", "in.panel"),
               "-var", "Ld", str(Ld), "-var", "transits", str(transits), "-var", "dtfactor", repr(factor),
               "-var", "stop", "separation", "-var", "timing", timing,
               "-var", "ruptures", rup, "-var", "result", res_file]
        t0 = time.time()
        out = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
        wall = time.time() - t0
        if out.returncode != 0 or not os.path.exists(res_file):
            sys.stderr.write(out.stdout[-3000:] + out.stderr[-2000:])
            raise RuntimeError(f"panel run failed: {' '.join(cmd)}")
        with open(res_file) as f:
            res = json.loads(f.readline())
        rows = read_ruptures(rup)
    steps = [r[0] for r in rows]
    return dict(scene="panel", Ld=Ld, transits=transits, factor=factor, timing=timing, seed=seed, account=ACCOUNT,
                steps=res["steps"],
                ruptures=len(rows), peak=res["value"], first=res["value_first"],
                balance=res["energy_balance"], through=res["through"],
                duration_steps=(max(steps) - min(steps)) if steps else None,
                shared_check=per_check(rows)[0], max_per_check=per_check(rows)[1],
                bonds=sorted([min(a, b), max(a, b)] for _, a, b, _, _ in rows), wall_s=round(wall, 1),
                command=" ".join(cmd))


def store(rec):
    os.makedirs(OUT, exist_ok=True)
    with open(RUNS, "a") as f:
        f.write(json.dumps(rec) + "\n")
    print(f"{rec['scene']} F {rec['factor']} timing {rec.get('timing', 'check')} seed {rec['seed']}: "
          f"{rec['ruptures']} ruptures, peak "
          f"{rec['peak']:.6g}, balance {rec['balance']:+.3e}, {rec['wall_s']} s", flush=True)


def load():
    if not os.path.exists(RUNS):
        return []
    with open(RUNS) as f:
        rows = [json.loads(line) for line in f if line.strip()]
    # a case run again: its last run
    last = {}
    for r in rows:
        last[(r["scene"], r.get("d"), r.get("Ld"), r.get("transits"), r["factor"], r.get("every", 1),
              r["seed"], amplitude_of(r), r.get("timing", "check"))] = r
    return list(last.values())


def cmd_run(args):
    for factor in args.factors:
        for seed in args.seeds:
            if "hole" in args.scenes:
                store(run_hole(factor, args.d, seed, args.every, args.amplitude, args.timing))
            if "panel" in args.scenes and seed == 0:
                store(run_panel(factor, args.Ld, seed, args.transits, args.timing))
    return 0


def order(xs, ys):
    """least-squares slope of log|y| against log x"""
    pts = [(math.log(x), math.log(abs(y))) for x, y in zip(xs, ys) if y]
    n = len(pts)
    if n < 2:
        return None
    mx = sum(p for p, _ in pts) / n
    my = sum(q for _, q in pts) / n
    return sum((p - mx) * (q - my) for p, q in pts) / sum((p - mx) ** 2 for p, _ in pts)


def overlap(a, b):
    """the share of broken bonds two runs have in common (Jaccard index)"""
    sa, sb = {tuple(x) for x in a}, {tuple(x) for x in b}
    return len(sa & sb) / max(1, len(sa | sb))


READING = [
    "### Reading", "",
    "**Energy.** The balance is of compute brittle/energy's scalar, the modified energy that "
    "velocity Verlet conserves exactly for a linear lattice (its 7th term, -dt^2/8 sum "
    "|f|^2/m + tau^2/I, completes the physical terms), with ruptures booked as what that energy "
    "loses with each bond. It is second order in the time step on the hole plate (the fitted "
    "order above) and below 0.1% of the boundary work at the decks' F = 0.3; on the panel, one "
    "straight crack, it is below 2e-8 of the work (no order to fit). It was first order (-1.83%, -1.13%, -0.51% of the work on the 1 mm hole "
    "plate at F = 0.3, 0.15, 0.075, issue 18) for two reasons, both about which half step a "
    "quantity belongs to under velocity Verlet: a bond broken at the end of step n still acts in "
    "the half kick that starts step n + 1, so counting the energy it held at step n as released "
    "misses dt/2 times its power per rupture; and the dampers' work was booked as F_d(n) . "
    "v(n - 1/2) dt, while their kicks take F_d(n) . v(n) dt, with the full-step velocity. With "
    "those two fixed and the six physical terms alone the balance is O(dt^2) (2 mm plate: "
    "-0.54%, -0.13%, -0.032% at F = 0.3, 0.15, 0.075); the 7th term and the matching rupture "
    "booking take out most of the rest. What is left on the plate is not taken apart here; the "
    "modified energy is exact for linear undamped bonds only, and the plate has dampers, closed "
    "cracks' one-sided contacts and large rotations of fragments. "
    "compute brittle/energy's doc page has the bookings.", "",
    "**Pattern, timing check** (the scheme before `timing crossing`; the tables marked *timing "
    "check*). On the hole plate the peak and the first rupture's load converge (within 0.1% over "
    "F = 0.05-0.3); the rupture count, the branches and the crack speed do not. A bond breaks at "
    "the first check after its K_tt crosses K_IC, up to one step late, and its force acts until "
    "the half kick after that check: a first-order error that shifts every rupture on the time "
    "grid. The ensembles of lattices displaced by 1e-3 d break 385 bonds on average at F = 0.3 "
    "and 350 at 0.15 (+10%, 4 standard errors); with 1 mm disks the deck's count is +3.4% at 0.3 "
    "against 0.15. On the panel the single straight crack breaks the same 32 bonds at every F, "
    "but its peak is first order: 1.5020, 1.5174, 1.5253 at F = 0.3, 0.15, 0.075.", "",
    "**Pattern, timing crossing** (fix brittle/break's default with rule all since this issue). "
    "The crossing time of each bond is interpolated between checks and the impulse the bond gave "
    "after it (and in the next half kick) is taken back, booked as released energy: the rupture "
    "time is second order (ctest `crossing_time`). The panel's peak is then 1.5333, 1.5338, "
    "1.5337 at F = 0.3, 0.15, 0.075: converged to 0.03% at the decks' step, against 2.1% low "
    "before. On the 2 mm hole plate the ensemble means are 331 +/- 3.5 (standard error, 12 "
    "lattices), 322 +/- 2.8 (12) and 327 +/- 3.6 (4) at F = 0.3, 0.15, 0.075: the +10% bias "
    "at F = 0.3 is down to +2.8 +/- 1.4%, and F = 0.15 and 0.075 agree within their errors. A "
    "single run still scatters by about 3% (standard deviation of the ensembles): a lattice "
    "displaced by 1e-3 d (seeds), far below anything the step changes, moves the count by as "
    "much, because at a branching point which of two competing bonds reaches K_IC first, and "
    "whether the unloading wave of the first reaches the second before it crosses, flips with "
    "any perturbation. So two single runs differ by about 4% (sqrt 2 x 3%) at any pair of "
    "steps, converged or not, and a 2% bar on single runs cannot be met by any step; the mean of "
    "an ensemble can. (Lattices displaced by 1e-9 d repeat the deck's sequence exactly: the "
    "sensitivity is to perturbations of the size of the strains, not to round-off.)", "",
    "Also tried under timing crossing: breaking, in the same check, the bonds that a check's "
    "ruptures bring over K_IC at once (a pair with a newly broken bond reads the disk's mean "
    "stress under pairs tip), wave after wave, as the limit dt -> 0 of the step scheme does. On "
    "the same 8 lattices it gave means of 334 and 318 at F = 0.3 and 0.15 (+5.0%) against 332 "
    "and 322 (+2.9%) without: no gain, so it was left out.", "",
    "With 1 mm disks (the deck's plate) the F = 0.3 ensemble is still biased: means of 3 "
    "lattices 986 at F = 0.3, 922 at 0.15 (+6.9%, about 4 standard errors) and 932 at 0.075 "
    "(the deck's lattice alone). F = 0.15 is within 2% of F = 0.075 on both plates (2 mm: 322 "
    "+/- 2.8 against 327 +/- 3.6), so the hole deck, whose purpose is the crack pattern, runs at "
    "`brittle/timestep 0.15`; the panels, the beam and the biaxial plate, which measure loads, "
    "keep 0.3. What still depends on dt at 0.3 on the larger plate is not taken apart here "
    "(candidates: the dampers' impulse after a late rupture, which timing crossing does not take "
    "back; the onset of broken bonds' compression contacts on the step grid; the dispersion of "
    "short waves at F = 0.3).", "",
    "For rupture counts and branch positions quote the mean and spread over a few lattices "
    "displaced by 1e-3 d (`run --seeds 11 12 13 --amplitude 1e-3`). REPORT.md's other dynamic "
    "results were computed before timing crossing, with timing check; their first ruptures are "
    "the same under both (nothing has broken before them).", ""]


def amplitude_of(r):
    """the displacement of a perturbed run, in d (the first runs were all 1e-9 d)"""
    return r.get("amplitude", 1e-9) if r["seed"] else 0.0


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def cmd_report(args):
    runs = load()
    L = ["", "## Time-step convergence of dynamic fracture", "",
         "Generated by `/usr/bin/python3 benchmarks/timestep_convergence.py report` from "
         "`benchmarks/results/timestep/runs.jsonl` (`... run` measures). F is the time step as a "
         "fraction of the critical one (`brittle/timestep F`; the hole deck uses 0.15, the others 0.3). *balance*: "
         "(compute brittle/energy's scalar - its initial value) / boundary work at the end of the "
         "run; *shared*: the fraction of broken bonds the run has in common with the run at the "
         "smallest F (Jaccard index of the two sets); *speed*: the farthest rupture from the "
         "centre against time, fitted between R + 3d and the edge - 3d; *branch*: |x| of the first "
         "rupture on each side more than 3 d off the equator. *seed*: 0 the deck as shipped; "
         "k > 0 the disks displaced at random by 1e-9 d before the bonds take their reference.", ""]
    for scene in ("hole", "panel"):
        rs = [r for r in runs if r["scene"] == scene]
        if not rs:
            continue
        key = lambda r: (r.get("d"), r.get("Ld"), r.get("transits", 40 if scene == "panel" else None),    # noqa: E731
                         r.get("every", 1), r.get("timing", "check"))
        groups = sorted({key(r) for r in rs}, key=str)
        for g in groups:
            grp = [r for r in rs if key(r) == g]
            base = [r for r in grp if r["seed"] == 0]
            if not base:
                continue
            ref = min(base, key=lambda r: r["factor"])
            title = (f"Hole plate, examples/hole/in.hole, d = {g[0] * 1e3:g} mm"
                     + (f", fix brittle/break every {g[3]} steps" if g[3] != 1 else "") if scene == "hole"
                     else f"Tension panel (mt), examples/tension-panel/in.panel, L/d {g[1]}, {g[2]:g} transits, stop separation")
            title += f", timing {g[4]}"
            L += [f"### {title}", "",
                  "| F | seed | steps | ruptures | peak | first rupture | balance | shared | speed | "
                  "branch right | branch left | wall s |", "|" + "---|" * 12]
            for r in sorted(grp, key=lambda r: (-r["factor"], r["seed"])):
                unit = 1e6 if scene == "hole" else 1.0
                br = (lambda v: fmt(None if v is None else v * 1e3, ".1f"))    # noqa: E731
                amp = amplitude_of(r)
                seed = f"{r['seed']}" + (f" ({amp:g} d)" if amp else "")
                L.append(f"| {r['factor']:g} | {seed} | {r['steps']} | {r['ruptures']} | "
                         f"{r['peak'] / unit:.4f} | {r['first'] / unit:.4f} | "
                         f"{format(r['balance'], '+.2e') if r.get('account') == ACCOUNT else '-'} | "
                         f"{overlap(r['bonds'], ref['bonds']):.2f} | {fmt(r.get('speed'), '.0f')} | "
                         f"{br(r.get('branch_right'))} | {br(r.get('branch_left'))} | {r['wall_s']:.0f} |")
            L.append("")
            if scene == "hole":
                L += ["(peak, first rupture: Sigma in MPa; speed in m/s; branch in mm)", ""]
            if any("shared_check" in r for r in base):
                L += ["Ruptures in checks that broke more than one bond: " + ", ".join(
                    f"F {r['factor']:g}: {100 * r['shared_check']:.0f}% (at most {r['max_per_check']})"
                    for r in sorted(base, key=lambda r: -r["factor"]) if "shared_check" in r) + ".", ""]
            booked = sorted((r for r in base if r.get("account") == ACCOUNT), key=lambda r: r["factor"])
            fs = [r["factor"] for r in booked]
            bs = [r["balance"] for r in booked]
            p = order(fs, bs)
            if bs and max(abs(b) for b in bs) < 1e-6:
                L += [f"Energy balance below {max(abs(b) for b in bs):.1e} of the work at every F: "
                      "round-off and the contact law's nonlinearity, no order to fit.", ""]
            elif p is not None:
                L += [f"Energy balance order (least squares of log|balance| on log F, seed 0): "
                      f"{p:.2f}.", ""]
            byf = {r["factor"]: r for r in base}
            small = [r["ruptures"] for r in base if r["factor"] <= 0.2]
            if len(small) > 2:
                m = sum(small) / len(small)
                sd = math.sqrt(sum((x - m) ** 2 for x in small) / (len(small) - 1))
                L += [f"Rupture count at F <= 0.2 ({len(small)} steps): {min(small)}-{max(small)}, mean "
                      f"{m:.0f}, standard deviation {sd:.0f} ({100 * sd / m:.1f}%), with no trend in F; "
                      f"peak {min(r['peak'] for r in base) / (1e6 if scene == 'hole' else 1):.4f}-"
                      f"{max(r['peak'] for r in base) / (1e6 if scene == 'hole' else 1):.4f} over every F.", ""]
            if 0.3 in byf and 0.15 in byf:
                a, b = byf[0.3]["ruptures"], byf[0.15]["ruptures"]
                L += [f"Rupture count at F = 0.3 against 0.15: {a} / {b} ({100 * (a / b - 1):+.1f}%).", ""]
            for f0 in sorted({r["factor"] for r in grp}):
                for amp in sorted({amplitude_of(r) for r in grp if r["seed"]}):
                    seeds = [r["ruptures"] for r in grp
                             if r["factor"] == f0 and (r["seed"] == 0 or amplitude_of(r) == amp)]
                    if len(seeds) > 1:
                        m = sum(seeds) / len(seeds)
                        sd = math.sqrt(sum((s - m) ** 2 for s in seeds) / (len(seeds) - 1))
                        L += [f"F = {f0:g}, {len(seeds)} runs (the deck and lattices displaced by {amp:g} d): "
                              f"ruptures {min(seeds)}-{max(seeds)}, mean {m:.0f}, standard deviation "
                              f"{sd:.0f} ({100 * sd / m:.1f}%).", ""]
    L += READING
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "section.md"), "w") as f:
        f.write("\n".join(L) + "\n")
    print("\n".join(L))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run")
    r.add_argument("--factors", type=float, nargs="+", default=[0.3, 0.2, 0.15, 0.1, 0.075, 0.05])
    r.add_argument("--d", type=float, default=2e-3, help="hole: disk diameter in m (deck default 1e-3)")
    r.add_argument("--Ld", type=int, default=22, help="panel: L/d")
    r.add_argument("--amplitude", type=float, default=1e-9, help="hole: the displacement of seeds > 0, in d")
    r.add_argument("--every", type=int, default=1, help="hole: fix brittle/break's check interval N (deck: 1)")
    r.add_argument("--transits", type=float, default=10, help="panel: loading time to the LEFM peak in wave transits")
    r.add_argument("--seeds", type=int, nargs="+", default=[0],
                   help="hole: 0 the deck as shipped, k > 0 the lattice displaced by 1e-9 d (seed k)")
    r.add_argument("--scenes", nargs="+", default=["hole", "panel"])
    r.add_argument("--timing", choices=["check", "crossing"], default="check",
                   help="fix brittle/break's timing: a bond breaks at the check, or at its crossing of K_IC")
    sub.add_parser("report")
    args = ap.parse_args()
    return cmd_run(args) if args.what == "run" else cmd_report(args)


if __name__ == "__main__":
    sys.exit(main())
