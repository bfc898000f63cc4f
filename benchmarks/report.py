#!/usr/bin/python3
"""REPORT.md and its figures from the stored sweep results (benchmarks/sweep.py).

    /usr/bin/python3 benchmarks/report.py [--results benchmarks/results/sweep] [--out REPORT.md]

Every number in the report comes from the JSON lines the decks wrote; the
rate-converged value of a case is 2 v(2T) - v(T) from its two runs.
"""
import argparse
import collections
import datetime
import json
import math
import os
import platform
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402
import numpy as np                 # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import references    # noqa: E402
import sweep    # noqa: E402

ROOT = sweep.ROOT
PANELS = ("mt", "dent")
NAMES = {"mt": "middle crack", "dent": "double edge notch", "beam": "pre-cracked beam",
         "biaxial": "biaxial plate"}


def rows_by_ld(rows, scene):
    """The scene's cases on the unrotated lattice, by L/d."""
    by_ld = collections.defaultdict(list)
    for r in rows:
        if r["scene"] == scene and r["phi"] == 0.0:
            by_ld[r["Ld"]].append(r)
    return by_ld


def cases_from(runs):
    """Group the runs by case; Richardson over the two rates."""
    by_case = collections.defaultdict(list)
    for r in runs.values():
        by_case[r["case"]].append(r)
    rows = []
    for key, rs in sorted(by_case.items()):
        rs.sort(key=lambda r: r["transits"])
        fast, slow = rs[0], rs[-1]
        two = len(rs) >= 2 and slow["transits"] == 2 * fast["transits"]
        value = 2 * slow["value"] - fast["value"] if two else slow["value"]
        firsts = [r.get("value_first", r.get("ratio_first", 0.0) * r["reference"]) for r in (fast, slow)]
        first = 2 * firsts[1] - firsts[0] if two else firsts[1]
        ref = slow["reference"]
        case = CASES.get(key)
        scene = slow.get("scene", key.split("-")[0])
        row = dict(case=key, scene=scene, Ld=int(slow["Ld"]), phi=float(slow.get("phi", 0)),
                   aL=slow.get("aL"), particles=slow.get("particles"), bonds=slow.get("bonds"),
                   steps=sum(r["steps"] for r in rs), ranks=slow.get("ranks", 1),
                   wall_s=sum(r["wall_s"] for r in rs),
                   peak_rss_mb=max((r["peak_rss_mb"] for r in rs if "peak_rss_mb" in r), default=None),
                   value_fast=fast["value"], value_slow=slow["value"], value=value,
                   extrapolated=two, reference=ref, error=value / ref - 1.0,
                   kink=slow.get("kink_deg", slow.get("kink")), first=first,
                   complete=two or (case is not None and len(case.rates) == 1),
                   energy_balance=slow.get("energy_balance"), runs=len(rs))
        row["exact"] = case.exact() if case else None
        # the exact model gives the first-rupture load; for the panels it is the
        # peak (unstable growth), for the beam the peak is a little higher
        compared = first / ref if row["scene"] == "beam" else value
        row["error_vs_exact"] = None if row["exact"] is None else compared / row["exact"] - 1.0
        rows.append(row)
    return rows


# the preset's cases by key: their rates and exact-model values
CASES = {c.key(): c for c in sweep.preset("full")}


def fit_order(lds, errs):
    """Slope of log|error| against log(L/d): |error| ~ (L/d)^-p."""
    pts = [(math.log(l), math.log(abs(e))) for l, e in zip(lds, errs) if e != 0.0]
    if len(pts) < 2:
        return None
    x, y = np.array(pts).T
    return -float(np.polyfit(x, y, 1)[0])


def machine():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {model}, {platform.system()} {platform.release()}"


def figure_panels(rows, path):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
    xs = np.linspace(0.12, 0.29, 60)
    for ax, scene in zip(axes, PANELS):
        ax.plot(xs, [references.lefm_panel(scene, x) for x in xs], "k-", lw=1.5, label="LEFM (MODEL 5.1)")
        for Ld in sorted({r["Ld"] for r in rows if r["scene"] == scene}):
            pts = sorted((r["aL"], r["value"]) for r in rows
                         if r["scene"] == scene and r["Ld"] == Ld and r["phi"] == 0.0)
            if pts:
                ax.plot(*zip(*pts), "o-", ms=4, label=f"L/d = {Ld}")
            rot = [(r["aL"], r["value"]) for r in rows if r["scene"] == scene and r["Ld"] == Ld
                   and r["phi"] != 0.0]
            if rot:
                ax.plot(*zip(*rot), "s", mfc="none", ms=7, label=f"L/d = {Ld}, lattice turned pi/6")
        ax.set_title(NAMES[scene])
        ax.set_xlabel("a/L")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(r"$\Sigma_{max}\sqrt{L}/K_{IC}$")
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure_convergence(rows, path):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    orders = {}
    for scene in PANELS + ("beam",):
        for aL in sorted({r["aL"] for r in rows if r["scene"] == scene}, key=lambda a: a or 0):
            pts = sorted((r["Ld"], r["error"]) for r in rows
                         if r["scene"] == scene and r["aL"] == aL and r["phi"] == 0.0)
            if len(pts) < 2:
                continue
            lds, errs = zip(*pts)
            p = fit_order(lds, errs)
            orders[(scene, aL)] = p
            label = f"{scene}" + (f" a/L={aL:.3f}" if aL else "") + (f": p = {p:.2f}" if p is not None else "")
            ax.loglog(lds, [abs(e) for e in errs], "o-", ms=4, label=label)
    ax.set_xlabel("L/d")
    ax.set_ylabel("|error| against LEFM")
    ax.grid(alpha=0.3, which="both")
    if orders:
        ax.legend(fontsize=6, ncol=2)
    ax.set_title("|error| ~ (L/d)^-p, fitted order p per series")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return orders


def static_by_ld(static, scene):
    """The quasi-static solver's lines of a scene, by L/d."""
    by_ld = collections.defaultdict(list)
    for r in static:
        if r["scene"] == scene:
            by_ld[r["Ld"]].append(r)
    return by_ld


def figure_cost(rows, path, static=()):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for scene in ("mt", "dent", "beam"):    # the biaxial plate is judged by its path
        by_ld = rows_by_ld(rows, scene)
        if not by_ld:
            continue
        pts = []
        for Ld, rs in sorted(by_ld.items()):
            wall = sum(r["wall_s"] for r in rs) / len(rs)
            err = max(abs(r["error"]) for r in rs)
            pts.append((wall, err, Ld))
        line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"{NAMES[scene]}, vs LEFM")
        for w, e, Ld in pts:
            ax.annotate(f"{Ld}", (w, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
        vs = [(sum(r["wall_s"] for r in rs) / len(rs),
               max(abs(r["error_vs_exact"]) for r in rs if r["error_vs_exact"] is not None))
              for Ld, rs in sorted(by_ld.items()) if any(r["error_vs_exact"] is not None for r in rs)]
        if vs:
            ax.loglog(*zip(*vs), "s--", mfc="none", color=line.get_color(),
                      label=f"{NAMES[scene]}, vs exact model")
        st = static_by_ld(static, scene)
        if st:
            sp = [(sum(r["wall_s"] for r in rs) / len(rs), max(abs(r["error"]) for r in rs))
                  for Ld, rs in sorted(st.items())]
            ax.loglog(*zip(*sp), "x:", color=line.get_color(),
                      label=f"{NAMES[scene]}, quasi-static solver, vs LEFM")
    ax.set_xlabel("wall time per case (s): dynamic, two rates; quasi-static, one solve")
    ax.set_ylabel("largest |error| over the scene's cases")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("cost of accuracy (labels: L/d)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figure_beam(rows, path, static=()):
    pts = sorted((r["Ld"], r["value"] / r["reference"]) for r in rows
                 if r["scene"] == "beam" and r["phi"] == 0.0)
    firsts = sorted((r["Ld"], r["first"] / r["reference"]) for r in rows
                    if r["scene"] == "beam" and r["phi"] == 0.0)
    if not pts:
        return False
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.plot(*zip(*pts), "o-", label="BRITTLE-DEM, peak (rate-extrapolated)")
    ax.plot(*zip(*firsts), "o:", label="BRITTLE-DEM, first rupture")
    own = sorted((r["Ld"], r["ratio"]) for r in static if r["scene"] == "beam")
    if own:
        ax.plot(*zip(*own), "s--", mfc="none", label="exact model, first rupture (quasi-static solver)")
    ex = sorted(references.EXACT_BEAM.items())
    ax.plot(*zip(*ex), "x", color="grey", label="MODEL 6 (its tips: lean away at L/d 22, 44)")
    ax.plot([22, 44, 88], [0.90, 0.95, 0.98], "^:", label="paper")
    ax.axhline(1.0, color="k", lw=1)
    ax.set_xscale("log", base=2)
    ax.set_xticks([22, 44, 88])
    ax.set_xticklabels(["22", "44", "88"])
    ax.set_xlabel("L/d")
    ax.set_ylabel(r"$P_{max}/(0.3710\,K_{IC}\sqrt{L})$")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def reading(rows):
    """Which L/d reaches 5, 2 and 1% against LEFM, and at what cost."""
    lines = []
    for scene in ("mt", "dent", "beam"):
        by_ld = rows_by_ld(rows, scene)
        if not by_ld:
            continue
        worst = {Ld: max(abs(r["error"]) for r in rs) for Ld, rs in by_ld.items()}
        cost = {Ld: sum(r["wall_s"] for r in rs) / len(rs) for Ld, rs in by_ld.items()}
        parts = []
        for tol in (0.05, 0.02, 0.01):
            ok = [Ld for Ld in sorted(worst) if worst[Ld] <= tol]
            if ok:
                parts.append(f"{100 * tol:.0f}%: L/d = {ok[0]} ({cost[ok[0]]:.0f} s per case)")
            else:
                parts.append(f"{100 * tol:.0f}%: not reached (best {100 * min(worst.values()):.1f}% "
                             f"at L/d = {min(worst, key=worst.get)})")
        full = max(len(rs) for rs in by_ld.values())
        trend = ", ".join(f"{Ld}: {100 * worst[Ld]:.1f}%" +
                          (f" ({len(by_ld[Ld])} of {full} cases)" if len(by_ld[Ld]) < full else "")
                          for Ld in sorted(worst))
        vs = {Ld: max(abs(r["error_vs_exact"]) for r in rs if r["error_vs_exact"] is not None)
              for Ld, rs in by_ld.items() if any(r["error_vs_exact"] is not None for r in rs)}
        exact = ("; against the exact model at most " +
                 ", ".join(f"{100 * vs[Ld]:.2f}% (L/d {Ld})" for Ld in sorted(vs))) if vs else ""
        lines.append(f"- **{NAMES[scene]}** (largest |error| against LEFM over its cases, by L/d: "
                     f"{trend}{exact}). " + "; ".join(parts) + ".")
    return lines


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def quasistatic_section(qs, every, static, results, rel):
    """The brittle/quasistatic lines: each case against LEFM, the Python
    solver and the dynamic runs, with its wall time beside theirs."""
    dyn = {r["case"]: r for r in every}
    py = {r["case"]: r for r in static}
    L = ["", "## Quasi-static command (brittle/quasistatic)", "",
         "The decks with `-var solver quasistatic` (`benchmarks/sweep.py run --preset full|large "
         "--solver quasistatic`): the exact quasi-static growth of the linear lattice inside "
         "LAMMPS, rupture by rupture, until the load falls below 30% of its peak (the panels, the "
         "beam) or the crack reaches the deck's stop. *value*: the panels' Sigma_max sqrt(L)/K_IC, "
         "the beam's P_max/sqrt(L), the biaxial plate's peak Sigma_y sqrt(L); *Python*: the "
         "independent solver (`static.jsonl`, first rupture); *dynamic*: the rate-extrapolated "
         "dynamic value (the beam: its first rupture). Wall time: the whole LAMMPS process, one "
         "rank; the dynamic one is the sum of its two runs.", "",
         "| case | particles | events | value | LEFM | error | Python | vs Python | dynamic | "
         "dynamic vs it | wall s | dynamic wall s | peak MB |", "|" + "---|" * 13]
    for r in sorted(qs, key=lambda r: (r["scene"], r.get("phi") or 0, r["Ld"], r.get("aL") or 0)):
        d, p = dyn.get(r["case"]), py.get(r["case"])
        beam = r["scene"] == "beam"
        value = r["value"]
        first = r.get("value_first", value) if not beam else r["ratio_first"] * r["reference"]
        vs_py = None if p is None else first / p["value"] - 1.0
        dv = None
        if d is not None and d["complete"]:
            dv = (d["first"] if beam else d["value"]) / (first if beam else value) - 1.0
        pct = lambda v: "-" if v is None else format(100 * v, "+.2f") + "%"    # noqa: E731
        L.append(f"| {r['case']} | {r['particles']} | {r['steps']} | {value:.4f} | {r['reference']:.4f} | "
                 f"{pct(r['error'])} | {'-' if p is None else format(p['value'], '.4f')} | {pct(vs_py)} | "
                 f"{'-' if d is None or not d['complete'] else format(d['first'] if beam else d['value'], '.4f')} | "
                 f"{pct(dv)} | {r['process_s']:.1f} | {'-' if d is None else format(d['wall_s'], '.0f')} | "
                 f"{fmt(r['peak_rss_mb'], '.0f')} |")
    L += ["", f"Raw lines: [`{os.path.relpath(results, ROOT)}/quasistatic.jsonl`]"
          f"({rel(os.path.join(results, 'quasistatic.jsonl'))})."]
    return L


def lattice_factor_section(qs):
    """The quasi-static cases with and without fix brittle/break's lattice
    factor, side by side, against LEFM (the beam: its first rupture)."""
    by_key = {r["key"]: r for r in qs}
    pairs = []
    for r in qs:
        factor = r.get("lattice_factor")
        if factor in (None, "none"):
            continue
        plain = by_key.get(r["key"].replace(f"-lattice_factor{factor}", ""))
        if plain:
            pairs.append((plain, r, factor))
    if not pairs:
        return []
    def err(r):
        if r["scene"] == "beam":
            return r["ratio_first"] - 1.0
        return r["error"]
    L = ["", "## Lattice factor", "",
         "The quasi-static cases with fix brittle/break's `lattice_factor` (K_tt / alpha >= K_IC, "
         "alpha(nu) from the boundary-layer problem: `benchmarks/lattice_factor.py`, "
         "`src/BRITTLE-DEM/brittle_lattice_factor.h`) beside the paper's criterion, against LEFM "
         "(the beam: its first rupture P/P_ref; `sweep.py run --solver quasistatic "
         "--lattice-factor auto`). With one bond type the factor scales every critical load by alpha "
         "and leaves the rupture sequence as it is.", "",
         "| case | LEFM | paper's criterion | error | with the factor | error |", "|---|---|---|---|---|---|"]
    for plain, withf, factor in sorted(pairs, key=lambda p: (p[0]["scene"], p[0].get("phi") or 0,
                                                               p[0]["Ld"], p[0].get("aL") or 0)):
        beam = plain["scene"] == "beam"
        v0 = plain["ratio_first"] if beam else plain["value"]
        v1 = withf["ratio_first"] if beam else withf["value"]
        ref = 1.0 if beam else plain["reference"]
        L.append(f"| {plain['case']} | {ref:.4f} | {v0:.4f} | {100 * err(plain):+.2f}% | {v1:.4f} | "
                 f"{100 * err(withf):+.2f}% |")
    return L


def write_report(rows, every, orders, figs, results, out, static=(), qs=()):
    rel = lambda p: os.path.relpath(p, os.path.dirname(out))    # noqa: E731
    L = ["# BRITTLE-DEM benchmark report: accuracy and its cost", "",
         f"Generated by `/usr/bin/python3 benchmarks/report.py` on {datetime.date.today()} from "
         f"`{os.path.relpath(results, ROOT)}/runs.jsonl` ({sum(r['runs'] for r in every)} runs, "
         f"{len(rows)} complete cases), measured by `benchmarks/sweep.py`.", "",
         f"Machine: {machine()}.", ""]
    done = {r["case"] for r in rows}
    missing = [c.key() for c in sweep.preset("full") if c.key() not in done]
    if missing:
        L += [f"**Incomplete:** {len(missing)} of the full preset's {len(sweep.preset('full'))} cases "
              f"have no rate-converged result yet (`benchmarks/sweep.py run --preset full` resumes "
              f"them): {', '.join(missing)}.", ""]
    L += [
         "Each case runs at two loading rates, T and 2T wave transits to the reference peak; the "
         "rate error is linear, so the value is the extrapolation 2 v(2T) - v(T). Errors are "
         "against LEFM (MODEL.md 5.1, 5.2); *vs exact* is against the exact quasi-static "
         "solution of the same lattice model (MODEL.md section 6), which the dynamic runs must "
         "reproduce. Wall time is the sum of the two runs.", ""]
    L += ["## Figures", ""]
    for title, f in figs:
        L += [f"**{title}**", "", f"![{title}]({rel(f)})", ""]
    L += ["## Reading", ""]
    L += reading(rows)
    if static:
        by_ld = collections.defaultdict(list)
        for r in static:
            by_ld[r["Ld"]].append(r["wall_s"])
        dyn = collections.defaultdict(list)
        for r in rows:
            if r["phi"] == 0.0 and r["scene"] in ("mt", "dent", "beam"):
                dyn[r["Ld"]].append(r["wall_s"])
        L.append("- **quasi-static solver** (the same model's exact solution, section below): "
                 + ", ".join(f"L/d {Ld}: at most {max(w):.1f} s per case"
                             + (f" against {sum(dyn[Ld]) / len(dyn[Ld]):.0f} s for the dynamic runs"
                                if dyn.get(Ld) else "")
                             for Ld, w in sorted(by_ld.items()))
                 + "; its error against LEFM is the dynamic runs' limit.")
    L += ["", "As L/d grows the criterion as written tends to a strength about 6% above LEFM "
          "(MODEL.md section 6: middle crack +3.7 to +4.3% at L/d = 88 and +5.0% at 176, double "
          "edge notch +6.8 to +7.3% at 88; the boundary-layer lattice factor alpha = 0.944), so "
          "the error against LEFM does not vanish: a fitted order describes the approach over "
          "the measured range, and the lattice correction of the criterion (MODEL.md section 6) "
          "is the way to 1%. The *vs exact* column is the error of the dynamic runs against the "
          "exact solution of the same model: loading rate and time integration.", ""]
    L += ["## Fitted convergence orders", "",
          "|error against LEFM| ~ (L/d)^-p, least squares over the L/d of each series "
          "(negative p: the error grows).", "", "| scene | a/L | p |", "|---|---|---|"]
    for (scene, aL), p in sorted(orders.items(), key=lambda kv: (kv[0][0], kv[0][1] or 0)):
        L.append(f"| {scene} | {fmt(aL, '.4f')} | {fmt(p, '.2f')} |")
    L += ["", "## Every case", "",
          "| case | particles | bonds | steps | ranks | wall s | peak MB | v(T) | v(2T) | value | "
          "LEFM | error | exact model | vs exact | kink deg |", "|" + "---|" * 15]
    for r in sorted(every, key=lambda r: (r["scene"], r["phi"], r["Ld"], r["aL"] or 0)):
        L.append(f"| {r['case']} | {r['particles']} | {r['bonds']} | {r['steps']} | {r['ranks']} | "
                 f"{r['wall_s']:.1f} | {fmt(r['peak_rss_mb'], '.0f')} | {r['value_fast']:.4f} | "
                 f"{r['value_slow']:.4f} | {r['value']:.4f} | {r['reference']:.4f} | "
                 f"{100 * r['error']:+.2f}% | {fmt(r['exact'], '.4f')} | "
                 f"{'-' if r['error_vs_exact'] is None else format(100 * r['error_vs_exact'], '+.2f') + '%'} | "
                 f"{fmt(r['kink'], '.1f')} |" + ("" if r["complete"] else " (one rate only: not extrapolated, left out of the figures)"))
    if static:
        dyn = {r["case"]: r for r in every}
        L += ["", "## Quasi-static solver", "",
              "The exact quasi-static solution of the same lattice model, without dynamics "
              "(`benchmarks/sweep.py run --preset full --solver static`, which runs "
              "`benchmarks/static_reference.py`: a sparse direct solve of the linear lattice and the "
              "package's own pair criterion; the first-rupture load, which is the panels' peak). It "
              "is what the dynamic runs converge to with the loading rate, so the error against LEFM "
              "is the same; *vs MODEL 6* compares it with MODEL.md section 6's independent solution, "
              "*dynamic vs it* the rate-extrapolated dynamic value (for the beam its first rupture) "
              "with it. Wall time: the whole solver process, one core.", "",
              "| case | particles | value | LEFM | error | MODEL 6 | vs MODEL 6 | dynamic vs it | "
              "wall s | dynamic wall s |", "|" + "---|" * 10]
        for r in sorted(static, key=lambda r: (r["scene"], r["Ld"], r.get("aL") or 0)):
            d = dyn.get(r["case"])
            case = CASES.get(r["case"])
            ex = case.exact() if case else None
            ratio = r["value"] / r["reference"]
            vs_ex = None if ex is None else (ratio if r["scene"] == "beam" else r["value"]) / ex - 1.0
            dv = None
            if d is not None and d["complete"]:
                dv = (d["first"] if r["scene"] == "beam" else d["value"]) / r["value"] - 1.0
            L.append(f"| {r['case']} | {r['particles']} | {r['value']:.4f} | {r['reference']:.4f} | "
                     f"{100 * r['error']:+.2f}% | {fmt(ex, '.4f')} | "
                     f"{'-' if vs_ex is None else format(100 * vs_ex, '+.2f') + '%'} | "
                     f"{'-' if dv is None else format(100 * dv, '+.2f') + '%'} | {r['wall_s']:.1f} | "
                     f"{'-' if d is None else format(d['wall_s'], '.0f')} |")
        L += ["", "Raw lines: "
              f"[`{os.path.relpath(results, ROOT)}/static.jsonl`]({rel(os.path.join(results, 'static.jsonl'))})."]
    if qs:
        plain = [r for r in qs if r.get("lattice_factor") in (None, "none")]
        L += quasistatic_section(plain, every, static, results, rel)
        L += lattice_factor_section(qs)
    # sections that other studies write: benchmarks/lefm_limit.py report, orientation.py report, fe_growth.py,
    # kink_functions.py, hole_facets.py,
    # kinked_tips.py, hole_nucleation.py, track_dynamics.py report, timestep_convergence.py report, check_skip.py
    for study in ("lefm_limit", "orientation", "fe_growth", "kink_functions", "lattice_path", "kinked_tips", "hole_facets",
                  "hole_nucleation", "track_dynamics", "timestep", "check_skip"):
        path = os.path.join(ROOT, "benchmarks", "results", study, "section.md")
        if os.path.exists(path):
            with open(path) as f:
                L += f.read().rstrip("\n").split("\n")
    L += ["", "Raw runs, with the command line of each: "
          f"[`{os.path.relpath(results, ROOT)}/runs.jsonl`]({rel(os.path.join(results, 'runs.jsonl'))}).", ""]
    with open(out, "w") as f:
        f.write("\n".join(L))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default=sweep.RESULTS)
    ap.add_argument("--out", default=os.path.join(ROOT, "REPORT.md"))
    args = ap.parse_args()
    results = os.path.abspath(args.results)
    runs = sweep.load_runs(os.path.join(results, "runs.jsonl"))
    if not runs:
        print(f"no runs in {results}", file=sys.stderr)
        return 1
    every = cases_from(runs)
    rows = [r for r in every if r["complete"]]    # every rate the case asks for has run
    figdir = os.path.join(results, "figures")
    os.makedirs(figdir, exist_ok=True)
    figs = []
    f = os.path.join(figdir, "panels.png")
    figure_panels(rows, f)
    figs.append(("Sigma_max sqrt(L)/K_IC against a/L (cf. Fig. 13 of the paper)", f))
    f = os.path.join(figdir, "convergence.png")
    orders = figure_convergence(rows, f)
    figs.append(("|error| against L/d", f))
    static = list(sweep.load_runs(os.path.join(results, "static.jsonl")).values())
    f = os.path.join(figdir, "cost.png")
    figure_cost(rows, f, static)
    figs.append(("|error| against wall time", f))
    f = os.path.join(figdir, "beam.png")
    if figure_beam(rows, f, static):
        figs.append(("Beam P_max/P_ref against L/d", f))
    with open(os.path.join(results, "cases.jsonl"), "w") as fc:
        for r in rows:
            fc.write(json.dumps(r) + "\n")
    qs = list(sweep.load_runs(os.path.join(results, "quasistatic.jsonl")).values())
    write_report(rows, every, orders, figs, results, os.path.abspath(args.out), static, qs)
    print(f"{len(rows)} cases -> {os.path.relpath(os.path.abspath(args.out), ROOT)}, figures in "
          f"{os.path.relpath(figdir, ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
