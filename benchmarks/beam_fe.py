#!/usr/bin/python3
"""An independent continuum answer for the beam's mode mixity K_II/K_I (MODEL.md 5.2).

Plane-stress linear elasticity, quadratic (6-node) triangles, own assembly
(numpy/scipy), on a Delaunay mesh of the two halves of the beam on either side
of the crack line, graded towards the crack tip by rings of nodes (a rosette
of 2 pi / dtheta elements around the tip) and towards the supports and the load.
The crack faces are two copies of the nodes on the crack line below the tip.

K_I and K_II come from the interaction integral in domain form (Williams
auxiliary fields, q = 1 inside r_in falling linearly to 0 at r_out, several
rings), and as a check from displacement extrapolation of the crack-face
jump (K(r) = E/8 sqrt(2 pi / r) jump(r), fitted as K0 + B r on the face nodes),
with quarter-point elements at the tip.

Cases (units L = 1, E = 1, P = 1 per unit thickness; K in P/sqrt(L)):
  verify   an exact Williams field (K_I 1, K_II 0.45, T -0.7) imposed on the whole
           outer boundary of a cracked square: K_I, K_II recovered to 2e-6
           (interaction) and 8e-5 (extrapolation) at the third mesh; plus a
           single-edge-notched strip (a/W 0.5) in pure bending against Tada's
           handbook F = 1.4995 (quoted accuracy 0.5%): -0.16%
  conv     the beam of examples/beam/in.beam (height L, span 2L, 0.1 L overhang,
           crack x = 0.3 L, a = 0.5 L, load at x = 0.75 L; point load and point
           supports, the left one pinned in x) at four refinements, and the
           deck's built (rounded) geometry at L/d 176 with the 3 disks of each
           support and of the load as rigid patches of width 2d, at three
  bc       the boundary modelling: point / rigid patch / uniform-pressure load,
           point / rigid patch supports (width 2d or 3d), which support pinned
           in x, every node of a patch held in x, both supports held in x (not
           the deck), the built geometry at L/d 22, 44, 88, 176, a body d/2
           beyond the disk centres on every face, nu = 0, 1/7, 0.3, E = 1 and 7;
           on each, the crack-opening fits of benchmarks/beam_mode_mixity.py
           (the same windows in d) applied to the FE crack faces
  overhang the left overhang from 0 to 1 L (point supports)
The deck holds its supports in y bilaterally (they can pull), as the patches here.
Sign convention: crack-tip frame e1 = +y (growth), e2 = -x; K_II > 0 gives a
negative MTS angle, a kink towards +x, the side of the load.

    /usr/bin/python3 benchmarks/beam_fe.py            # everything, ~2.5 min on one loaded core
    /usr/bin/python3 benchmarks/beam_fe.py --quick    # coarser, fewer variants, ~1 min
Writes benchmarks/results/beam_fe/results.json.
"""
import argparse
import json
import math
import os
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.spatial import Delaunay, cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "benchmarks", "results", "beam_fe")

# ---------------------------------------------------------------- mesh


def _march(p0, p1, hfun, fixed_s=()):
    """points along the segment p0 -> p1 (both included), spacing ~ hfun(point),
    with the arc-length positions fixed_s forced in"""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = np.linalg.norm(p1 - p0)
    t = (p1 - p0) / length
    fixed_s = sorted(s for s in fixed_s if 0.0 < s < length)
    knots = [0.0] + list(fixed_s) + [length]
    out = [0.0]
    for s0, s1 in zip(knots[:-1], knots[1:]):
        # march from s0 by the local size, then stretch the steps so that s1 is hit exactly
        s, pts = s0, []
        while True:
            h = hfun(p0 + s * t)
            if s + 1.5 * h >= s1:
                break
            s += h
            pts.append(s)
        if pts:
            send = pts[-1] + hfun(p0 + pts[-1] * t)
            pts = [s0 + (x - s0) * (s1 - s0) / (send - s0) for x in pts]
        out += pts + [s1]
    s = np.array(out)
    return p0[None, :] + s[:, None] * t[None, :]


def attractor_rings(att, H, hmax, xa, xb, g_att):
    """candidate nodes about each attractor (cx, cy, hs, extent) on the face y = cy of the
    strip [0, H] within xa..xb: "stadium" rings about the segment |x - cx| <= extent, spacing
    hs out to a distance extent, then graded by g_att; straight over the segment, quarter
    circles at its ends. A list of ("att", points, spacing)."""
    out = []
    for cx, cy, hs, ext in att:
        if not (xa - ext - 0.2 <= cx <= xb + ext + 0.2):
            continue
        sgn = 1.0 if cy < 0.5 * H else -1.0
        r = 0.0
        while r < 3.0:
            s = hs + g_att * max(0.0, r - ext)
            if s >= hmax:
                break
            r += s
            n = max(1, int(math.ceil(0.5 * math.pi * r / s)))
            th = 0.5 * math.pi * np.arange(0, n) / n
            left = np.c_[cx - ext - r * np.cos(th), cy + sgn * r * np.sin(th)]
            right = np.c_[cx + ext + r * np.cos(th), cy + sgn * r * np.sin(th)]
            m = max(1, int(round(2 * ext / s)))
            top = np.c_[cx - ext + 2 * ext * np.arange(0, m + 1) / m, np.full(m + 1, cy + sgn * r)]
            out.append(("att", np.vstack([left, right, top]), s))
    return out


def attractor_size(att, hmax, g_att):
    """the element size the attractors (cx, cy, hs, extent) ask for at p: hs over the segment
    |x - cx| <= extent of the face y = cy and out to a distance extent, graded by g_att beyond"""
    def h_at(p):
        h = hmax
        for cx, cy, hs, ext in att:
            dist = math.hypot(max(0.0, abs(p[0] - cx) - ext), p[1] - cy)
            h = min(h, hs + g_att * max(0.0, dist - ext))
        return h
    return h_at


def quadratic(X, T3, tip_nodes, quarter):
    """T6 elements from the corner mesh T3 on nodes X: (T6 with the mids of edges 01, 12, 20,
    the midside nodes' positions, their edges' end nodes); quarter: the midside nodes of
    the edges at tip_nodes at the quarter point"""
    es = np.sort(np.vstack([T3[:, [0, 1]], T3[:, [1, 2]], T3[:, [2, 0]]]), axis=1)
    uniq, inv = np.unique(es, axis=0, return_inverse=True)
    mid = 0.5 * (X[uniq[:, 0]] + X[uniq[:, 1]])
    if quarter:
        for tn in tip_nodes:
            for k, (i, j) in enumerate(uniq):
                if i == tn or j == tn:
                    o = j if i == tn else i
                    mid[k] = 0.75 * X[tn] + 0.25 * X[o]
    return np.hstack([T3, len(X) + inv.reshape(3, len(T3)).T]), mid, uniq


def min_angle(X, T3):
    """the smallest interior angle of the corner mesh, degrees"""
    pa, pb, pc = X[T3[:, 0]], X[T3[:, 1]], X[T3[:, 2]]
    ang = []
    for u, v, w in ((pa, pb, pc), (pb, pc, pa), (pc, pa, pb)):
        e1, e2 = v - u, w - u
        c = (e1 * e2).sum(1) / np.linalg.norm(e1, axis=1) / np.linalg.norm(e2, axis=1)
        ang.append(np.degrees(np.arccos(np.clip(c, -1, 1))))
    return float(np.min(ang))


def triangulate(pts, hfun, width):
    """Delaunay triangles of the points (duplicates within 1e-9 (1 + width) dropped), without
    slivers of area below 1e-6 h^2, counter-clockwise: (points, triangles)"""
    _, ui = np.unique(np.round(pts / (1e-9 * (1 + abs(width))), 0), axis=0, return_index=True)
    pts = pts[np.sort(ui)]
    tri = Delaunay(pts).simplices
    pa, pb, pc = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    area = 0.5 * ((pb[:, 0] - pa[:, 0]) * (pc[:, 1] - pa[:, 1]) - (pb[:, 1] - pa[:, 1]) * (pc[:, 0] - pa[:, 0]))
    hmin = np.array([hfun(p) for p in (pa + pb + pc) / 3.0])
    good = np.abs(area) > 1e-6 * hmin ** 2
    tri, area = tri[good], area[good]
    tri[area < 0] = tri[area < 0][:, [0, 2, 1]]
    return pts, tri


class Mesh:
    """T6 mesh of the rectangle [x0, x1] x [0, H] with an edge crack along
    x = xc from y = 0 to y = a (tip at (xc, a))."""

    def __init__(self, x0, x1, H, xc, a, hmax, dtheta, r1, attractors=(), quarter=True):
        self.x0, self.x1, self.H, self.xc, self.a = x0, x1, H, xc, a
        tip = np.array([xc, a])
        self.tip = tip
        # attractors: (cx, cy, hs, extent): uniform spacing hs over |x - cx| <= extent on
        # the face y = cy, graded by 0.25 per unit distance beyond
        att = list(attractors)
        g_att = 0.25

        def h_tip(p):
            r = math.hypot(p[0] - tip[0], p[1] - tip[1])
            return min(hmax, max(r, r1) * dtheta)

        h_at = attractor_size(att, hmax, g_att)

        def hfun(p):
            return min(h_tip(p), h_at(p))

        self.hfun = hfun
        # ring radii about the tip
        radii = [r1]
        rmax = math.hypot(max(x1 - xc, xc - x0), max(a, H - a)) + hmax
        while radii[-1] < rmax:
            radii.append(radii[-1] + min(hmax, radii[-1] * dtheta))
        radii = np.array(radii)
        # the shared line x = xc: tip, y = a -/+ r, ends
        ys = [a] + [a - r for r in radii if a - r > 0.5 * min(hmax, r * dtheta)] + \
             [a + r for r in radii if H - (a + r) > 0.5 * min(hmax, r * dtheta)] + [0.0, H]
        line = np.array([[xc, y] for y in sorted(ys)])
        halves = []
        for side, (xa, xb) in ((-1, (x0, xc)), (+1, (xc, x1))):
            # fixed boundary points: the shared line, then the other three sides
            bpts = [line]
            for p0, p1 in (((xa, 0.0), (xb, 0.0)), ((xa, H), (xb, H)),
                           ((x0, 0.0), (x0, H)) if side < 0 else ((x1, 0.0), (x1, H))):
                fixed = []
                if p0[1] == p1[1]:   # a horizontal face: force the attractors' uniform points in
                    for cx, cy, hs, ext in att:
                        if abs(cy - p0[1]) < 1e-12:
                            n = int(round(ext / hs))
                            for j in range(-n, n + 1):
                                x = cx + j * hs
                                if xa + 0.3 * hs < x < xb - 0.3 * hs:
                                    fixed.append(x - p0[0])
                bpts.append(_march(p0, p1, hfun, fixed))
            B = np.vstack(bpts)
            # tip rings (interior angles), then attractor rings, each only where it sets the size
            cands = []
            for r in radii:
                s = min(hmax, r * dtheta)
                n = max(2, int(math.ceil(math.pi * r / s)))
                th = -0.5 * math.pi + math.pi * np.arange(1, n) / n
                if side < 0:
                    th = th + math.pi
                P = tip[None, :] + r * np.c_[np.cos(th), np.sin(th)]
                cands.append(("tip", P, s))
            cands += attractor_rings(att, H, hmax, xa, xb, g_att)
            acc = [B]
            tree = cKDTree(B)
            for kind, P, s in cands:
                inside = (P[:, 0] > xa) & (P[:, 0] < xb) & (P[:, 1] > 0) & (P[:, 1] < H)
                P = P[inside]
                if len(P) == 0:
                    continue
                hp = np.array([hfun(p) for p in P])
                own = np.array([(h_tip(p) if kind == "tip" else h_at(p)) for p in P])
                keep = own <= 1.0001 * hp * (1.25 if kind == "tip" else 1.25)
                # away from the boundary by half the local size
                db = np.minimum.reduce([P[:, 0] - xa, xb - P[:, 0], P[:, 1], H - P[:, 1]])
                keep &= db > 0.55 * hp
                P, hp = P[keep], hp[keep]
                if len(P) == 0:
                    continue
                dist, _ = tree.query(P)
                ok = dist > 0.6 * hp
                P = P[ok]
                if len(P):
                    acc.append(P)
                    tree = cKDTree(np.vstack(acc))
            halves.append(triangulate(np.vstack(acc), hfun, x1 - x0))
        # merge: the right half's nodes on x = xc with y >= a are the left half's
        (PL, TL), (PR, TR) = halves
        on_line_L = np.where(np.abs(PL[:, 0] - xc) < 1e-12)[0]
        key = {round(PL[i, 1], 12): i for i in on_line_L}
        mapR = np.arange(len(PR)) + len(PL)
        side_flag = np.zeros(len(PL) + len(PR), int)
        for i in np.where(np.abs(PR[:, 0] - xc) < 1e-12)[0]:
            y = PR[i, 1]
            if y >= a - 1e-12:
                mapR[i] = key[round(y, 12)]
            else:
                side_flag[mapR[i]] = -1
        for i in on_line_L:
            if PL[i, 1] < a - 1e-12:
                side_flag[i] = +1
        X = np.vstack([PL, PR])
        T3 = np.vstack([TL, mapR[TR]])
        used = np.unique(T3)
        renum = -np.ones(len(X), int)
        renum[used] = np.arange(len(used))
        X, side_flag, T3 = X[used], side_flag[used], renum[T3]
        self.side = side_flag          # +1: left crack face copy, -1: right copy, 0 other
        self.tip_node = int(np.argmin(np.hypot(X[:, 0] - xc, X[:, 1] - a)))
        # midside nodes
        nv, ne = len(X), len(T3)
        self.T, mid, uniq = quadratic(X, T3, (self.tip_node,), quarter)
        # crack-face midside nodes inherit the side of their end nodes
        s1, s2 = side_flag[uniq[:, 0]], side_flag[uniq[:, 1]]
        midside_side = np.where(s1 != 0, s1, s2) * ((np.abs(mid[:, 0] - xc) < 1e-12) & (mid[:, 1] < a))
        self.X = np.vstack([X, mid])
        self.side = np.concatenate([side_flag, midside_side])
        self.nv = nv
        self.ne = ne
        self.nn = len(self.X)
        self.min_angle = min_angle(X, T3)

    def boundary_nodes(self, pred):
        return np.where(pred(self.X[:, 0], self.X[:, 1]))[0]


# ---------------------------------------------------------------- elasticity

# 6-point Gauss rule on the triangle (degree 4)
_a1, _b1, _w1 = 0.445948490915965, 0.108103018168070, 0.223381589678011
_a2, _b2, _w2 = 0.091576213509771, 0.816847572980459, 0.109951743655322
GP = np.array([[_a1, _a1], [_b1, _a1], [_a1, _b1], [_a2, _a2], [_b2, _a2], [_a2, _b2]])
GW = 0.5 * np.array([_w1, _w1, _w1, _w2, _w2, _w2])


def shape6(xi, eta):
    l1, l2, l3 = 1.0 - xi - eta, xi, eta
    N = np.array([l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), l3 * (2 * l3 - 1), 4 * l1 * l2, 4 * l2 * l3, 4 * l3 * l1])
    dxi = np.array([-(4 * l1 - 1), 4 * l2 - 1, 0.0, 4 * (l1 - l2), 4 * l3, -4 * l3])
    deta = np.array([-(4 * l1 - 1), 0.0, 4 * l3 - 1, -4 * l2, 4 * l2, 4 * (l1 - l3)])
    return N, np.stack([dxi, deta], axis=1)   # (6,), (6,2)


SHAPES = [shape6(*g) for g in GP]


def dmat(E, nu):
    return E / (1 - nu * nu) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, 0.5 * (1 - nu)]])


def gauss_data(mesh, elems=None):
    """per element and Gauss point: x (ne,6,2), dN/dx (ne,6,6,2), weight*detJ (ne,6)"""
    T = mesh.T if elems is None else mesh.T[elems]
    Xe = mesh.X[T]                              # (ne,6,2)
    xs, dNs, ws = [], [], []
    for (N, dN), w in zip(SHAPES, GW):
        J = np.einsum("eki,kj->eij", Xe, dN)    # dx_i/dxi_j
        det = J[:, 0, 0] * J[:, 1, 1] - J[:, 0, 1] * J[:, 1, 0]
        inv = np.stack([np.stack([J[:, 1, 1], -J[:, 0, 1]], 1), np.stack([-J[:, 1, 0], J[:, 0, 0]], 1)], 1) / det[:, None, None]
        dNx = np.einsum("kj,eji->eki", dN, inv)  # (ne,6,2)
        xs.append(np.einsum("k,eki->ei", N, Xe))
        dNs.append(dNx)
        ws.append(w * det)
    x = np.stack(xs, 1)
    dNx = np.stack(dNs, 1)
    wdet = np.stack(ws, 1)
    if np.any(wdet <= 0):
        raise RuntimeError("inverted element")
    return x, dNx, wdet


def bmat(dNx):
    """(..., 6, 2) -> B (..., 3, 12) for dofs (u0, v0, u1, v1, ...)"""
    sh = dNx.shape[:-2]
    B = np.zeros(sh + (3, 12))
    B[..., 0, 0::2] = dNx[..., 0]
    B[..., 1, 1::2] = dNx[..., 1]
    B[..., 2, 0::2] = dNx[..., 1]
    B[..., 2, 1::2] = dNx[..., 0]
    return B


def stiffness(mesh, E, nu):
    x, dNx, wdet = gauss_data(mesh)
    B = bmat(dNx)                                   # (ne,6,3,12)
    D = dmat(E, nu)
    DB = np.matmul(D, B) * wdet[..., None, None]
    Ke = np.matmul(np.swapaxes(B, -1, -2), DB).sum(1)
    dofs = np.stack([2 * mesh.T, 2 * mesh.T + 1], 2).reshape(mesh.ne, 12)
    rows = np.repeat(dofs, 12, axis=1).ravel()
    cols = np.tile(dofs, (1, 12)).ravel()
    n = 2 * mesh.nn
    return sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(n, n)).tocsc()


def solve(K, f, fixed, values):
    n = K.shape[0]
    u = np.zeros(n)
    fixed = np.asarray(fixed, int)
    u[fixed] = values
    free = np.setdiff1d(np.arange(n), fixed)
    rhs = f[free] - K[free][:, fixed] @ u[fixed]
    u[free] = spla.spsolve(K[free][:, free].tocsc(), rhs)
    r = K @ u - f
    return u, r


# ---------------------------------------------------------------- Williams fields


def williams(x1, x2, KI, KII, T, E, nu):
    """plane-stress Williams field in the tip frame: displacements (u1, u2), stresses (s11, s22, s12)"""
    mu = E / (2 * (1 + nu))
    kap = (3 - nu) / (1 + nu)
    r = np.hypot(x1, x2)
    th = np.arctan2(x2, x1)
    c, s = np.cos(th / 2), np.sin(th / 2)
    c3, s3 = np.cos(1.5 * th), np.sin(1.5 * th)
    f = np.sqrt(r / (2 * np.pi)) / (2 * mu)
    u1 = KI * f * c * (kap - 1 + 2 * s * s) + KII * f * s * (kap + 1 + 2 * c * c) + T * x1 / E
    u2 = KI * f * s * (kap + 1 - 2 * c * c) - KII * f * c * (kap - 1 - 2 * s * s) - nu * T * x2 / E
    g = 1.0 / np.sqrt(2 * np.pi * r)
    s11 = KI * g * c * (1 - s * s3) - KII * g * s * (2 + c * c3) + T
    s22 = KI * g * c * (1 + s * s3) + KII * g * s * c * c3
    s12 = KI * g * c * s * c3 + KII * g * c * (1 - s * s3)
    return u1, u2, s11, s22, s12


def check_williams(E=1.0, nu=1.0 / 7.0):
    """the auxiliary field is an elastic solution: strains from finite differences of u
    match the compliance of sigma, and div sigma = 0 (relative residuals)"""
    rng = np.random.default_rng(1)
    r = rng.uniform(0.2, 1.0, 50)
    th = rng.uniform(-3.0, 3.0, 50)
    x1, x2 = r * np.cos(th), r * np.sin(th)
    h = 1e-5
    worst = 0.0
    for KI, KII, T in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        u = lambda a, b: williams(a, b, KI, KII, T, E, nu)
        d1 = [(p - m) / (2 * h) for p, m in zip(u(x1 + h, x2), u(x1 - h, x2))]
        d2 = [(p - m) / (2 * h) for p, m in zip(u(x1, x2 + h), u(x1, x2 - h))]
        _, _, s11, s22, s12 = u(x1, x2)
        e11 = (s11 - nu * s22) / E
        e22 = (s22 - nu * s11) / E
        g12 = 2 * (1 + nu) * s12 / E
        scale = np.abs(np.stack([e11, e22, g12])).max() + 1e-300
        worst = max(worst, np.abs(d1[0] - e11).max() / scale, np.abs(d2[1] - e22).max() / scale,
                    np.abs(d2[0] + d1[1] - g12).max() / scale)
        div1 = d1[2] + d2[4]
        div2 = d1[4] + d2[3]
        sscale = np.abs(np.stack([s11, s22, s12])).max() / r.min()
        worst = max(worst, np.abs(div1).max() / sscale, np.abs(div2).max() / sscale)
    return worst


# ---------------------------------------------------------------- K extraction


def frame(mesh):
    """rotation R (rows e1, e2): e1 along the crack growth, e2 = e1 turned by +90 deg;
    the straight beam crack's is e1 = +y, e2 = -x (a mesh of a curved crack carries its own R)"""
    return getattr(mesh, "R", np.array([[0.0, 1.0], [-1.0, 0.0]]))


def interaction(mesh, u, E, nu, rin, rout, gd=None):
    """K_I, K_II and J by the domain interaction integral over the ring rin < r < rout
    (q = 1 inside rin, linear in r to 0 at rout; q interpolated by the element shape functions)"""
    R = frame(mesh)
    tip = mesh.tip
    rn = np.hypot(mesh.X[:, 0] - tip[0], mesh.X[:, 1] - tip[1])
    qn = np.clip((rout - rn) / (rout - rin), 0.0, 1.0)
    qe = qn[mesh.T]
    elems = np.where((qe.max(1) > 0) & (qe.min(1) < 1))[0]
    x, dNx, wdet = gauss_data(mesh, elems)
    T = mesh.T[elems]
    ue = u.reshape(-1, 2)[T]                                    # (ne,6,2)
    gradu = np.einsum("eki,egkj->egij", ue, dNx)                # du_i/dx_j
    gradq = np.einsum("ek,egkj->egj", qe[elems], dNx)
    D = dmat(E, nu)
    eps = np.stack([gradu[..., 0, 0], gradu[..., 1, 1], gradu[..., 0, 1] + gradu[..., 1, 0]], -1)
    sv = eps @ D.T                                              # (ne,g,3)
    S = np.stack([np.stack([sv[..., 0], sv[..., 2]], -1), np.stack([sv[..., 2], sv[..., 1]], -1)], -2)
    # to the tip frame
    Sl = np.einsum("ia,egab,jb->egij", R, S, R)
    Gl = np.einsum("ia,egab,jb->egij", R, gradu, R)
    ql = np.einsum("ia,ega->egi", R, gradq)
    xl = np.einsum("ia,ega->egi", R, x - tip[None, None, :])
    x1, x2 = xl[..., 0], xl[..., 1]
    out = {}
    h = 1e-7 * np.hypot(x1, x2)
    # J (the actual field alone)
    W = 0.5 * np.einsum("egij,egij->eg", Sl, 0.5 * (Gl + np.swapaxes(Gl, -1, -2)))
    Jint = (Sl[..., 0, 0] * Gl[..., 0, 0] + Sl[..., 1, 0] * Gl[..., 1, 0] - W) * ql[..., 0] + \
           (Sl[..., 0, 1] * Gl[..., 0, 0] + Sl[..., 1, 1] * Gl[..., 1, 0]) * ql[..., 1]
    out["J"] = float((Jint * wdet).sum())
    for name, (KI, KII) in (("KI", (1.0, 0.0)), ("KII", (0.0, 1.0))):
        a = williams(x1, x2, KI, KII, 0.0, E, nu)
        ap = williams(x1 + h, x2, KI, KII, 0.0, E, nu)
        am = williams(x1 - h, x2, KI, KII, 0.0, E, nu)
        du11 = (ap[0] - am[0]) / (2 * h)       # du1aux/dx1
        du21 = (ap[1] - am[1]) / (2 * h)       # du2aux/dx1
        s11, s22, s12 = a[2], a[3], a[4]
        # W_int = sigma_aux : eps
        e11, e22, e12 = Gl[..., 0, 0], Gl[..., 1, 1], 0.5 * (Gl[..., 0, 1] + Gl[..., 1, 0])
        Wint = s11 * e11 + s22 * e22 + 2 * s12 * e12
        # sum_j [sigma_ij u_aux_i,1 + sigma_aux_ij u_i,1 - Wint delta_1j] q,j
        t1 = Sl[..., 0, 0] * du11 + Sl[..., 1, 0] * du21 + s11 * Gl[..., 0, 0] + s12 * Gl[..., 1, 0] - Wint
        t2 = Sl[..., 0, 1] * du11 + Sl[..., 1, 1] * du21 + s12 * Gl[..., 0, 0] + s22 * Gl[..., 1, 0]
        I = float(((t1 * ql[..., 0] + t2 * ql[..., 1]) * wdet).sum())
        out[name] = 0.5 * E * I                # plane stress: I = 2 (K_I K_I^aux + K_II K_II^aux) / E
    return out


def extrapolate(mesh, u, E, rmax, rmin=0.0):
    """K_I, K_II from the crack-face jump at the face nodes with rmin < r <= rmax,
    K(r) = E/8 sqrt(2 pi/r) jump fitted as K0 + B r"""
    R = frame(mesh)
    tip = mesh.tip
    L = np.where(mesh.side == +1)[0]
    Rr = np.where(mesh.side == -1)[0]
    key = {round(mesh.X[j, 1], 12): j for j in Rr}
    rows = []
    U = u.reshape(-1, 2)
    for i in L:
        y = mesh.X[i, 1]
        j = key.get(round(y, 12))
        if j is None:
            continue
        r = tip[1] - y
        if not (rmin < r <= rmax):
            continue
        jump = R @ (U[i] - U[j])                 # upper (left, x2 > 0) minus lower face
        rows.append((r, jump[1], jump[0]))
    rows = np.array(sorted(rows))
    r = rows[:, 0]
    f = E / 8.0 * np.sqrt(2 * np.pi / r)
    KI = np.polyfit(r, f * rows[:, 1], 1)[1]
    KII = np.polyfit(r, f * rows[:, 2], 1)[1]
    return {"KI": float(KI), "KII": float(KII), "nodes": int(len(r))}


def mts_deg(KI, KII):
    """MTS kink angle (deg) in the tip frame: tan(th/2) = (1 - sqrt(1 + 8 r^2)) / (4 r), r = K_II/K_I"""
    if KI <= 0:
        return None                      # the crack faces would close: no MTS angle (no contact here)
    r = KII / KI
    if abs(r) < 1e-14:
        return 0.0
    return math.degrees(2.0 * math.atan((1.0 - math.sqrt(1.0 + 8.0 * r * r)) / (4.0 * r)))


# ---------------------------------------------------------------- problems

DOMAINS = ((0.02, 0.05), (0.05, 0.10), (0.10, 0.20))   # in units of the crack length's scale L
COD_WINDOWS_D = ((1.5, 6.0), (2.0, 10.0), (3.0, 15.0), (5.0, 25.0))   # beam_mode_mixity.py's RANGES


def kvalues(mesh, u, E, nu, scale, P=1.0):
    """interaction integral over DOMAINS (times scale) and extrapolation, K per unit P"""
    res = {"domains": []}
    for rin, rout in DOMAINS:
        k = interaction(mesh, u, E, nu, rin * scale, rout * scale)
        res["domains"].append({"rin": rin, "rout": rout, "KI": k["KI"] / P, "KII": k["KII"] / P,
                               "ratio": k["KII"] / k["KI"],
                               "J_check": (k["KI"] ** 2 + k["KII"] ** 2) / E / k["J"] - 1.0})
    ex = extrapolate(mesh, u, E, 0.05 * scale)
    res["extrap"] = {"KI": ex["KI"] / P, "KII": ex["KII"] / P, "ratio": ex["KII"] / ex["KI"], "nodes": ex["nodes"],
                     "r_max": 0.05}
    d = res["domains"]
    res["KI"] = float(np.mean([x["KI"] for x in d]))
    res["KII"] = float(np.mean([x["KII"] for x in d]))
    res["ratio"] = res["KII"] / res["KI"]
    res["ratio_spread"] = float(max(x["ratio"] for x in d) - min(x["ratio"] for x in d))
    res["mts_deg"] = mts_deg(res["KI"], res["KII"])
    return res


def verify_williams(level, E=1.0, nu=1.0 / 7.0, KI=1.0, KII=0.45, T=-0.7, quarter=True):
    """cracked square [-1,1] x [0,2], crack x = 0, 0 < y < 1, the exact field on its outer boundary"""
    hmax, dth, r1 = level
    m = Mesh(-1.0, 1.0, 2.0, 0.0, 1.0, hmax, dth, r1, quarter=quarter)
    K = stiffness(m, E, nu)
    X = m.X
    b = np.where((np.abs(X[:, 0] + 1) < 1e-12) | (np.abs(X[:, 0] - 1) < 1e-12) |
                 (np.abs(X[:, 1]) < 1e-12) | (np.abs(X[:, 1] - 2) < 1e-12))[0]
    R = frame(m)
    xl = (X[b] - m.tip) @ R.T
    x2 = xl[:, 1] + 1e-14 * m.side[b]           # crack-face copies on their own side of the cut
    u1, u2, *_ = williams(xl[:, 0], x2, KI, KII, T, E, nu)
    ug = np.c_[u1, u2] @ R                       # back to global
    fixed = np.concatenate([2 * b, 2 * b + 1])
    vals = np.concatenate([ug[:, 0], ug[:, 1]])
    u, _ = solve(K, np.zeros(2 * m.nn), fixed, vals)
    k = kvalues(m, u, E, nu, 1.0)
    errs = [max(abs(d["KI"] - KI) / KI, abs(d["KII"] - KII) / KII) for d in k["domains"]]
    ex = k["extrap"]
    return {"nodes": m.nn, "min_angle_deg": m.min_angle, "exact": {"KI": KI, "KII": KII, "T": T},
            "domains": k["domains"], "max_rel_error_interaction": float(max(errs)),
            "extrap": ex, "rel_error_extrap": float(max(abs(ex["KI"] - KI) / KI, abs(ex["KII"] - KII) / KII))}


def verify_bending(level, E=1.0, nu=1.0 / 7.0):
    """single-edge-notched strip W = 1, a = 0.5, half-length 4, pure bending moment M = 1
    (linear traction on the end faces); Tada: K_I = 6 M / W^2 sqrt(pi a) F, F(0.5) = 1.4995"""
    hmax, dth, r1 = level
    m = Mesh(-4.0, 4.0, 1.0, 0.0, 0.5, hmax, dth, r1)
    K = stiffness(m, E, nu)
    f = np.zeros(2 * m.nn)
    # end faces: sigma_xx = 12 M (y - 1/2) / W^3 with outward normal -/+ x; M = 1 opens the crack at y = 0
    for xe, sgn in ((-4.0, -1.0), (4.0, 1.0)):
        # quadratic edges: find edges of elements on the face
        Tm = m.T
        on = np.abs(m.X[Tm, 0] - xe) < 1e-12          # (ne,6)
        for (i, j, k) in ((0, 1, 3), (1, 2, 4), (2, 0, 5)):
            sel = np.where(on[:, i] & on[:, j])[0]
            for e in sel:
                n0, n1, nm = Tm[e, i], Tm[e, j], Tm[e, k]
                y0, y1 = m.X[n0, 1], m.X[n1, 1]
                # 3-point Gauss along the edge, quadratic shape functions
                for s, w in zip((-math.sqrt(0.6), 0.0, math.sqrt(0.6)), (5 / 9, 8 / 9, 5 / 9)):
                    Ns = (0.5 * s * (s - 1), 0.5 * s * (s + 1), 1 - s * s)
                    y = 0.5 * (y0 + y1) + 0.5 * s * (y1 - y0)
                    tx = sgn * (-12.0 * (y - 0.5))           # sigma_xx = -12 M (y - 1/2): tension at y = 0
                    for nn, Nv in zip((n0, n1, nm), Ns):
                        f[2 * nn] += tx * Nv * w * 0.5 * abs(y1 - y0)
    # rigid modes: the mid-height nodes of the two ends
    nA = int(np.argmin(np.hypot(m.X[:, 0] + 4, m.X[:, 1] - 0.5)))
    nB = int(np.argmin(np.hypot(m.X[:, 0] - 4, m.X[:, 1] - 0.5)))
    u, r = solve(K, f, [2 * nA, 2 * nA + 1, 2 * nB + 1], [0.0, 0.0, 0.0])
    k = kvalues(m, u, E, nu, 1.0)
    F = k["KI"] / (6.0 * math.sqrt(math.pi * 0.5))
    return {"nodes": m.nn, "F": F, "F_tada": 1.4995, "rel_diff": F / 1.4995 - 1.0, "KII_over_KI": k["ratio"],
            "reaction_max": float(np.abs(r[[2 * nA, 2 * nA + 1, 2 * nB + 1]]).max()), "extrap_F":
            k["extrap"]["KI"] / (6.0 * math.sqrt(math.pi * 0.5))}


def deck_geometry(Ld):
    """the crack line, tip, load point, second support and height the deck builds at phi = 0
    (examples/beam/in.beam), in units of L"""
    L = float(Ld)
    ny = round(L / (math.sqrt(3) / 2)) + 1
    Hc = (ny - 1) * math.sqrt(3) / 2
    xs2 = math.floor(2 * L + 0.5)
    offt = ((ny - 1) % 2) * 0.5
    xP = math.floor(0.75 * L - offt + 0.5) + offt
    xc0 = math.floor(0.6 * L) / 2 + 0.25
    q = math.sqrt(3) / 4
    a = 0.5 * L
    nlast = 2 * math.floor((a / q - 1.5) / 2 + 0.5) + 1
    ytip = (nlast + 0.5) * q
    jg = nlast // 2
    xg = xc0 - 0.5 * (jg % 2)
    fr = xg - math.floor(xg)
    xc = xc0 + (abs(fr - 0.25) > 0.1) * (0.5 - (0.3 * L < xc0))
    return {"H": Hc / L, "xc": xc / L, "a": ytip / L, "xP": xP / L, "xs2": xs2 / L, "x0": -0.1, "x1": 2.1,
            "d": 1.0 / L}


NOMINAL = {"H": 1.0, "xc": 0.3, "a": 0.5, "xP": 0.75, "xs2": 2.0, "x0": -0.1, "x1": 2.1}


def beam_attractors(g, hs, dpatch, wload, wsup):
    """the mesh's refinement at the beam's two supports and its load point: spacing hs over
    2 disk diameters dpatch (or the patches' half width and 2 hs beyond)"""
    ext = max(2.0 * dpatch, 0.5 * max(wload, wsup) + 2 * hs)
    return ((0.0, 0.0, hs, ext), (g["xs2"], 0.0, hs, ext), (g["xP"], g["H"], hs, ext))


def beam_bcs(m, g, load="point", wload=0.0, wsup=0.0, pin="left", sup_pin_all=False):
    """the beam's supports and load on mesh m (any mesh of the rectangle; beam() below):
    fixed dofs, their values, the load vector, the two support and the load nodes"""
    X = m.X
    tol = 1e-9

    def face_nodes(cx, y, w):
        on = np.abs(X[:, 1] - y) < tol
        if w <= 0:
            i = np.where(on)[0]
            return i[[int(np.argmin(np.abs(X[i, 0] - cx)))]]
        return np.where(on & (np.abs(X[:, 0] - cx) <= 0.5 * w + tol))[0]

    s1 = face_nodes(0.0, 0.0, wsup)
    s2 = face_nodes(g["xs2"], 0.0, wsup)
    c1 = face_nodes(0.0, 0.0, 0.0)
    c2 = face_nodes(g["xs2"], 0.0, 0.0)
    fixed = list(2 * s1 + 1) + list(2 * s2 + 1)
    if pin in ("left", "both"):
        fixed += list(2 * (s1 if sup_pin_all else c1))
    if pin in ("right", "both"):
        fixed += list(2 * (s2 if sup_pin_all else c2))
    vals = [0.0] * len(fixed)
    f = np.zeros(2 * m.nn)
    if load == "point":
        lp = face_nodes(g["xP"], g["H"], 0.0)
        f[2 * lp + 1] = -1.0
    elif load == "rigid":
        lp = face_nodes(g["xP"], g["H"], wload)
        fixed += list(2 * lp + 1)
        vals += [-1.0] * len(lp)
    elif load == "pressure":
        lp = face_nodes(g["xP"], g["H"], wload)
        lo, hi = g["xP"] - 0.5 * wload - tol, g["xP"] + 0.5 * wload + tol
        Tm = m.T
        for (i, j, k) in ((0, 1, 3), (1, 2, 4), (2, 0, 5)):
            for e in np.where((np.abs(X[Tm[:, i], 1] - g["H"]) < tol) & (np.abs(X[Tm[:, j], 1] - g["H"]) < tol))[0]:
                n0, n1, nm = Tm[e, i], Tm[e, j], Tm[e, k]
                if lo <= min(X[n0, 0], X[n1, 0]) and max(X[n0, 0], X[n1, 0]) <= hi:
                    ln = abs(X[n1, 0] - X[n0, 0])
                    f[2 * n0 + 1] -= ln / 6 / wload
                    f[2 * n1 + 1] -= ln / 6 / wload
                    f[2 * nm + 1] -= 4 * ln / 6 / wload
    return fixed, vals, f, s1, s2, lp


def beam(level, geom=None, E=1.0, nu=1.0 / 7.0, load="point", wload=0.0, wsup=0.0, pin="left",
         sup_pin_all=False, dpatch=1.0 / 88, quarter=True, mesh_cache=None):
    """the beam; load: point | rigid (uniform v over width wload, free in x) | pressure (uniform
    traction over wload); supports: v = 0 over width wsup (0: one node) at x = 0 and x = xs2;
    pin: left | right | both (u = 0 at the middle node of that support / of both);
    sup_pin_all: u = 0 on every node of the pinned support patch(es) (a single pinned point
    under two pins is not well posed in a continuum: its stiffness vanishes as the mesh refines)"""
    g = dict(NOMINAL if geom is None else geom)
    hmax, dth, r1 = level
    hs = dpatch / (4.0 if hmax > 0.03 else 8.0)
    att = beam_attractors(g, hs, dpatch, wload, wsup)
    key = (level, tuple(sorted(g.items())), att, quarter)
    if mesh_cache is not None and key in mesh_cache:
        m = mesh_cache[key]
    else:
        m = Mesh(g["x0"], g["x1"], g["H"], g["xc"], g["a"], hmax, dth, r1, att, quarter=quarter)
        if mesh_cache is not None:
            mesh_cache[key] = m
    kkey = (id(m), E, nu)
    if mesh_cache is not None and kkey in mesh_cache:
        K = mesh_cache[kkey]
    else:
        K = stiffness(m, E, nu)
        if mesh_cache is not None:
            mesh_cache[kkey] = K
    fixed, vals, f, s1, s2, lp = beam_bcs(m, g, load, wload, wsup, pin, sup_pin_all)
    u, r = solve(K, f, fixed, vals)
    P = -float(r[2 * lp + 1].sum()) if load == "rigid" else -float(f[1::2].sum())
    k = kvalues(m, u, E, nu, 1.0, P)
    k["reactions"] = {"V1": float(r[2 * s1 + 1].sum() / P), "V2": float(r[2 * s2 + 1].sum() / P),
                      "H1": float(r[0::2][s1].sum() / P), "H2": float(r[0::2][s2].sum() / P)}
    # the lattice benchmark's crack-opening fits (benchmarks/beam_mode_mixity.py): jump/sqrt(r)
    # fitted as A + B r over windows in units of d = dpatch, ratio |A_slide / A_open|
    k["cod_windows"] = []
    for lo, hi in COD_WINDOWS_D:
        ex = extrapolate(m, u, E, hi * dpatch, lo * dpatch)
        k["cod_windows"].append({"r_from_d": lo, "r_to_d": hi, "d": dpatch, "nodes": ex["nodes"],
                                 "ratio": abs(ex["KII"] / ex["KI"])})
    k["nodes"] = m.nn
    k["dofs"] = 2 * m.nn
    k["min_angle_deg"] = m.min_angle
    k["load_nodes"] = int(len(lp))
    k["support_nodes"] = [int(len(s1)), int(len(s2))]
    return k


def paper():
    M, V = 0.1875, 0.625
    KI = 8.76 * M * math.sqrt(math.pi * 0.5)
    KII = 1.39 * V * math.sqrt(math.pi * 0.5)
    return {"KI": KI, "KII": KII, "ratio": KII / KI, "mts_deg": mts_deg(KI, KII)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="coarser meshes, fewer variants (~1 min)")
    ap.add_argument("--out", default=OUT)
    args = ap.parse_args()
    t0 = time.time()
    # refinement levels: (h_max, dtheta, r1) in units of L
    levels = [(0.08, math.pi / 8, 2e-3), (0.04, math.pi / 12, 1e-3), (0.02, math.pi / 16, 5e-4),
              (0.012, math.pi / 24, 2.5e-4)]
    if args.quick:
        levels = levels[:3]
    lev_bc = levels[1]                                      # the boundary-modelling study
    lev_sweep = levels[1]                                   # the overhang sweep
    res = {"units": "L = 1, E = 1, P = 1 per unit thickness; K in P/sqrt(L); plane stress",
           "nu": 1.0 / 7.0,
           "frame": "tip frame e1 = +y (growth), e2 = -x; K_II > 0: MTS kink negative, towards +x (the load)",
           "levels": [{"h_max": h, "dtheta_deg": math.degrees(t), "r1": r} for h, t, r in levels],
           "interaction_domains_L": DOMAINS, "paper_formula": paper()}
    res["williams_field_selfcheck"] = check_williams()
    print(f"auxiliary Williams field: FD strain / equilibrium residual {res['williams_field_selfcheck']:.1e}")
    # ---- (1) verification
    res["verify_williams"] = []
    for lev in levels[:3]:
        v = verify_williams(lev)
        res["verify_williams"].append(v)
        print(f"verify exact Williams field (K_I 1, K_II 0.45, T -0.7), {2 * v['nodes']} dofs: interaction integral "
              f"max rel error {v['max_rel_error_interaction']:.1e}, displacement extrapolation {v['rel_error_extrap']:.1e}"
              f"  [{time.time() - t0:.0f} s]", flush=True)
    v = verify_williams(levels[1], quarter=False)
    res["verify_williams_no_quarter_point"] = v
    print(f"verify Williams, h_max {levels[1][0]} without quarter-point elements: interaction {v['max_rel_error_interaction']:.1e}, "
          f"extrapolation {v['rel_error_extrap']:.1e}", flush=True)
    vb = verify_bending(levels[1])
    res["verify_bending"] = vb
    print(f"verify SEN strip in pure bending, a/W 0.5: F = {vb['F']:.4f} (Tada 1.4995 +-0.5%: {100 * vb['rel_diff']:+.2f}%), "
          f"extrapolation {vb['extrap_F']:.4f}, K_II/K_I {vb['KII_over_KI']:.0e}  [{time.time() - t0:.0f} s]", flush=True)
    # ---- (2) convergence: A, nominal geometry, point load and supports; B, the deck's built geometry
    # at L/d 176 with the 3 disks of supports and load as rigid patches of width 2d
    cache = {}
    g176 = deck_geometry(176)
    deck176 = dict(geom=g176, load="rigid", wload=2 * g176["d"], wsup=2 * g176["d"], dpatch=g176["d"])
    res["convergence"] = []
    res["convergence_deck176"] = []
    for name, series, kw, levs in (("nominal, point load and supports", res["convergence"], {}, levels),
                                   ("built L/d 176, 2d patches", res["convergence_deck176"], deck176, levels[:3])):
        for lev in levs:
            k = beam(lev, mesh_cache=cache, **kw)
            k["level"] = {"h_max": lev[0], "dtheta_deg": math.degrees(lev[1]), "r1": lev[2]}
            series.append(k)
            print(f"beam {name}, h_max {lev[0]}, dtheta {math.degrees(lev[1]):.2f} deg, {k['dofs']} dofs: "
                  f"K_I {k['KI']:.5f} K_II {k['KII']:.5f} K_II/K_I {k['ratio']:.5f} (3 domains spread {k['ratio_spread']:.0e}; "
                  f"extrapolation {k['extrap']['ratio']:.5f}) MTS {k['mts_deg']:.2f} deg  [{time.time() - t0:.0f} s]", flush=True)
        cache.clear()
    # ---- (3) boundary modelling
    d88 = 1.0 / 88
    variants = [
        ("point load, point supports, left pinned (reference)", dict(), False),
        ("point supports, right pinned", dict(pin="right"), False),
        ("rigid load patch 2d, point supports", dict(load="rigid", wload=2 * d88), False),
        ("rigid load 2d + support patches 2d, L/d 88 (deck-like)", dict(load="rigid", wload=2 * d88, wsup=2 * d88), 88),
        ("deck-like 2d, every left-support node pinned in x", dict(load="rigid", wload=2 * d88, wsup=2 * d88, sup_pin_all=True), 88),
        ("rigid load 3d + support patches 3d, L/d 88", dict(load="rigid", wload=3 * d88, wsup=3 * d88), 88),
        ("pressure load 3d + support patches 3d, L/d 88", dict(load="pressure", wload=3 * d88, wsup=3 * d88), 88),
        ("nu = 0", dict(nu=0.0), False),
        ("nu = 0.3", dict(nu=0.3), False),
        ("E = 7", dict(E=7.0), False),
        ("nu = 0.3, deck-like 2d patches L/d 88", dict(nu=0.3, load="rigid", wload=2 * d88, wsup=2 * d88), 88),
        ("both 2d support patches held in x (NOT the deck)", dict(load="rigid", wload=2 * d88, wsup=2 * d88, pin="both", sup_pin_all=True), False),
        ("nu = 0.3, both 2d support patches held in x (NOT the deck)", dict(nu=0.3, load="rigid", wload=2 * d88, wsup=2 * d88, pin="both", sup_pin_all=True), False),
    ]
    for Ld in (22, 44, 88, 176):
        gb = deck_geometry(Ld)
        dd = gb["d"]
        variants.append((f"built geometry L/d {Ld} (H {gb['H']:.4f}, x_c {gb['xc']:.4f}, tip {gb['a']:.4f}, "
                         f"x_P {gb['xP']:.4f}), 2d patches",
                         dict(geom=gb, load="rigid", wload=2 * dd, wsup=2 * dd, dpatch=dd), Ld))
        variants.append((f"built geometry L/d {Ld}, 3d patches",
                         dict(geom=gb, load="rigid", wload=3 * dd, wsup=3 * dd, dpatch=dd), Ld))
        ge = dict(gb)
        ge.update(H=gb["H"] + dd, a=gb["a"] + 0.5 * dd, x0=-0.1 - 0.5 * dd, x1=2.1 + 0.5 * dd)
        variants.append((f"built L/d {Ld}, body d/2 beyond the disk centres on every face, 2d patches",
                         dict(geom=ge, load="rigid", wload=2 * dd, wsup=2 * dd, dpatch=dd), Ld))
        variants.append((f"built L/d {Ld}, body d/2 beyond the centres, 3d patches",
                         dict(geom=ge, load="rigid", wload=3 * dd, wsup=3 * dd, dpatch=dd), Ld))
    if args.quick:
        variants = [v for v in variants if "L/d 22" not in v[0] and "L/d 44" not in v[0] and "176" not in v[0]]
    res["bc_sensitivity"] = []
    ref = None
    print(f"boundary modelling, h_max {lev_bc[0]}:")
    for name, kw, decklike in variants:
        k = beam(lev_bc, mesh_cache=cache, **kw)
        if ref is None:
            ref = k["ratio"]
        row = {"case": name, "deck_like_Ld": decklike or None, "kwargs": kw}
        row.update(k)
        res["bc_sensitivity"].append(row)
        mts = "  (K_I <= 0)" if k["mts_deg"] is None else f"{k['mts_deg']:6.2f}"
        print(f"  {name:<88s} K_I {k['KI']:.4f} K_II {k['KII']:.4f} K_II/K_I {k['ratio']:.4f} "
              f"({100 * (k['ratio'] / ref - 1):+6.2f}%) MTS {mts}  H1/P {k['reactions']['H1']:+.3f}"
              f"  [{time.time() - t0:.0f} s]", flush=True)
    cache.clear()
    # ---- the left overhang (the crack is 0.3 L from the support, 0.4 L from the beam's end)
    res["overhang_sweep"] = []
    print(f"left overhang (point supports and load), h_max {lev_sweep[0]}:")
    for ov in (0.0, 0.025, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0):
        k = beam(lev_sweep, geom=dict(NOMINAL, x0=-ov))
        res["overhang_sweep"].append({"left_overhang_L": ov, "KI": k["KI"], "KII": k["KII"], "ratio": k["ratio"],
                                      "mts_deg": k["mts_deg"], "extrap_ratio": k["extrap"]["ratio"]})
        print(f"  overhang {ov:5.3f} L: K_I {k['KI']:.4f} K_II {k['KII']:.4f} K_II/K_I {k['ratio']:.4f} MTS {k['mts_deg']:.2f}"
              f"  [{time.time() - t0:.0f} s]", flush=True)
    # ---- summary
    A, B = res["convergence"], res["convergence_deck176"]
    deck = {}
    for r in res["bc_sensitivity"]:
        if r["deck_like_Ld"]:
            deck.setdefault(r["deck_like_Ld"], []).append(r)
    p = paper()
    res["summary"] = {
        "nominal_point": {"KI": A[-1]["KI"], "KII": A[-1]["KII"], "ratio": A[-1]["ratio"], "mts_deg": A[-1]["mts_deg"],
                          "ratio_change_last_two_levels": abs(A[-1]["ratio"] - A[-2]["ratio"])},
        "deck176_2d": {"KI": B[-1]["KI"], "KII": B[-1]["KII"], "ratio": B[-1]["ratio"], "mts_deg": B[-1]["mts_deg"],
                       "ratio_change_last_two_levels": abs(B[-1]["ratio"] - B[-2]["ratio"])},
        "deck_like_by_Ld": {str(Ld): {"ratio_range": [min(r["ratio"] for r in rs), max(r["ratio"] for r in rs)],
                                      "mts_range_deg": [min(r["mts_deg"] for r in rs), max(r["mts_deg"] for r in rs)],
                                      "cases": [r["case"] for r in rs]} for Ld, rs in sorted(deck.items())},
        "paper_formula": p, "lattice_interaction_Ld176": 0.355, "lattice_interaction_kink_deg": -32.7,
        "lattice_cod_Ld88_176": [0.39, 0.43], "wall_s": time.time() - t0}
    s = res["summary"]
    print("\nSUMMARY (K in P/sqrt(L), nu = 1/7, plane stress; MTS kink negative = towards the load)")
    print(f"{'':62s} {'K_I':>7s} {'K_II':>7s} {'K_II/K_I':>8s} {'MTS':>7s}")
    print(f"{'MODEL.md 5.2 (paper formulas)':62s} {p['KI']:7.4f} {p['KII']:7.4f} {p['ratio']:8.4f} {p['mts_deg']:7.2f}")
    for c in A:
        print(f"{'FE nominal, point load/supports, ' + str(c['dofs']) + ' dofs':62s} {c['KI']:7.4f} {c['KII']:7.4f} "
              f"{c['ratio']:8.4f} {c['mts_deg']:7.2f}")
    for c in B:
        print(f"{'FE built L/d 176, 2d patches, ' + str(c['dofs']) + ' dofs':62s} {c['KI']:7.4f} {c['KII']:7.4f} "
              f"{c['ratio']:8.4f} {c['mts_deg']:7.2f}")
    for r in res["bc_sensitivity"]:
        mts = "   --  " if r["mts_deg"] is None else f"{r['mts_deg']:7.2f}"
        print(f"  {r['case'][:60]:60s} {r['KI']:7.4f} {r['KII']:7.4f} {r['ratio']:8.4f} {mts}")
    for r in res["overhang_sweep"]:
        print(f"  {'left overhang ' + str(r['left_overhang_L']) + ' L, point supports':60s} {r['KI']:7.4f} {r['KII']:7.4f} "
              f"{r['ratio']:8.4f} {r['mts_deg']:7.2f}")
    for Ld, v in s["deck_like_by_Ld"].items():
        print(f"deck-like modellings at L/d {Ld} ({len(v['cases'])}): K_II/K_I {v['ratio_range'][0]:.4f} .. {v['ratio_range'][1]:.4f}, "
              f"MTS {v['mts_range_deg'][1]:.2f} .. {v['mts_range_deg'][0]:.2f} deg")
    print("lattice (beam_mode_mixity context): interaction integral L/d 176 0.355 (MTS -32.7), crack opening 0.39-0.43")
    cw = [r for r in res["bc_sensitivity"] if r["case"].startswith("built geometry")]
    for r in cw:
        print(f"FE crack-opening fits over the lattice script's windows, {r['case'][:22]}: " +
              ", ".join(f"{w['r_from_d']}-{w['r_to_d']} d: {w['ratio']:.4f}" for w in r["cod_windows"]))
    print(f"wall {s['wall_s']:.0f} s")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "results.json"), "w") as fh:
        json.dump(res, fh, indent=1, default=float)
    print(f"wrote {os.path.join(args.out, 'results.json')}")


if __name__ == "__main__":
    main()
