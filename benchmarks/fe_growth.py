#!/usr/bin/python3
"""Continuum LEFM crack growth along a curved path: the reference for issue 14's kink
measures (the beam's mean direction over 0.15 L, the biaxial plate's over 0.05 L).

The lattice decks measure a kink as the direction of the mean vector from the pre-crack's
tip to the rupture midpoints within a radius (python/crack_path.py). After its kink a
crack turns (towards K_II = 0, then with the field), so that mean is not the initial MTS
angle. This script grows the continuum crack and applies the same measure to its path.

Method: plane-stress T6 finite elements (benchmarks/beam_fe.py's elasticity, interaction
integral and Williams fields), on a Delaunay mesh of the body that holds the crack's
polyline as mesh edges (the path's nodes, a band around it kept free of other nodes so
that every path segment is a Gabriel edge, checked), graded by rings about each tip;
the crack faces are two copies of the path's nodes. Each step: solve, K_I and K_II at
each tip by the interaction integral over annuli inside the tip's last straight segment
(so the faces in the domain are straight and the integral is exact), the MTS angle
(Erdogan and Sih), and a new segment of length da in that direction. The path converges
as da -> 0 (the table gives da = 0.02, 0.01, 0.005 L).

Cases:
  verify   an inclined straight crack (35 deg) in a square with the exact Williams field
           (K_I 1, K_II 0.45, T -0.7) on its boundary, and the same crack with a 45-deg
           kink of 0.1 (the kinked mesh's K against the straight mesh's is not exact: only
           the straight case is a check; the kinked one shows the domain independence)
  beam     examples/beam's geometry as benchmarks/beam_fe.py's deck-like models: the
           built geometry at L/d 88 and 176 with 2d rigid load and support patches, and the
           nominal one with point load and supports
  biaxial  the square plate of MODEL.md 5.3 (alpha 60, a/L 0.41, Sigma_x/Sigma_y =
           -tan^2 alpha, frictionless walls: the normal displacement of the homogeneous
           strain on each side, tangentially free); no crack-face contact (pure shear
           leaves the faces unloaded; the closing check is printed)

    /usr/bin/python3 benchmarks/fe_growth.py            # everything, ~10 min on one core
    /usr/bin/python3 benchmarks/fe_growth.py --quick    # da 0.02 and 0.01 only
    /usr/bin/python3 benchmarks/fe_growth.py --report   # section.md from the stored results
    /usr/bin/python3 benchmarks/fe_growth.py --branch   # straight MTS branches (branch.json), 10 s
Writes benchmarks/results/fe_growth/results.json and section.md (REPORT.md's section).
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "python"))
import beam_fe as fe  # noqa: E402
import crack_path  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "benchmarks", "results", "fe_growth")
E, NU = 1.0, 1.0 / 7.0


def _rot90(v):
    return np.array([-v[1], v[0]])


class CrackMesh:
    """T6 mesh of the box [x0, x1] x [y0, y1] cut along the polyline path (as mesh edges).
    tips: the indices (0 and/or len - 1) of the path's ends that are crack tips; an end
    that is not a tip lies on the box's boundary (a crack mouth)."""

    def __init__(self, box, path, tips, hmax, dtheta, r1, att=(), quarter=True, g_att=0.25):
        x0, x1, y0, y1 = box
        path = np.asarray(path, float)
        self.path, self.tips = path, tuple(tips)
        tip_pts = path[list(self.tips)]

        def h_tip(p):
            r = np.min(np.hypot(tip_pts[:, 0] - p[0], tip_pts[:, 1] - p[1]))
            return min(hmax, max(r, r1) * dtheta)

        h_at = fe.attractor_size(att, hmax, g_att)

        def hfun(p):
            return min(h_tip(p), h_at(p))

        self.hfun = hfun
        # the box's sides, with the attractors' uniform points and the crack mouths forced in
        ends = [path[k] for k in (0, len(path) - 1) if k not in self.tips]
        sides = (((x0, y0), (x1, y0)), ((x0, y1), (x1, y1)), ((x0, y0), (x0, y1)), ((x1, y0), (x1, y1)))
        bpts = []
        for p0, p1 in sides:
            horizontal = p0[1] == p1[1]
            fixed = []
            for e in ends:
                if (horizontal and abs(e[1] - p0[1]) < 1e-12) or (not horizontal and abs(e[0] - p0[0]) < 1e-12):
                    fixed.append(abs(e[0] - p0[0]) if horizontal else abs(e[1] - p0[1]))
            if horizontal:
                for cx, cy, hs, ext in att:
                    if abs(cy - p0[1]) < 1e-12:
                        n = int(round(ext / hs))
                        fixed += [cx + j * hs - p0[0] for j in range(-n, n + 1)
                                  if x0 + 0.3 * hs < cx + j * hs < x1 - 0.3 * hs]
            bpts.append(fe._march(p0, p1, hfun, fixed))
        # the path, vertices kept
        ppts = [fe._march(path[k], path[k + 1], hfun) for k in range(len(path) - 1)]
        P_path = np.vstack(ppts)
        # candidates: full rings about each tip, attractor rings
        rmax = math.hypot(x1 - x0, y1 - y0) + hmax
        radii = [r1]
        while radii[-1] < rmax:
            radii.append(radii[-1] + min(hmax, radii[-1] * dtheta))
        cands = []
        for t in tip_pts:
            for r in radii:
                s = min(hmax, r * dtheta)
                n = max(6, int(math.ceil(2 * math.pi * r / s)))
                th = 2 * math.pi * (np.arange(n) + 0.5) / n
                cands.append(("tip", t[None, :] + r * np.c_[np.cos(th), np.sin(th)], s))
        cands += fe.attractor_rings(att, y1 - y0, hmax, x0, x1, g_att)
        acc = bpts + [P_path]
        tree = cKDTree(np.vstack(acc))
        for kind, P, s in cands:
            P = P[(P[:, 0] > x0) & (P[:, 0] < x1) & (P[:, 1] > y0) & (P[:, 1] < y1)]
            if len(P) == 0:
                continue
            hp = np.array([hfun(p) for p in P])
            own = np.array([(h_tip(p) if kind == "tip" else h_at(p)) for p in P])
            keep = own <= 1.25 * 1.0001 * hp
            db = np.minimum.reduce([P[:, 0] - x0, x1 - P[:, 0], P[:, 1] - y0, y1 - P[:, 1]])
            keep &= db > 0.55 * hp
            # the band about the path: every path segment's diametral circle stays empty
            keep &= crack_path.polyline_distance(P, path)[0] > 0.7 * hp
            P, hp = P[keep], hp[keep]
            if len(P) == 0:
                continue
            dist, _ = tree.query(P)
            P = P[dist > 0.6 * hp]
            if len(P):
                acc.append(P)
                tree = cKDTree(np.vstack(acc))
        pts, tri = fe.triangulate(np.vstack(acc), hfun, x1 - x0)
        # the path's nodes in order, and its segments as mesh edges
        tree = cKDTree(pts)
        _, pidx = tree.query(P_path)
        keep = np.r_[True, pidx[1:] != pidx[:-1]]
        pidx = pidx[keep]
        edges = set(map(tuple, np.sort(np.vstack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)))
        missing = [k for k in range(len(pidx) - 1) if tuple(sorted((pidx[k], pidx[k + 1]))) not in edges]
        if missing:
            raise RuntimeError(f"{len(missing)} path segments are not mesh edges")
        # the cut: each path node that is not a tip gets a copy for the triangles on the path's
        # left (walking from path[0] to path[-1]): those in the counter-clockwise sweep from
        # the next path node's direction to the previous one's (at a mouth: the outward normal)
        tip_nodes = {int(pidx[0]) if 0 in self.tips else None, int(pidx[-1]) if len(path) - 1 in self.tips else None}
        tip_nodes.discard(None)
        X = pts
        cent = X[tri].mean(1)
        node_tris = {}
        for e, t in enumerate(tri):
            for n in t:
                node_tris.setdefault(int(n), []).append(e)

        def outward(p):
            for (c, v, nrm) in ((0, x0, (-1, 0)), (0, x1, (1, 0)), (1, y0, (0, -1)), (1, y1, (0, 1))):
                if abs(p[c] - v) < 1e-12:
                    return np.array(nrm, float)
            raise RuntimeError("a crack end that is no tip must lie on the boundary")

        newX = [X]
        nn = len(X)
        tri = tri.copy()
        side = np.zeros(len(X), int)
        for k, n in enumerate(pidx):
            n = int(n)
            if n in tip_nodes:
                continue
            dnext = X[pidx[k + 1]] - X[n] if k + 1 < len(pidx) else outward(X[n])
            dprev = X[pidx[k - 1]] - X[n] if k > 0 else outward(X[n])
            an, ap = math.atan2(dnext[1], dnext[0]), math.atan2(dprev[1], dprev[0])
            sweep = (ap - an) % (2 * math.pi)
            moved = False
            for e in node_tris[n]:
                v = cent[e] - X[n]
                if (math.atan2(v[1], v[0]) - an) % (2 * math.pi) < sweep:
                    tri[e][tri[e] == n] = nn
                    moved = True
            if moved:
                newX.append(X[n][None, :])
                side[n] = -1
                side = np.r_[side, +1]
                nn += 1
        X = np.vstack(newX)
        self.pidx = pidx
        self.tip_nodes = sorted(tip_nodes)
        # midside nodes, quarter points at the tips
        T3 = tri
        nv, ne = len(X), len(T3)
        self.T, mid, _ = fe.quadratic(X, T3, tip_nodes, quarter)
        self.X = np.vstack([X, mid])
        self.side = np.r_[side, np.zeros(len(mid), int)]
        self.nv, self.ne, self.nn = nv, ne, len(self.X)
        self.min_angle = fe.min_angle(X, T3)

    def k_at(self, u, end, domains, scale):
        """K_I, K_II at the tip path[end] (end 0 or -1) in its own frame (e1 along the last
        segment outwards), by the interaction integral over domains (rin, rout) * scale"""
        p = self.path
        tip, prev = (p[-1], p[-2]) if end == -1 else (p[0], p[1])
        e1 = (tip - prev) / np.linalg.norm(tip - prev)
        self.tip, self.R = tip, np.array([e1, _rot90(e1)])
        ks = [fe.interaction(self, u, E, NU, a * scale, b * scale) for a, b in domains]
        KI = [k["KI"] for k in ks]
        KII = [k["KII"] for k in ks]
        return float(np.mean(KI)), float(np.mean(KII)), float(np.ptp(np.array(KII) / np.array(KI))), e1


def _turn(e1, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([c * e1[0] - s * e1[1], s * e1[0] + c * e1[1]])


def kink_of_path(path_from_tip, axis, radius, ds=None):
    """crack_path.py's kink: the direction (deg, counter-clockwise from axis) of the mean
    vector from the tip to the path's points within radius, the points spread uniformly in
    arc length (as rupture midpoints are, one per lattice step)"""
    P = np.asarray(path_from_tip, float)
    seg = np.diff(P, axis=0)
    ls = np.hypot(seg[:, 0], seg[:, 1])
    ds = ds or 1e-4 * radius
    pts = []
    for k in range(len(seg)):
        n = max(1, int(math.ceil(ls[k] / ds)))
        t = (np.arange(n) + 0.5) / n
        pts.append(P[k][None, :] + t[:, None] * seg[k][None, :])
    return crack_path.kink(np.vstack(pts), P[0], axis, radius)[0]


def _domains(da):
    return ((0.15 * da, 0.45 * da), (0.25 * da, 0.6 * da), (0.35 * da, 0.8 * da))


# ---------------------------------------------------------------- verification


def verify(level, kink_deg):
    """square [-1, 1]^2, a crack from (-1, y) ... through the centre at 35 deg; exact Williams
    field of the straight crack about the centre on the boundary; with kink_deg != 0 a branch
    of 0.1 at that angle"""
    hmax, dth, r1 = level
    beta = math.radians(35.0)
    e1 = np.array([math.cos(beta), math.sin(beta)])
    mouth = np.array([-1.0, -math.tan(beta)])
    path = [mouth, np.zeros(2)]
    if kink_deg:
        path.append(0.1 * _turn(e1, kink_deg))
    m = CrackMesh((-1.0, 1.0, -1.0, 1.0), path, (len(path) - 1,), hmax, dth, r1)
    K = fe.stiffness(m, E, NU)
    X = m.X
    b = np.where((np.abs(np.abs(X[:, 0]) - 1) < 1e-12) | (np.abs(np.abs(X[:, 1]) - 1) < 1e-12))[0]
    R = np.array([e1, _rot90(e1)])
    xl = X[b] @ R.T
    x2 = xl[:, 1] + 1e-14 * m.side[b]          # the two copies of the mouth on their own side
    u1, u2, *_ = fe.williams(xl[:, 0], x2, 1.0, 0.45, -0.7, E, NU)
    ug = np.c_[u1, u2] @ R
    u, _ = fe.solve(K, np.zeros(2 * m.nn), np.r_[2 * b, 2 * b + 1], np.r_[ug[:, 0], ug[:, 1]])
    KI, KII, spread, _ = m.k_at(u, -1, _domains(0.1 if kink_deg else 0.3), 1.0)
    return {"kink_deg": kink_deg, "dofs": 2 * m.nn, "min_angle_deg": m.min_angle, "KI": KI, "KII": KII,
            "ratio_spread": spread}


# ---------------------------------------------------------------- growth


def beam_problem(kind):
    if kind == "nominal":
        g = dict(fe.NOMINAL)
        return g, {}, "nominal geometry, point load and supports"
    Ld = int(kind)
    g = fe.deck_geometry(Ld)
    d = g["d"]
    return g, dict(load="rigid", wload=2 * d, wsup=2 * d), f"built geometry L/d {Ld}, 2d rigid patches"


def grow_beam(kind, level, da, length=0.17, radius=0.15, log=None):
    g, bc, name = beam_problem(kind)
    hmax, dth, r1 = level
    dpatch = g.get("d", 1.0 / 88)
    att = fe.beam_attractors(g, dpatch / 4.0, dpatch, bc.get("wload", 0.0), bc.get("wsup", 0.0))
    path = [np.array([g["xc"], 0.0]), np.array([g["xc"], g["a"]])]
    steps = []
    grown = 0.0
    while grown < length - 1e-12:
        m = CrackMesh((g["x0"], g["x1"], 0.0, g["H"]), path, (len(path) - 1,), hmax, dth, r1, att)
        K = fe.stiffness(m, E, NU)
        fixed, vals, f, _, _, lp = fe.beam_bcs(m, g, **bc)
        u, r = fe.solve(K, f, fixed, vals)
        P = -float(r[2 * lp + 1].sum()) if bc.get("load") == "rigid" else 1.0
        KI, KII, spread, e1 = m.k_at(u, -1, _domains(min(da, 0.05) if len(path) > 2 else 0.05), 1.0)
        th = fe.mts_deg(KI, KII)
        if th is None:
            raise RuntimeError("the tip closed (K_I <= 0)")
        steps.append({"grown": grown, "tip": [float(x) for x in path[-1]], "KI": KI / P, "KII": KII / P,
                      "ratio": KII / KI, "ratio_spread": spread, "mts_deg": th, "dofs": 2 * m.nn})
        if log:
            log(f"  beam {kind} da {da}: grown {grown:.3f} K_II/K_I {KII / KI:+.4f} (spread {spread:.0e}) "
                f"MTS {th:+.2f} deg, {2 * m.nn} dofs")
        path.append(path[-1] + da * _turn(e1, th))
        grown += da
    pth = np.array(path[1:])
    return {"case": kind, "name": name, "da": da, "steps": steps, "path": pth.tolist(),
            "kink_deg": kink_of_path(pth, 90.0, radius), "initial_mts_deg": steps[0]["mts_deg"]}


def biaxial_problem(alpha_deg=60.0, aL=0.41):
    al = math.radians(alpha_deg)
    t = np.array([math.sin(al), math.cos(al)])
    c = np.array([0.5, 0.5])
    # Sigma_y = 1, Sigma_x = -tan^2 alpha; plane-stress strains of that state
    sx, sy = -math.tan(al) ** 2, 1.0
    ex, ey = (sx - NU * sy) / E, (sy - NU * sx) / E
    return c, t, aL, ex, ey


def grow_biaxial(level, da, length=0.06, radius=0.05, log=None):
    c, t, aL, ex, ey = biaxial_problem()
    path = [c - 0.5 * aL * t, c + 0.5 * aL * t]
    steps = []
    grown = 0.0
    while grown < length - 1e-12:
        m, u = solve_biaxial(path, level, ex, ey)
        row = {"grown": grown, "dofs": 2 * m.nn}
        new_ends = []
        for end in (0, -1):
            KI, KII, spread, e1 = m.k_at(u, end, _domains(min(da, 0.05) if len(path) > 2 else 0.05), 1.0)
            th = fe.mts_deg(KI, KII) if KI > 0 else (70.5288 if KII < 0 else -70.5288)
            row[f"tip{end}"] = {"tip": [float(x) for x in m.tip], "KI": KI, "KII": KII, "ratio_spread": spread,
                                "mts_deg": th}
            new_ends.append(m.tip + da * _turn(e1, th))
        steps.append(row)
        if log:
            log(f"  biaxial da {da}: grown {grown:.3f} " + "  ".join(
                f"K_I {row[k]['KI']:+.4f} K_II {row[k]['KII']:+.4f} MTS {row[k]['mts_deg']:+.2f}" for k in ("tip0", "tip-1"))
                + f", {2 * m.nn} dofs")
        path = [new_ends[0]] + path + [new_ends[1]]
        grown += da
    out = {"da": da, "steps": steps, "path": [list(map(float, p)) for p in path],
           "initial_mts_deg": [steps[0]["tip-1"]["mts_deg"], steps[0]["tip0"]["mts_deg"]]}
    right, left = biaxial_branches(out)
    ax_r = math.degrees(math.atan2(t[1], t[0]))
    out.update(kink_right_deg=kink_of_path(right, ax_r, radius), kink_left_deg=kink_of_path(left, ax_r + 180.0, radius))
    return out


def solve_biaxial(path, level, ex, ey):
    """the plate with the crack polyline path under the walls' homogeneous strain (ex, ey):
    its mesh and displacements"""
    hmax, dth, r1 = level
    m = CrackMesh((0.0, 1.0, 0.0, 1.0), path, (0, len(path) - 1), hmax, dth, r1)
    K = fe.stiffness(m, E, NU)
    X = m.X
    tol = 1e-12
    lr = np.where((np.abs(X[:, 0]) < tol) | (np.abs(X[:, 0] - 1) < tol))[0]
    bt = np.where((np.abs(X[:, 1]) < tol) | (np.abs(X[:, 1] - 1) < tol))[0]
    fixed = np.r_[2 * lr, 2 * bt + 1]
    vals = np.r_[ex * (X[lr, 0] - 0.5), ey * (X[bt, 1] - 0.5)]
    u, _ = fe.solve(K, np.zeros(2 * m.nn), fixed, vals)
    return m, u


def straight_branches(level, lengths_d, Ld=88, log=None):
    """The biaxial pre-crack with a straight branch of length l (in d = L/Ld) at the MTS
    angle of pure mode II (-70.53 deg) from each tip: K_I, K_II at the branch tips. A crack
    that followed LEFM would have turned already; a straight branch shows what a tip that
    holds its initial direction for l reads (K_II/K_I builds up with the plate's non-singular
    stress: its sqrt(l) term, absent from the first-order kink functions)."""
    c, t, aL, ex, ey = biaxial_problem()
    rows = []
    for ell in lengths_d:
        s = ell / Ld
        a, b = c - 0.5 * aL * t, c + 0.5 * aL * t
        path = [a + s * _turn(-t, -70.5288), a, b, b + s * _turn(t, -70.5288)]
        m, u = solve_biaxial(path, level, ex, ey)
        row = {"l_d": ell}
        for end, name in ((-1, "upper"), (0, "lower")):
            KI, KII, spread, _ = m.k_at(u, end, _domains(s), 1.0)
            row[name] = {"KI": KI, "KII": KII, "ratio": KII / KI, "mts_deg": fe.mts_deg(KI, KII), "ratio_spread": spread}
        rows.append(row)
        if log:
            log(f"biaxial, straight branch of {ell} d at -70.53 deg (L/d {Ld}): K_I {row['upper']['KI']:.4f} "
                f"K_II {row['upper']['KII']:+.4f}, K_II/K_I {row['upper']['ratio']:+.4f} (MTS {row['upper']['mts_deg']:+.2f} deg); "
                f"lower tip K_II/K_I {row['lower']['ratio']:+.4f}")
    return rows


def biaxial_branches(run):
    """a grown biaxial path's two branches, each from its pre-crack tip outwards: (right, left).
    The path holds the left branch's points (one per step), the pre-crack's two tips, the right branch."""
    n0, P = len(run["steps"]), np.asarray(run["path"], float)
    return P[n0 + 1:], P[n0::-1]


def extrapolated(values):
    """the limit da -> 0 of a series at da, da/2, da/4 (Richardson with the order the series
    shows), and the size of the correction; the last value when the series is shorter"""
    if len(values) < 3:
        return values[-1], None
    a, b, c = values[-3:]
    if (a - b) * (b - c) <= 0 or abs(b - c) >= abs(a - b):
        return c, abs(b - c)
    p = math.log2((a - b) / (b - c))
    corr = (c - b) / (2 ** p - 1)
    return c + corr, abs(corr)


def limits(res):
    """the extrapolated kinks: beam by case, biaxial right / left"""
    out = {"beam": {}, "biaxial": None}
    for kind in ("nominal", "88", "176"):
        rs = sorted((r for r in res["beam"] if r["case"] == kind), key=lambda r: -r["da"])
        if rs:
            out["beam"][kind] = extrapolated([r["kink_deg"] for r in rs])
    rs = sorted(res["biaxial"], key=lambda r: -r["da"])
    if rs:
        out["biaxial"] = [extrapolated([r[k] for r in rs]) for k in ("kink_right_deg", "kink_left_deg")]
    return out


def section(res):
    das = sorted({r["da"] for r in res["beam"]}, reverse=True)
    lim = limits(res)
    v0, v1 = res["verify"]
    err = max(abs(v0["KI"] - 1.0), abs(v0["KII"] - 0.45) / 0.45)
    L = ["", "## Continuum crack growth: what the kink measures give in LEFM", "",
         "`/usr/bin/python3 benchmarks/fe_growth.py` (plane-stress quadratic finite elements on a mesh that "
         "holds the crack's polyline as element edges; each step K_I and K_II by the interaction integral "
         "inside the tip's last straight segment, the MTS angle, a new segment of length da). The decks "
         "measure a kink as the direction of the mean vector from the pre-crack's tip to the rupture "
         "midpoints within a radius (python/crack_path.py); this applies that measure to the continuum "
         "path, whose points are spread uniformly in arc length. After its MTS kink a crack turns "
         "(its branch tip reads K_II/K_I 0.03 after the beam's first step, then the field turns it), so "
         "the mean over a finite radius is not the initial angle. Check: an inclined straight crack in "
         f"the exact Williams field (K_I 1, K_II 0.45, T -0.7 on the boundary) returns K within {err:.0e}.",
         "", "| case | initial MTS (deg) | " + " | ".join(f"da {da} L" for da in das) + " | da -> 0 |",
         "|---|---|" + "---|" * (len(das) + 1)]
    for kind in ("nominal", "88", "176"):
        rs = {r["da"]: r for r in res["beam"] if r["case"] == kind}
        if not rs:
            continue
        r0 = next(iter(rs.values()))
        val, corr = lim["beam"][kind]
        L.append(f"| beam, {r0['name']}: kink over 0.15 L | {r0['initial_mts_deg']:.2f} | " +
                 " | ".join(f"{rs[da]['kink_deg']:.2f}" if da in rs else "" for da in das) +
                 f" | {val:.2f}" + ("" if corr is None else f" (+/- {corr:.2f})") + " |")
    bx = {2 * r["da"]: r for r in res["biaxial"]}
    if bx and lim["biaxial"]:
        r0 = next(iter(bx.values()))
        (vr, cr), (vl, cl) = lim["biaxial"]
        L.append("| biaxial plate (MODEL.md 5.3): kinks over 0.05 L, right / left (steps of half the column's da) | "
                 f"{r0['initial_mts_deg'][0]:.2f} / {r0['initial_mts_deg'][1]:.2f} | " +
                 " | ".join(f"{bx[da]['kink_right_deg']:.2f} / {bx[da]['kink_left_deg']:.2f}" if da in bx else ""
                            for da in das) + f" | {vr:.2f} / {vl:.2f}" + ("" if cr is None else f" (+/- {max(cr, cl):.2f})") + " |")
    mc = res.get("mesh_check")
    if mc:
        coarse = next(r for r in res["beam"] if r["case"] == mc["case"] and r["da"] == mc["da"])
        L += ["", f"The mesh: the L/d {mc['case']} path at da {mc['da']} on a mesh of half the element size "
              f"(h_max {mc['level'][0]}, rings of {math.degrees(mc['level'][1]):.2f} deg) gives "
              f"{mc['kink_deg']:.3f} deg against {coarse['kink_deg']:.3f} (initial MTS {mc['initial_mts_deg']:.3f} "
              f"against {coarse['initial_mts_deg']:.3f})."]
    L += ["", "da -> 0: Richardson's extrapolation with the order the three steps show; in brackets its "
          "correction. The beam's built geometries are benchmarks/beam_fe.py's deck-like models (the rounded "
          "crack, tip, load and support positions of examples/beam at that L/d, with 2d rigid patches for the "
          "three disks of the load and of each support); the lattice decks' kinks are compared with these in "
          "\"Orientation\". "
          "Raw results: [`benchmarks/results/fe_growth/results.json`](benchmarks/results/fe_growth/results.json)."]
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="da 0.02 and 0.01 L only")
    ap.add_argument("--report", action="store_true", help="only write section.md from the stored results")
    ap.add_argument("--branch", action="store_true",
                    help="only the biaxial plate's straight MTS branches of 0.5-6 d at L/d 88 (branch.json)")
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args()
    if args.report:
        with open(os.path.join(args.out, "results.json")) as fh:
            res = json.load(fh)
        write_section(res, args.out)
        return
    t0 = time.time()

    def log(s):
        print(s + f"  [{time.time() - t0:.0f} s]", flush=True)

    level = (0.04, math.pi / 12, 2.5e-4)
    if args.branch:
        rows = straight_branches(level, (0.5, 1, 2, 3, 4, 6), log=log)
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "branch.json"), "w") as fh:
            json.dump({"level": level, "Ld": 88, "rows": rows}, fh, indent=1, default=float)
        print(f"wrote {os.path.join(args.out, 'branch.json')}")
        return
    das = (0.02, 0.01) if args.quick else (0.02, 0.01, 0.005)
    res = {"units": "L = 1, E = 1, nu = 1/7, plane stress", "level": level, "da": das}
    res["verify"] = []
    for kd in (0.0, 45.0):
        v = verify(level, kd)
        res["verify"].append(v)
        err = max(abs(v["KI"] - 1.0), abs(v["KII"] - 0.45) / 0.45)
        log("verify: crack at 35 deg" + (f" with a {kd:.0f}-deg kink of 0.1" if kd else "") +
            f", {v['dofs']} dofs: K_I {v['KI']:.6f} K_II {v['KII']:.6f}" +
            ("" if kd else f" (exact 1, 0.45: rel error {err:.1e})") + f", 3 domains' K_II/K_I spread {v['ratio_spread']:.0e}")
    res["beam"] = []
    for kind in ("nominal", "88", "176"):
        for da in das:
            r = grow_beam(kind, level, da, log=log)
            res["beam"].append(r)
            log(f"beam {r['name']}, da {da}: initial MTS {r['initial_mts_deg']:.2f} deg, "
                f"kink over 0.15 L {r['kink_deg']:.2f} deg")
    # the mesh: one path again on a mesh of half the element size about the tip and elsewhere
    fine = (0.02, math.pi / 16, 1.25e-4)
    res["mesh_check"] = {"level": fine, "case": "88", "da": 0.01}
    r = grow_beam("88", fine, 0.01)
    res["mesh_check"]["kink_deg"] = r["kink_deg"]
    res["mesh_check"]["initial_mts_deg"] = r["initial_mts_deg"]
    log(f"mesh check, beam L/d 88, da 0.01, h_max {fine[0]}, dtheta {math.degrees(fine[1]):.2f} deg: "
        f"kink over 0.15 L {r['kink_deg']:.3f} deg (initial MTS {r['initial_mts_deg']:.3f})")
    res["biaxial"] = []
    for da in das:
        r = grow_biaxial(level, da / 2, log=log)
        res["biaxial"].append(r)
        log(f"biaxial, da {da / 2}: initial MTS {r['initial_mts_deg'][0]:.2f} / {r['initial_mts_deg'][1]:.2f} deg, "
            f"kink over 0.05 L {r['kink_right_deg']:.2f} / {r['kink_left_deg']:.2f} deg")
    res["wall_s"] = time.time() - t0
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "results.json"), "w") as fh:
        json.dump(res, fh, indent=1, default=float)
    print(f"wrote {os.path.join(args.out, 'results.json')}")
    write_section(res, args.out)


def write_section(res, out):
    L = section(res)
    print("\n".join(L))
    with open(os.path.join(out, "section.md"), "w") as fh:
        fh.write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
