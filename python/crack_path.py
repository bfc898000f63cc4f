#!/usr/bin/python3
"""Crack paths from the rupture records of fix brittle/break.

The rupture file (fix brittle/break ... file NAME) has one line per rupture:

    step id1 id2 xm ym K_tt K_tt/K_IC disk other

(xm, ym: the bond midpoint at the time of rupture). A pre-crack has one or
more tips, each given as (x, y, axis): the tip point and the direction the
crack points to there (degrees from +x; the beam's edge crack rising from
the bottom face has axis 90).

Measures, per tip, from the ruptures assigned to it (the nearest tip):

- kink angle: the direction of the mean vector from the tip to the rupture
  midpoints within `radius` of the tip (all of them, as MODEL.md 6's exact
  solution measures it: under mode II the tip's damage also spreads
  sideways), measured from the axis, in degrees, counter-clockwise
  positive (the sign convention of the MTS formula of MODEL.md section 4:
  the beam's crack turning towards the load, +x, is negative); also given
  from the midpoints ahead of the tip only ((p - tip).axis > 0);
- direction over an annulus r1 < |p - tip| <= r2: the principal axis of the
  midpoints there, oriented away from the tip; given both from the crack
  axis and from the +x axis (to show a path turning towards the horizontal);
- the path as a polyline: the tip, then the mean midpoint of each band of
  distance from the tip (`bin` wide), of the midpoints ahead of the tip;
- crack length against load: after each rupture, the largest distance from
  the tip of the ruptures so far, joined on step with a load time series.

The load time series (fix print in the decks) is a text file whose first
line ends with ": name name ..." naming the columns, the first being
`step`; the load at a rupture is the series value at the last series step
at or before the rupture's step.

As a module:

    import crack_path as cp
    r = cp.read_ruptures("ruptures.txt")
    res = cp.analyse(r, [(13.25, 21.6, 90.0)], radius=6.6)
    res[0]["kink_deg"]

As a command:

    crack_path.py ruptures.txt --tip 13.25 21.6 90 --radius 6.6 \
        --series series.txt --json out.json --png path.png --atoms lattice.dump
"""
import argparse
import json
import math
import sys

import numpy as np

RUPTURE_COLUMNS = ("step", "id1", "id2", "x", "y", "K", "ratio", "disk", "other")


def read_ruptures(path):
    """The rupture records as a dict of numpy arrays (keys RUPTURE_COLUMNS)."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            rows.append([float(v) for v in line.split()[:9]])
    a = np.array(rows, dtype=float).reshape(-1, 9)
    out = {k: a[:, i] for i, k in enumerate(RUPTURE_COLUMNS)}
    for k in ("step", "id1", "id2", "disk", "other"):
        out[k] = out[k].astype(np.int64)
    return out


def read_series(path):
    """A load time series: dict of numpy arrays named by the header line."""
    names = None
    rows = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if names is None and ":" in s:
                    names = s.rsplit(":", 1)[1].split()
                continue
            rows.append([float(v) for v in s.split()])
    a = np.array(rows, dtype=float)
    if a.ndim == 1:
        a = a.reshape(-1, len(names) if names else 1)
    if names is None or len(names) != a.shape[1]:
        names = ["step"] + [f"c{i}" for i in range(1, a.shape[1])]
    out = {n: a[:, i] for i, n in enumerate(names)}
    out["step"] = out["step"].astype(np.int64)
    return out


def _unit(deg):
    return np.array([math.cos(math.radians(deg)), math.sin(math.radians(deg))])


def signed_angle(axis, v):
    """Angle from the unit vector axis to v, degrees, counter-clockwise positive."""
    return math.degrees(math.atan2(axis[0] * v[1] - axis[1] * v[0], axis[0] * v[0] + axis[1] * v[1]))


def polyline_distance(points, line):
    """Distance of each point from the polyline, and the arc length along it of its nearest point."""
    points, line = np.asarray(points, float), np.asarray(line, float)
    best, arc, s0 = np.full(len(points), np.inf), np.zeros(len(points)), 0.0
    for p0, p1 in zip(line[:-1], line[1:]):
        d = p1 - p0
        ln = math.hypot(d[0], d[1])
        t = np.clip(((points - p0) @ d) / (ln * ln), 0.0, 1.0)
        dist = np.hypot(*(points - p0 - t[:, None] * d[None, :]).T)
        closer = dist < best
        best[closer], arc[closer] = dist[closer], s0 + t[closer] * ln
        s0 += ln
    return best, arc


def assign(r, tips):
    """Index of the nearest tip for every rupture."""
    p = np.column_stack([r["x"], r["y"]])
    d = np.stack([np.hypot(p[:, 0] - t[0], p[:, 1] - t[1]) for t in tips], axis=1)
    return np.argmin(d, axis=1)


def kink(points, tip, axis_deg, radius, ahead_only=False):
    """Kink angle (deg, CCW from the axis) of the mean vector tip -> points within radius
    (only those ahead of the tip if ahead_only)."""
    ax = _unit(axis_deg)
    v = points - np.asarray(tip[:2])
    dist = np.hypot(v[:, 0], v[:, 1])
    sel = (dist <= radius) & ((v @ ax > 0.0) if ahead_only else True)
    if not np.any(sel):
        return None, 0
    m = v[sel].mean(axis=0)
    return signed_angle(ax, m), int(sel.sum())


def kink_of_unit_vectors(points, tip, axis_deg, radius, ahead_only=False):
    """The same, from the mean of the unit vectors tip -> points (the circular
    mean of their directions), which weighs near and far ruptures alike."""
    ax = _unit(axis_deg)
    v = points - np.asarray(tip[:2])
    dist = np.hypot(v[:, 0], v[:, 1])
    sel = (dist <= radius) & ((v @ ax > 0.0) if ahead_only else True) & (dist > 0.0)
    if not np.any(sel):
        return None
    return signed_angle(ax, (v[sel] / dist[sel, None]).mean(axis=0))


def direction(points, tip, axis_deg, r1, r2):
    """Principal direction of the points with r1 < |p - tip| <= r2, oriented away from the tip.

    Returns (angle from the axis, CCW, deg; angle from +x, deg; count)."""
    ax = _unit(axis_deg)
    v = points - np.asarray(tip[:2])
    dist = np.hypot(v[:, 0], v[:, 1])
    sel = (dist > r1) & (dist <= r2) & (v @ ax > 0.0)
    if sel.sum() < 2:
        return None, None, int(sel.sum())
    q = v[sel]
    c = q.mean(axis=0)
    w, vec = np.linalg.eigh(np.cov((q - c).T))
    e = vec[:, np.argmax(w)]
    if e @ c < 0:
        e = -e
    return signed_angle(ax, e), math.degrees(math.atan2(e[1], e[0])), int(sel.sum())


def polyline(points, tip, bin_width=1.0):
    """The tip, then the mean point of each band of distance from the tip
    (points ahead of the tip only: (p - tip).axis > 0, tip = (x, y, axis))."""
    v = points - np.asarray(tip[:2])
    ahead = v @ _unit(tip[2]) > 0.0
    points, v = points[ahead], v[ahead]
    dist = np.hypot(v[:, 0], v[:, 1])
    out = [list(tip[:2])]
    if len(dist) == 0:
        return np.array(out)
    k = np.floor(dist / bin_width).astype(int)
    for b in np.unique(k):
        out.append(list(points[k == b].mean(axis=0)))
    return np.array(out)


def length_history(r, which, tip, series=None, load="P"):
    """Per rupture of this tip (chronological): step, crack length (largest distance so far), load."""
    sel = np.where(which)[0]
    order = sel[np.argsort(r["step"][sel], kind="stable")]
    d = np.hypot(r["x"][order] - tip[0], r["y"][order] - tip[1])
    length = np.maximum.accumulate(d) if len(d) else d
    steps = r["step"][order]
    loads = None
    if series is not None and load in series:
        idx = np.searchsorted(series["step"], steps, side="right") - 1
        loads = np.where(idx >= 0, series[load][np.clip(idx, 0, None)], np.nan)
    return steps, length, loads


def analyse(r, tips, radius, annulus=None, bin_width=1.0, series=None, load="P"):
    """One result dict per tip: kink, annulus direction, polyline, length history."""
    near = assign(r, tips) if len(r["x"]) else np.zeros(0, dtype=int)
    pts = np.column_stack([r["x"], r["y"]])
    results = []
    for i, t in enumerate(tips):
        mine = near == i
        p = pts[mine]
        k, n = kink(p, t, t[2], radius)
        ka, na = kink(p, t, t[2], radius, ahead_only=True)
        ku = kink_of_unit_vectors(p, t, t[2], radius)
        res = dict(tip=[float(t[0]), float(t[1])], axis_deg=float(t[2]), radius=float(radius),
                   kink_deg=None if k is None else round(k, 3), n_kink=n, n_ruptures=int(mine.sum()),
                   kink_ahead_deg=None if ka is None else round(ka, 3), n_kink_ahead=na,
                   kink_unit_mean_deg=None if ku is None else round(ku, 3))
        if annulus:
            a_ax, a_x, na = direction(p, t, t[2], annulus[0], annulus[1])
            # the same principal-axis measure over the first radius, for comparison
            f_ax, f_x, nf = direction(p, t, t[2], 0.0, radius)
            res.update(annulus=list(annulus),
                       dir_annulus_from_axis_deg=None if a_ax is None else round(a_ax, 3),
                       dir_annulus_from_x_deg=None if a_x is None else round(a_x, 3), n_annulus=na,
                       dir_first_from_x_deg=None if f_x is None else round(f_x, 3))
        poly = polyline(p, t, bin_width)
        res["polyline"] = [[round(float(x), 4), round(float(y), 4)] for x, y in poly]
        steps, length, loads = length_history(r, mine, t, series, load)
        res["history"] = dict(step=steps.tolist(), length=[round(float(v), 4) for v in length],
                              load=None if loads is None else [float(v) for v in loads])
        res["reach"] = round(float(length[-1]), 4) if len(length) else 0.0
        results.append(res)
    return results


def load_peak(series, load="P"):
    """(peak load, its step, its time if recorded) of a series."""
    i = int(np.argmax(series[load]))
    return float(series[load][i]), int(series["step"][i]), float(series["time"][i]) if "time" in series else None


def _read_dump_section(path, item):
    """The last section of a LAMMPS text dump whose header starts with item,
    as (column names, rows)."""
    with open(path) as f:
        lines = f.read().splitlines()
    i = max(k for k, s in enumerate(lines) if s.startswith(item))
    return lines[i].split()[2:], np.loadtxt(lines[i + 1:], ndmin=2)


def read_atoms(path):
    """x, y (and the remaining columns) of a LAMMPS text dump (write_dump ... custom id x y ...)."""
    cols, a = _read_dump_section(path, "ITEM: ATOMS")
    return {c: a[:, j] for j, c in enumerate(cols)}


def read_bonds(path):
    """A LAMMPS dump local of bonds (columns named in its ITEM: ENTRIES line)."""
    cols, a = _read_dump_section(path, "ITEM: ENTRIES")
    if "id1" not in cols:    # unnamed (c_ID[n]) columns: id1 id2 dist engpot force
        cols = ["id1", "id2", "dist", "engpot", "force"] + cols[5:]
    return {c: a[:, j] for j, c in enumerate(cols)}


def _crosses(p, q, a, b):
    """Whether the segments p-q (arrays of points) and a-b (one segment) cross (strictly)."""
    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])
    a = np.broadcast_to(np.asarray(a, float), p.shape)
    b = np.broadcast_to(np.asarray(b, float), p.shape)
    return (orient(p, q, a) * orient(p, q, b) < 0) & (orient(a, b, p) * orient(a, b, q) < 0)


def crack_faces(bonds, atoms, segment, kn=1.0e4, l0=1.0, face=False):
    """The bonds across a pre-crack segment (x1 y1 x2 y2), from a bond dump
    (id1 id2 dist engpot force) and an atom dump (id x y): the largest
    overlap l0 - l (interpenetration), the largest tension they carry, and
    the largest energy beyond the normal-contact energy kn dn^2/2 (that is,
    shear energy kt dt^2/2: a broken bond has none). l0: the lattice spacing.

    face: the faces have brittle/crack's contact face, which pushes along
    the face normal only, with energy kn g^2/2 (g the normal gap): the
    overlap is then the interpenetration across the face, sqrt(2 e/kn),
    shear_energy is None (the law has no shear: a sliding pair may come
    closer along its line of centres, given as line_overlap)."""
    ids = atoms["id"].astype(np.int64)
    pos = np.zeros((ids.max() + 1, 2))
    pos[ids, 0], pos[ids, 1] = atoms["x"], atoms["y"]
    i1, i2 = bonds["id1"].astype(np.int64), bonds["id2"].astype(np.int64)
    p, q = pos[i1], pos[i2]
    across = _crosses(p, q, segment[:2], segment[2:])
    dist, e, f = bonds["dist"][across], bonds["engpot"][across], bonds["force"][across]
    dn = dist - l0
    if face:
        return dict(n=int(across.sum()),
                    overlap=float(np.sqrt(2.0 * max(0.0, e.max()) / kn)) if len(e) else 0.0,
                    n_closed=int((e > 0).sum()),
                    tension=float(max(0.0, (-f).max())) if len(f) else 0.0,
                    shear_energy=None,
                    line_overlap=float(max(0.0, -dn.min())) if len(dn) else 0.0)
    return dict(n=int(across.sum()),
                overlap=float(max(0.0, -dn.min())) if len(dn) else 0.0,
                n_closed=int((dn < 0).sum()),
                tension=float(max(0.0, (-f).max())) if len(f) else 0.0,    # fforce < 0: tension
                shear_energy=float(max(0.0, (e - 0.5 * kn * dn * dn).max())) if len(e) else 0.0)


def disk_diameter(atoms=None, r=None):
    """The disk diameter in the data's length unit: the median distance from a
    disk to its nearest neighbour (bonded disks touch), or, without the disks,
    twice that of the rupture midpoints (half a disk apart along a crack)."""
    pts, factor = (None, 1.0)
    if atoms is not None and len(atoms["x"]) > 1:
        pts = np.column_stack([atoms["x"], atoms["y"]])
    elif r is not None and len(r["x"]) > 1:
        pts, factor = np.column_stack([r["x"], r["y"]]), 2.0
    if pts is None:
        return 1.0
    sample = pts[:: max(1, len(pts) // 2000)]
    near = np.empty(len(sample))
    for k, p in enumerate(sample):    # at most 2000 rows against all points
        dist = np.hypot(pts[:, 0] - p[0], pts[:, 1] - p[1])
        dist = dist[dist > 0.0]
        near[k] = dist.min() if len(dist) else np.nan
    d = factor * float(np.nanmedian(near))
    return d if np.isfinite(d) and d > 0.0 else 1.0


def picture(png, r, tips, results, atoms=None, precrack=(), title=None, window=None, dpi=110,
            d=None, units=None):
    """PNG: the disks (grey), the pre-crack (black), the rupture midpoints (red), the paths (blue).
    d: the disk diameter in the data's unit (default: from the data), units: that unit's name
    for the axes and the scale bar (default: none, lengths as they are)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = d or disk_diameter(atoms, r)
    if atoms is not None:
        xs, ys = atoms["x"], atoms["y"]
    else:
        xs, ys = r["x"], r["y"]
    x0, x1, y0, y1 = window if window else (xs.min() - d, xs.max() + d, ys.min() - d, ys.max() + d)
    w = 7.5
    h = max(2.5, min(7.5, w * (y1 - y0) / (x1 - x0)))
    fig, ax = plt.subplots(figsize=(w, h + 0.6))
    span = max(x1 - x0, y1 - y0)
    s = max(0.05, (72.0 * w * d / span) ** 2 * 0.25)    # about a disk diameter, in points^2
    if atoms is not None:
        inside = (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)
        ax.scatter(xs[inside], ys[inside], s=s, c="0.8", linewidths=0, rasterized=True)
    for seg in precrack:
        ax.plot([seg[0], seg[2]], [seg[1], seg[3]], "k-", lw=2, label="pre-crack" if seg is precrack[0] else None)
    ax.scatter(r["x"], r["y"], s=max(2.0, 2 * s), c="tab:red", linewidths=0, label="ruptures")
    for k, res in enumerate(results):
        p = np.array(res["polyline"])
        ax.plot(p[:, 0], p[:, 1], "-", color="tab:blue", lw=1.2, label="path" if k == 0 else None)
        t = res["tip"]
        circ = plt.Circle(t, res["radius"], fill=False, ls="--", color="tab:green", lw=0.8)
        ax.add_patch(circ)
        if res["kink_deg"] is not None:
            v = _unit(res["axis_deg"] + res["kink_deg"])
            ax.plot([t[0], t[0] + res["radius"] * v[0]], [t[1], t[1] + res["radius"] * v[1]],
                    "-", color="tab:green", lw=1.5, label="kink" if k == 0 else None)
    # a scale bar of a round number of disk diameters, about a tenth of the width
    n = max(1, int(round(0.1 * (x1 - x0) / d / 5.0)) * 5) if (x1 - x0) > 10 * d else 1
    bx, by = x0 + 0.04 * (x1 - x0), y0 + 0.05 * (y1 - y0)
    ax.plot([bx, bx + n * d], [by, by], "k-", lw=2)
    unit = f" {units}" if units else ""
    ax.text(bx, by + 0.015 * (y1 - y0), f"{n} d = {n * d:.4g}{unit}", fontsize=7, va="bottom")
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel(f"x ({units})" if units else "x")
    ax.set_ylabel(f"y ({units})" if units else "y")
    if title:
        ax.set_title(title, fontsize=9)
    ax.legend(loc="best", fontsize=7, framealpha=0.8)
    fig.tight_layout()
    fig.savefig(png, dpi=dpi)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ruptures")
    ap.add_argument("--tip", nargs=3, type=float, action="append", required=True, metavar=("X", "Y", "AXIS"),
                    help="a pre-crack tip and the crack direction there (deg from +x); repeat for more tips")
    ap.add_argument("--radius", type=float, required=True, help="distance from the tip for the kink angle")
    ap.add_argument("--annulus", nargs=2, type=float, metavar=("R1", "R2"),
                    help="also the path direction between these distances from the tip")
    ap.add_argument("--bin", type=float, default=1.0,
                    help="polyline band width (default 1: one d in reduced units; in other units give d)")
    ap.add_argument("--series", help="load time series to join on step")
    ap.add_argument("--load", default="P", help="load column of the series (default P)")
    ap.add_argument("--json", help="write the results (all tips) to this JSON file")
    ap.add_argument("--lammps", help="write 'variable kink string ...' lines for LAMMPS's include")
    ap.add_argument("--png", help="picture of the crack path")
    ap.add_argument("--atoms", help="LAMMPS text dump of the disks for the picture")
    ap.add_argument("--precrack", nargs=4, type=float, action="append", default=[],
                    metavar=("X1", "Y1", "X2", "Y2"), help="pre-crack segment to draw")
    ap.add_argument("--window", nargs=4, type=float, metavar=("X0", "X1", "Y0", "Y1"))
    ap.add_argument("--title")
    ap.add_argument("--d", type=float, help="disk diameter for the picture, in the data's unit "
                                            "(default: from the disks, else from the ruptures)")
    ap.add_argument("--units", help="name of the data's length unit for the picture (e.g. m)")
    ap.add_argument("--faces", nargs=6, metavar=("BONDS", "ATOMS", "X1", "Y1", "X2", "Y2"),
                    help="check the bonds across the pre-crack X1 Y1 X2 Y2: a bond dump local "
                         "(id1 id2 dist engpot force) and an atom dump (id x y)")
    ap.add_argument("--kn", type=float, default=1.0e4, help="normal stiffness for --faces (default 1e4)")
    ap.add_argument("--face-contact", action="store_true",
                    help="--faces: the faces have brittle/crack ... contact face")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)

    r = read_ruptures(args.ruptures)
    series = read_series(args.series) if args.series else None
    res = analyse(r, args.tip, args.radius, args.annulus, args.bin, series, args.load)
    kinks = [x["kink_deg"] for x in res]
    ok = [k for k in kinks if k is not None]
    if args.lammps:
        with open(args.lammps, "w") as f:
            f.write("variable kink string %s\n" % (f"{np.mean(ok):.3f}" if len(ok) == len(kinks) else "none"))
            for i, x in enumerate(res, 1):
                f.write("variable kink%d string %s\n" % (i, "none" if x["kink_deg"] is None else f"{x['kink_deg']:.3f}"))
                f.write("variable nkink%d string %d\n" % (i, x["n_kink"]))
                f.write("variable kinkA%d string %s\n" % (i, "none" if x["kink_ahead_deg"] is None else f"{x['kink_ahead_deg']:.3f}"))
                f.write("variable reach%d string %.3f\n" % (i, x["reach"]))
                if args.annulus:
                    for key, name in (("dir_annulus_from_axis_deg", "dirA"), ("dir_annulus_from_x_deg", "dirX"),
                                      ("dir_first_from_x_deg", "dirF")):
                        v = x.get(key)
                        f.write("variable %s%d string %s\n" % (name, i, "none" if v is None else f"{v:.3f}"))
    out = dict(ruptures=args.ruptures, n_ruptures=int(len(r["x"])), tips=res)
    if args.faces:
        fc = crack_faces(read_bonds(args.faces[0]), read_atoms(args.faces[1]),
                         [float(v) for v in args.faces[2:]], args.kn, face=args.face_contact)
        out["faces"] = fc
        if args.lammps:
            with open(args.lammps, "a") as f:
                f.write("variable overlap string %.6g\nvariable ftension string %.6g\n"
                        "variable eshear string %.6g\nvariable nfaces string %d\n"
                        % (fc["overlap"], fc["tension"],
                           -1.0 if fc["shear_energy"] is None else fc["shear_energy"], fc["n"]))
    if series is not None and args.load in series and len(series["step"]):
        pk, st, tm = load_peak(series, args.load)
        out.update(load_peak=pk, load_peak_step=st, load_peak_time=tm)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f)
    if args.png:
        atoms = read_atoms(args.atoms) if args.atoms else None
        picture(args.png, r, args.tip, res, atoms, args.precrack, args.title, args.window,
                d=args.d, units=args.units)
    if not args.quiet:
        for i, x in enumerate(res, 1):
            line = (f"tip {i} at ({x['tip'][0]:.3f}, {x['tip'][1]:.3f}), axis {x['axis_deg']:.1f} deg: "
                    f"kink {x['kink_deg']} deg over {x['radius']:.3f} ({x['n_kink']} ruptures), "
                    f"{x['n_ruptures']} ruptures in all, reach {x['reach']}")
            if args.annulus:
                line += (f"; direction over {args.annulus[0]:g}-{args.annulus[1]:g}: "
                         f"{x['dir_annulus_from_axis_deg']} deg from the axis, {x['dir_annulus_from_x_deg']} deg from +x "
                         f"(first {x['radius']:g}: {x['dir_first_from_x_deg']} deg from +x)")
            print(line)
        if "faces" in out:
            fc = out["faces"]
            print(f"crack faces: {fc['n']} bonds across, {fc['n_closed']} closed; largest overlap {fc['overlap']:.4g}, "
                  f"tension {fc['tension']:.4g}, shear energy {fc['shear_energy']}")
        if "load_peak" in out:
            print(f"peak load {out['load_peak']:.6g} at step {out['load_peak_step']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
