#!/usr/bin/python3
"""Exact quasi-static references of the benchmark scenes (MODEL.md section 6).

Builds a scene with the conventions of its deck, solves the linear lattice
exactly (python/brittle_static.py: sparse direct solve, the package's own
pair criterion) and grows the crack rupture by rupture. What the dynamic
decks must reproduce when loaded slowly enough, without their dynamics.

    /usr/bin/python3 benchmarks/static_reference.py panel --kind mt --aL 3/22 --Ld 11
    /usr/bin/python3 benchmarks/static_reference.py biaxial --Ld 88 --ruptures 40 --out /tmp/bx

panel prints Sigma_max sqrt(L)/K_IC at the first rupture (growth from the
pre-crack is unstable, so that is the peak; MODEL.md 6's table); biaxial
prints the kink over 0.05 L at both tips (python/crack_path.py's measure),
and writes the rupture file, readable by crack_path.py, to --out.

    /usr/bin/python3 benchmarks/static_reference.py kfield --R 40 --phi PI/6 --ruptures 60

kfield puts in.beam's crack tip in a disk of radius R held at the LEFM field
of K_I = 1 and K_II = --ratio (default the beam's 0.529) and prints the kink
over 0.1, 0.2 and 0.3 R: the criterion's kink on the lattice, without the beam.
"""
import argparse
import json
import math
import os
import resource
import sys
import time
from fractions import Fraction

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
import brittle_static as bs  # noqa: E402
import crack_path  # noqa: E402
import references  # noqa: E402

KN = 1.0e4
NU = 1.0 / 7.0
KT = KN * (1.0 - 3.0 * NU) / (1.0 + NU)     # MODEL.md 1: kt/kn = 0.5 at nu = 1/7
E = KN * math.sqrt(3.0) * (1.0 - NU)         # plane stress, h = d = 1
ROW = math.sqrt(3.0) / 2.0


def hex_rows(nx, ny, odd_rows_full=True):
    """x = i + (j mod 2)/2, y = j sqrt3/2 (d = 1)."""
    pts = []
    for j in range(ny):
        n = nx if (j % 2 == 0 or odd_rows_full) else nx - 1
        pts += [(i + 0.5 * (j % 2), j * ROW) for i in range(n)]
    return np.array(pts)


def cut(lat, solver, p1, p2):
    """Remove the bonds crossing the segment p1-p2 (brittle/crack's rule)."""
    x = lat.x
    hit = crack_path._crosses(x[lat.bonds[:, 0]], x[lat.bonds[:, 1]], p1, p2)
    solver.alive &= ~hit
    return int(hit.sum())


def dofs(idx, comp):
    return 3 * np.asarray(idx, int) + comp


# ---------------------------------------------------------------- panels
def panel(kind, aL, Ld, ruptures=1):
    """MODEL.md 6's panel: returns Sigma_max sqrt(L)/K_IC, the first rupture and the
    number of bonds cut; panel.records holds every rupture grown (ruptures of them)."""
    L = Ld
    ny = round(3 * L / ROW) + 1
    x = hex_rows(Ld, ny)
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    y = x[:, 1]
    bot = np.flatnonzero(y < 0.3 * ROW)
    top = np.flatnonzero(y > (ny - 1 - 0.3) * ROW)
    fixed = np.concatenate([dofs(bot, 1), dofs(top, 1), dofs(bot[:1], 0)])
    values = np.concatenate([np.zeros(len(bot)), np.ones(len(top)), [0.0]])
    s = bs.Solver(lat, KN, KT, fixed, values)
    jc = ny // 2
    ycut = (jc + 0.5) * ROW
    xm = 0.5 * (x[:, 0].min() + x[:, 0].max())
    mid = 0.5 * (x[lat.bonds[:, 0]] + x[lat.bonds[:, 1]])
    across = (np.abs(mid[:, 1] - ycut) < 0.25 * ROW)
    a = aL * L
    if kind == "mt":
        gone = across & (np.abs(mid[:, 0] - xm) < a)
    else:
        gone = across & (((mid[:, 0] - (x[:, 0].min() - 0.5)) < a) | (((x[:, 0].max() + 0.5) - mid[:, 0]) < a))
    s.alive &= ~gone
    ntop = len(top)
    rec = bs.grow(s, bs.Criterion(1.0, 1.0, E, NU), np.ones(len(x), bool), ruptures,
                  reaction=lambda f: f[dofs(top, 1)].sum() / ntop)
    panel.size = (len(x), len(lat.bonds))
    panel.records = rec
    return rec[0]["load"] * math.sqrt(L), rec[0], int(gone.sum())


# ---------------------------------------------------------------- biaxial
def biaxial(Ld, alpha_deg=60.0, aL=0.41, Sratio=None, shift=True):
    """in.biaxial's plate, walls and crack. Returns (solver, lattice, evaluated,
    reaction, tips, info)."""
    L = Ld
    ny = round(L / ROW) + 1
    x = hex_rows(Ld, ny)
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    xmin, xmax = x[:, 0].min(), x[:, 0].max()
    ymin, ymax = x[:, 1].min(), x[:, 1].max()
    xm, ym = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax)
    al = math.radians(alpha_deg)
    R = -math.tan(al) ** 2 if Sratio is None else Sratio
    exey = (R - NU) / (1.0 - NU * R)
    bot = np.flatnonzero(x[:, 1] <= ymin + 0.3)
    top = np.flatnonzero(x[:, 1] >= ymax - 0.3)
    left = np.flatnonzero(x[:, 0] <= xmin + 0.8)
    right = np.flatnonzero(x[:, 0] >= xmax - 0.8)
    yw = np.concatenate([bot, top])
    xw = np.concatenate([left, right])
    fixed = np.concatenate([dofs(yw, 1), dofs(xw, 0)])
    values = np.concatenate([x[yw, 1] - ym, exey * (x[xw, 0] - xm)])
    s = bs.Solver(lat, KN, KT, fixed, values)
    tx, ty = math.sin(al), math.cos(al)
    nx_, ny_ = -ty, tx
    cn = nx_ * xm + ny_ * ym
    cshift = ((lround(2.0 * cn - 0.5 + 1e-6) + 0.5) / 2.0 - cn) if shift else 0.0    # as in.biaxial's
    cx, cy = xm + cshift * nx_, ym + cshift * ny_
    a = aL * L
    p1 = (cx - 0.5 * a * tx, cy - 0.5 * a * ty)
    p2 = (cx + 0.5 * a * tx, cy + 0.5 * a * ty)
    ncut = cut(lat, s, p1, p2)
    inner = ((x[:, 0] >= xmin + 2) & (x[:, 0] <= xmax - 2)
             & (x[:, 1] >= ymin + 2) & (x[:, 1] <= ymax - 2))
    W = len(bot)
    tips = [(p2[0], p2[1], 90.0 - alpha_deg), (p1[0], p1[1], 270.0 - alpha_deg)]
    info = dict(disks=len(x), cut=ncut, crack=[p1, p2], Sratio=R, strain_ratio=exey)
    return s, lat, inner, (lambda f: f[dofs(top, 1)].sum() / W), tips, info


def write_path(out, recs, title):
    """Write the ruptures to out/ruptures_static.txt (python/crack_path.py's format)
    and return them as crack_path reads them."""
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "ruptures_static.txt")
    bs.write_ruptures(path, recs, title=title)
    return crack_path.read_ruptures(path)


def path_of(out, recs, title, tips, radius, **kw):
    """write_path(), then crack_path.analyse() of the ruptures at the tips."""
    return crack_path.analyse(write_path(out, recs, title), tips, radius, **kw)


def save_json(out, result):
    with open(os.path.join(out, "static.json"), "w") as fh:
        json.dump(result, fh, indent=1)


def run_biaxial(args):
    s, lat, inner, reaction, tips, info = biaxial(args.Ld, args.alpha, args.aL, shift=not args.noshift)
    print(f"biaxial static: L/d {args.Ld} alpha {args.alpha} a/L {args.aL}: {info['disks']} disks, "
          f"{info['cut']} bonds cut, crack ({info['crack'][0][0]:.3f}, {info['crack'][0][1]:.3f})-"
          f"({info['crack'][1][0]:.3f}, {info['crack'][1][1]:.3f})")
    L = args.Ld

    def show(r):
        print(f"  rupture at ({r['xmid']:.3f}, {r['ymid']:.3f}), Sigma_y sqrt(L) = {r['load'] * math.sqrt(L):.5f}",
              flush=True)
    recs = bs.grow(s, bs.Criterion(1.0, 1.0, E, NU), inner, args.ruptures, reaction=reaction,
                   on_rupture=show if args.verbose else None)
    res = path_of(args.out, recs, "biaxial static", tips, 0.05 * L, annulus=(0.05 * L, 0.15 * L))
    loads = [rec["load"] * math.sqrt(L) for rec in recs]
    out = dict(scene="biaxial_static", Ld=L, alpha=args.alpha, aL=args.aL, shift=not args.noshift,
               ruptures=len(recs), first=loads[0], peak_first_n=max(loads),
               kink1_deg=res[0]["kink_deg"], kink2_deg=res[1]["kink_deg"],
               kink1_ahead_deg=res[0]["kink_ahead_deg"], kink2_ahead_deg=res[1]["kink_ahead_deg"],
               kink1_unit_deg=res[0]["kink_unit_mean_deg"], kink2_unit_deg=res[1]["kink_unit_mean_deg"],
               dir_annulus_x1_deg=res[0].get("dir_annulus_from_x_deg"),
               dir_annulus_x2_deg=res[1].get("dir_annulus_from_x_deg"))
    print(f"biaxial static: first rupture Sigma_y sqrt(L)/K_IC = {loads[0]:.5f}; "
          f"kink over 0.05 L {out['kink1_deg']} / {out['kink2_deg']} deg (upper / lower tip; exact model "
          f"-74.8 / -71.9 in magnitude, MTS -70.53); from the ruptures ahead of the tips only "
          f"{out['kink1_ahead_deg']} / {out['kink2_ahead_deg']}")
    save_json(args.out, out)
    return out


# ---------------------------------------------------------------- beam
def lround(v):
    """LAMMPS's round(): halves away from zero (for v >= 0)."""
    return math.floor(v + 0.5)


def beam_lattice(L, rot):
    """in.beam's disks: phi = 0 rows (x = i + (j mod 2)/2) or phi = pi/6 columns
    (x = k sqrt3/2, y = m + (k mod 2)/2), x in [-0.1 L, 2.1 L], over the same height."""
    ny = lround(L / ROW) + 1
    hc = (ny - 1) * ROW
    pts = []
    if not rot:
        for j in range(ny):
            off = 0.5 * (j % 2)
            i0, i1 = math.ceil(-0.1 * L - 1e-6 - off), math.floor(2.1 * L + 1e-6 - off)
            pts += [(i + off, j * ROW) for i in range(i0, i1 + 1)]
    else:
        for k in range(math.ceil((-0.1 * L - 1e-6) / ROW), math.floor((2.1 * L + 1e-6) / ROW) + 1):
            off = 0.5 * (k % 2)
            pts += [(k * ROW, m + off) for m in range(-1, int(hc) + 2) if -0.25 <= m + off <= hc + 0.25]
    return np.array(pts), ny


def beam_tip(L, rot, tip, lean):
    """in.beam's crack line x_c and tip height: the tip is the same lattice
    configuration at every L/d (tip gap|row, lean load|away; see the deck)."""
    want = 0.25 if lean == "load" else 0.75
    if rot:
        off = 0.5 * (lround(0.3 * L / ROW - 0.5) % 2)
        xc = (lround(0.3 * L / ROW - 0.5) + 0.5) * ROW
        s6 = 0.25 + want
        return xc, math.ceil(0.5 * L - off - s6 - 0.5) + off + s6
    xc0 = math.floor(0.6 * L) / 2.0 + 0.25
    q = math.sqrt(3.0) / 4.0
    if tip == "gap":
        nlast = 2 * lround((0.5 * L / q - 1.5) / 2) + 1
    else:
        nlast = 2 * lround((0.5 * L / q - 0.5) / 2)
    # the tip's row-gap bond, from row nlast // 2 up, rises towards +x (the load) where
    # x_c - (that row's offset) = 1/4 mod 1; otherwise x_c moves by d/2 towards 0.3 L
    xg = xc0 - 0.5 * ((nlast // 2) % 2)
    xc = xc0 + (0.5 - (0.3 * L < xc0)) * (abs(xg - math.floor(xg) - want) > 0.1)
    return xc, (nlast + 0.5) * q


def rotated(phi):
    """The decks' phi argument: True for PI/6, False for 0."""
    return phi.upper() in ("PI/6", "0.523599")


def beam(Ld, tip="gap", lean="load", rot=False):
    """in.beam's beam (phi = 0 or, rot, pi/6). Returns (solver, lattice, evaluated,
    reaction, tip, info); the load is P per unit load-point displacement."""
    L = Ld
    x, ny = beam_lattice(L, rot)
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    ymin, ymax = x[:, 1].min(), x[:, 1].max()
    colw, band = (ROW, 0.8) if rot else (1.0, 0.3)
    offt = 0.0 if rot else ((ny - 1) % 2) * 0.5
    xs1, xs2 = 0.0, lround(2.0 * L / colw) * colw
    xP = (lround(0.75 * L / colw) * colw) if rot else (lround(0.75 * L - offt) + offt)
    xc, ytip = beam_tip(L, rot, tip, lean)
    bottom, topb = x[:, 1] <= ymin + band, x[:, 1] >= ymax - band
    sup1 = np.flatnonzero(bottom & (np.abs(x[:, 0] - xs1) <= 1.2 * colw))
    sup2 = np.flatnonzero(bottom & (np.abs(x[:, 0] - xs2) <= 1.2 * colw))
    pin = np.flatnonzero(bottom & (np.abs(x[:, 0] - xs1) <= 0.1))
    load = np.flatnonzero(topb & (np.abs(x[:, 0] - xP) <= 1.2 * colw))
    assert (len(sup1), len(sup2), len(load), len(pin)) == (3, 3, 3, 1)
    sup = np.concatenate([sup1, sup2])
    fixed = np.concatenate([dofs(sup, 1), dofs(pin, 0), dofs(load, 1)])
    values = np.concatenate([np.zeros(len(sup) + 1), -np.ones(len(load))])
    s = bs.Solver(lat, KN, KT, fixed, values)
    ncut = cut(lat, s, (xc, -5.0), (xc, ytip))
    rex = 2.0 * L / 11.0
    near = np.zeros(len(x), bool)
    for cx, grp in ((xs1, sup1), (xs2, sup2), (xP, load)):
        near |= np.hypot(x[:, 0] - cx, x[:, 1] - x[grp, 1].mean()) <= rex
    vr = (xs2 - xP) / (xs2 - xs1)
    info = dict(disks=len(x), cut=ncut, xc=xc, ytip=ytip, Pref=math.sqrt(L) * references.beam_mts()[0],
                Pref_built=math.sqrt(L) * references.beam_mts((xc - xs1) * vr / L, vr)[0])
    return s, lat, ~near, (lambda f: -f[dofs(load, 1)].sum()), (xc, ytip, 90.0), info


def run_beam(args):
    rot = rotated(args.phi)
    s, lat, crit, reaction, tip, info = beam(args.Ld, args.tip, args.lean, rot)
    L = args.Ld
    recs = bs.grow(s, bs.Criterion(1.0, 1.0, E, NU), crit, args.ruptures, reaction=reaction)
    ratios = [r["load"] / info["Pref"] for r in recs]
    built = recs[0]["load"] / info["Pref_built"]
    res = path_of(args.out, recs, "beam static", [tip], 0.15 * L)
    reach = res[0]["reach"]
    phi = math.pi / 6 if rot else 0.0
    out = dict(scene="beam_static", Ld=L, phi=round(phi, 6), tip=args.tip, lean=args.lean,
               xc=info["xc"], ytip=info["ytip"], ruptures=len(recs), first=ratios[0], first_built=built,
               peak=max(ratios), kink_deg=res[0]["kink_deg"], kink_ahead_deg=res[0]["kink_ahead_deg"],
               kink_unit_deg=res[0]["kink_unit_mean_deg"], reach=reach)
    print(f"beam static: L/d {L} phi {phi:.4f}: {info['disks']} disks, {info['cut']} bonds cut, tip "
          f"({info['xc']:.4f}, {info['ytip']:.4f}); P_first/P_ref = {ratios[0]:.5f} (MODEL.md 6, phi 0: "
          f"1.098, 1.057, 1.084 at L/d 22, 44, 88), {built:.5f} against the reference of the built crack "
          f"and load positions; largest over {len(recs)} ruptures {max(ratios):.5f}; kink over 0.15 L "
          f"{out['kink_deg']} deg (exact model, phi 0: 38.7 at 44, 35.3 at 88; MTS 41.4), crack reach {reach:.2f}")
    save_json(args.out, out)
    result_line(args, dict(scene="beam", Ld=L, phi=round(phi, 6), particles=info["disks"], bonds=len(lat.bonds),
                           value=ratios[0] * info["Pref"] / math.sqrt(L),
                           reference=info["Pref"] / math.sqrt(L), ratio=ratios[0], ratio_built=built,
                           kink_deg=out["kink_deg"] if reach >= 0.15 * L else None,    # the path must span 0.15 L
                           ruptures=len(recs), tip=args.tip, lean=args.lean))
    return out


# ---------------------------------------------------------------- K field
def lefm_displacement(x1, x2, kI, kII):
    """Williams's near-tip displacements (plane stress) in the crack frame:
    axis x1 ahead of the tip, faces at theta = +-pi."""
    mu = E / (2.0 * (1.0 + NU))
    kappa = (3.0 - NU) / (1.0 + NU)
    r, th = np.hypot(x1, x2), np.arctan2(x2, x1)
    c, s, f = np.cos(th / 2), np.sin(th / 2), np.sqrt(r / (2.0 * math.pi)) / (2.0 * mu)
    u1 = f * (kI * c * (kappa - 1 + 2 * s * s) + kII * s * (kappa + 1 + 2 * c * c))
    u2 = f * (kI * s * (kappa + 1 - 2 * c * c) - kII * c * (kappa - 1 - 2 * s * s))
    return u1, u2


def kfield(R, kI, kII, tip="gap", lean="load", rot=False, ring=2.0):
    """A disk of radius R of in.beam's lattice around in.beam's crack tip (the same
    tip configuration), its outer ring (depth `ring`) held at the LEFM field of
    K_I, K_II, the crack axis +y as in the beam: the beam's crack tip without
    the beam. Pairs within 2 ring depths of the ring are not evaluated. The
    load factor scales K_I and K_II."""
    Lb = math.ceil(R / 0.38) + 2
    xall, _ = beam_lattice(Lb, rot)
    xc, ytip = beam_tip(Lb, rot, tip, lean)
    v = xall - np.array([xc, ytip])
    x = xall[np.hypot(v[:, 0], v[:, 1]) <= R]
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    x1, x2 = x[:, 1] - ytip, -(x[:, 0] - xc)        # crack frame: e1 = +y, e2 = -x
    rr = np.hypot(x1, x2)
    held = np.flatnonzero(rr > R - ring)
    u1, u2 = lefm_displacement(x1[held], x2[held], kI, kII)
    fixed = np.concatenate([dofs(held, 0), dofs(held, 1)])
    values = np.concatenate([-u2, u1])               # global u = u1 e1 + u2 e2
    s = bs.Solver(lat, KN, KT, fixed, values)
    ncut = cut(lat, s, (xc, ytip - 2.0 * R), (xc, ytip))
    return s, lat, rr <= R - 3.0 * ring, (xc, ytip, 90.0), dict(disks=len(x), cut=ncut, xc=xc, ytip=ytip)


def run_kfield(args):
    rot = rotated(args.phi)
    ratio = args.ratio
    if ratio is None:                                # the beam's nominal K_II/K_I (MODEL.md 5.2)
        kI, kII = references.beam_k()
        ratio = kII / kI
    s, lat, crit, tip, info = kfield(args.R, 1.0, ratio, args.tip, args.lean, rot)
    recs = bs.grow(s, bs.Criterion(1.0, 1.0, E, NU), crit, args.ruptures)
    th0, ktt_mts = references.mts(1.0, ratio)
    _, _, plane = references.max_principal(1.0, ratio)
    alpha = 1.0 / (recs[0]["factor"] * ktt_mts)     # K_tt of the lattice over the MTS K_tt
    ruptures = write_path(args.out, recs, "kfield static")
    kinks = {}
    for frac in (0.1, 0.2, 0.3):
        res = crack_path.analyse(ruptures, [tip], frac * args.R)
        kinks[frac] = res[0]["kink_deg"]
    reach = res[0]["reach"]
    phi = math.pi / 6 if rot else 0.0
    out = dict(scene="kfield_static", R=args.R, phi=round(phi, 6), tip=args.tip, lean=args.lean,
               ratio=ratio, mts_kink_deg=round(math.degrees(th0), 3),
               max_principal_plane_deg=round(plane, 3), ruptures=len(recs),
               first_KI=recs[0]["factor"], alpha=alpha, kinks_deg=kinks, reach=reach,
               disks=info["disks"], loads_KI=[r["factor"] for r in recs])
    print(f"kfield static: R {args.R} phi {phi:.4f} (in.beam's lattice), tip {args.tip}, lean {args.lean}, "
          f"K_II/K_I {ratio:.4f}: {info['disks']} disks; first rupture at K_I = {recs[0]['factor']:.5f} K_IC "
          f"(lattice K_tt / MTS K_tt = {alpha:.4f}); kink over 0.1, 0.2, 0.3 R: "
          + ", ".join(f"{k:.2f}" if k is not None else "-" for k in kinks.values())
          + f" deg (MTS {math.degrees(th0):.2f}; the plane normal to the largest near-tip principal stress "
          f"{plane:.2f}); crack reach {reach:.2f}")
    save_json(args.out, out)
    return out


def result_line(args, line):
    """Append the result as the decks' JSON line (brittle/result), with solver
    static, the wall time and the peak memory of this process."""
    if not getattr(args, "result", None):
        return
    line.update(solver="static", steps=0, ranks=1, transits=0,
                wall_s=round(time.time() - START, 3),
                peak_rss_mb=round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1),
                error=line["value"] / line["reference"] - 1.0)
    with open(args.result, "a") as fh:
        fh.write(json.dumps(line) + "\n")


START = time.time()


def main_parser():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="scene", required=True)
    p = sub.add_parser("panel")
    p.add_argument("--result", help="append the JSON result line to this file")
    p.add_argument("--kind", choices=("mt", "dent"), default="mt")
    p.add_argument("--aL", default="3/22")
    p.add_argument("--Ld", type=int, default=11)
    b = sub.add_parser("biaxial")
    b.add_argument("--Ld", type=int, default=44)
    b.add_argument("--alpha", type=float, default=60.0)
    b.add_argument("--aL", type=float, default=0.41)
    b.add_argument("--ruptures", type=int, default=30)
    b.add_argument("--noshift", action="store_true", help="crack centred on the plate, not between lattice lines")
    b.add_argument("--out", default=".")
    b.add_argument("--verbose", action="store_true")
    m = sub.add_parser("beam")
    m.add_argument("--result", help="append the JSON result line to this file")
    m.add_argument("--Ld", type=int, default=22)
    m.add_argument("--ruptures", type=int, default=1)
    k = sub.add_parser("kfield", help="in.beam's crack tip in a disk of radius R held at the LEFM field")
    k.add_argument("--R", type=int, default=40)
    k.add_argument("--ratio", type=float, default=None, help="K_II/K_I (default: the beam's, 0.529)")
    k.add_argument("--ruptures", type=int, default=30)
    for q in (m, k):        # in.beam's crack tip, both scenes
        q.add_argument("--tip", choices=("gap", "row"), default="gap", help="as in.beam's tip")
        q.add_argument("--lean", choices=("load", "away"), default="load", help="as in.beam's lean")
        q.add_argument("--phi", default="0", help="0 or PI/6, as in.beam's phi (crack axis +y)")
        q.add_argument("--out", default=".")
    return ap


def main(argv=None):
    args = main_parser().parse_args(argv)
    if args.scene == "panel":
        x = float(Fraction(args.aL))
        v, rec, ncut = panel(args.kind, x, args.Ld)
        print(f"panel static: {args.kind.upper()} {args.aL} L/d {args.Ld}: {ncut} bonds cut, "
              f"Sigma_max sqrt(L)/K_IC = {v:.5f} (first rupture at ({rec['xmid']:.3f}, {rec['ymid']:.3f}))")
        result_line(args, dict(scene=args.kind, Ld=args.Ld, phi=0, aL=x, particles=panel.size[0],
                               bonds=panel.size[1], value=v,
                               reference=references.lefm_panel(args.kind, x)))
    elif args.scene == "beam":
        run_beam(args)
    elif args.scene == "kfield":
        run_kfield(args)
    else:
        run_biaxial(args)


if __name__ == "__main__":
    main()
