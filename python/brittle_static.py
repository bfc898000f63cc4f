"""Exact quasi-static crack growth of the linear lattice (MODEL.md section 6).

The reference the dynamic decks are compared with, computed without
dynamics: equilibrium of every x, y, theta degree of freedom under a unit
imposed displacement (a sparse direct solve of the linearised bond law of
MODEL.md 2), then the load factor at which the first pair reaches K_IC
(the package's own pair criterion, MODEL.md 3, called through ctypes from
libbrittledem.so), then that pair's more tensioned bond is removed and the
solve repeated: the crack grows rupture by rupture, each at its own
critical load.

Broken bonds are removed (no face contact: the problem stays linear).
Pairs with a broken bond are not evaluated (fix brittle/break's default,
pairs intact). Used by benchmarks/static_reference.py; the scenes live
there, this module knows only disks, bonds and imposed displacements.
"""
import ctypes
import math

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import brittle_dem

ADJACENT_TOLERANCE = 0.3    # rad, as fix brittle/break


class Lattice:
    """Disks at x (n x 2), bonds (m x 2 disk indices) of reference length l0."""

    def __init__(self, x, bonds):
        self.x = np.asarray(x, float)
        self.bonds = np.asarray(bonds, int)
        r = self.x[self.bonds[:, 1]] - self.x[self.bonds[:, 0]]
        self.l0 = np.hypot(r[:, 0], r[:, 1])
        self.e = r / self.l0[:, None]
        self.angle = np.arctan2(r[:, 1], r[:, 0])
        self.pairs = self._pairs()

    @staticmethod
    def neighbours(x, lo=0.9, hi=1.1):
        """Bonds between disks lo..hi apart (create_bonds many ... lo hi)."""
        from scipy.spatial import cKDTree
        found = cKDTree(x).query_pairs(hi, output_type="ndarray")
        r = np.hypot(*(x[found[:, 1]] - x[found[:, 0]]).T)
        return found[r >= lo]

    def _pairs(self):
        """Adjacent bonds of every disk: (disk, bond i, sign i, bond j, sign j),
        bond j 60 degrees counter-clockwise from bond i; sign +1 when the bond
        points away from the disk."""
        n = len(self.x)
        own = [[] for _ in range(n)]
        for b, (i, j) in enumerate(self.bonds):
            own[i].append((self.angle[b], b, 1.0))
            own[j].append((math.remainder(self.angle[b] + math.pi, 2 * math.pi), b, -1.0))
        rows = []
        for k in range(n):
            mine = sorted(own[k])
            for q in range(len(mine)):
                (ai, bi, si), (aj, bj, sj) = mine[q], mine[(q + 1) % len(mine)]
                gap = (aj - ai) % (2 * math.pi)
                if len(mine) > 1 and abs(gap - math.pi / 3) <= ADJACENT_TOLERANCE:
                    rows.append((k, bi, si, bj, sj))
        return np.array(rows, dtype=float).reshape(-1, 5)


class Criterion:
    """MODEL.md 3 through the package library (one implementation)."""

    def __init__(self, d, h, E, nu):
        self.args = (ctypes.c_double(d), ctypes.c_double(h), ctypes.c_double(E),
                     ctypes.c_double(nu))
        self.fn = ctypes.CDLL(brittle_dem.library_path()).brittle_pair_ktt
        self.fn.restype = None

    def ktt(self, si, sj):
        n = len(si)
        si = np.ascontiguousarray(si, float)
        sj = np.ascontiguousarray(sj, float)
        out = np.zeros(n)
        ptr = ctypes.POINTER(ctypes.c_double)
        self.fn(ctypes.c_int(n), si.ctypes.data_as(ptr), sj.ctypes.data_as(ptr), *self.args,
                out.ctypes.data_as(ptr), None)
        return out


class Solver:
    """Linear statics of a lattice with kn, kt per bond and imposed dofs.

    Degrees of freedom: 3 per disk (ux, uy, theta). fixed: dof indices
    with unit-load values (the load factor scales them)."""

    def __init__(self, lattice, kn, kt, fixed, values):
        self.lat = lattice
        self.kn, self.kt = kn, kt
        self.fixed = np.asarray(fixed, int)
        self.values = np.asarray(values, float)
        ndof = 3 * len(lattice.x)
        free = np.ones(ndof, bool)
        free[self.fixed] = False
        self.free = np.flatnonzero(free)
        self.alive = np.ones(len(lattice.bonds), bool)
        # per bond: the 6-dof rows of dn and dt (MODEL.md 2, linearised:
        # dn = e.(uj - ui), dt = t.(uj - ui) - l0 (theta_i + theta_j)/2)
        e, l0 = lattice.e, lattice.l0
        t = np.column_stack([-e[:, 1], e[:, 0]])
        z = np.zeros(len(l0))
        self.Bn = np.column_stack([-e[:, 0], -e[:, 1], z, e[:, 0], e[:, 1], z])
        self.Bt = np.column_stack([-t[:, 0], -t[:, 1], -0.5 * l0, t[:, 0], t[:, 1], -0.5 * l0])
        i, j = lattice.bonds[:, 0], lattice.bonds[:, 1]
        self.dofs = np.column_stack([3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2])

    def stiffness(self):
        a = self.alive
        kb = (self.kn * self.Bn[a, :, None] * self.Bn[a, None, :]
              + self.kt * self.Bt[a, :, None] * self.Bt[a, None, :])
        rows = np.repeat(self.dofs[a], 6, axis=1)
        cols = np.tile(self.dofs[a], (1, 6))
        ndof = 3 * len(self.lat.x)
        return sp.csr_matrix((kb.ravel(), (rows.ravel(), cols.ravel())), shape=(ndof, ndof))

    def solve(self):
        """Displacements under the unit load, and the nodal forces K u
        (the reactions, at the imposed dofs)."""
        K = self.stiffness()
        u = np.zeros(K.shape[0])
        u[self.fixed] = self.values
        rhs = -K[self.free][:, self.fixed] @ self.values
        u[self.free] = spla.spsolve(K[self.free][:, self.free].tocsc(), rhs)
        return u, K @ u

    def bond_response(self, u):
        ub = u[self.dofs]
        dn = np.einsum("bk,bk->b", self.Bn, ub)
        dt = np.einsum("bk,bk->b", self.Bt, ub)
        alive = self.alive
        return dn, dt, np.where(alive, self.kn * dn, 0.0), np.where(alive, self.kt * dt, 0.0)


def pair_samples(lat, pairs, dn, dt, N, T):
    """The two bonds of each pair as BondSample rows (ex, ey, N, T, dn, dt), seen from its disk."""
    out = []
    for b, sg in ((pairs[:, 1].astype(int), pairs[:, 2]), (pairs[:, 3].astype(int), pairs[:, 4])):
        out.append(np.column_stack([sg * lat.e[b, 0], sg * lat.e[b, 1], N[b], T[b], dn[b], dt[b]]))
    return out


def grow(solver, criterion, evaluated, nruptures, kic=1.0, reaction=None, on_rupture=None):
    """Grow the crack rupture by rupture. evaluated: mask of the disks whose
    pairs are checked. reaction(f) -> the load measure from the nodal forces
    of the unit solve. Returns one dict per rupture: load factor, load,
    the bond, its disks, its midpoint, K_tt per unit load."""
    lat = solver.lat
    P = lat.pairs
    k, bi, si, bj, sj = P[:, 0].astype(int), P[:, 1].astype(int), P[:, 2], P[:, 3].astype(int), P[:, 4]
    checked = evaluated[k]
    out = []
    for _ in range(nruptures):
        u, f = solver.solve()
        dn, dt, N, T = solver.bond_response(u)
        use = checked & solver.alive[bi] & solver.alive[bj]
        K = np.where(use, criterion.ktt(*pair_samples(lat, P, dn, dt, N, T)), 0.0)
        p = int(np.argmax(K))
        if K[p] <= 0.0:
            break
        lam = kic / K[p]
        # the more tensioned bond of the pair breaks (ties: smaller partner index)
        partner_i = lat.bonds[bi[p], 1] if si[p] > 0 else lat.bonds[bi[p], 0]
        partner_j = lat.bonds[bj[p], 1] if sj[p] > 0 else lat.bonds[bj[p], 0]
        first = N[bi[p]] > N[bj[p]] or (N[bi[p]] == N[bj[p]] and partner_i < partner_j)
        b = bi[p] if first else bj[p]
        other = partner_j if first else partner_i
        i, j = lat.bonds[b]
        rec = {"factor": lam, "load": lam * reaction(f) if reaction else lam,
               "bond": int(b), "i": int(i), "j": int(j), "disk": int(k[p]), "other": int(other),
               "xmid": 0.5 * (lat.x[i, 0] + lat.x[j, 0]),
               "ymid": 0.5 * (lat.x[i, 1] + lat.x[j, 1]), "ktt_unit": float(K[p])}
        out.append(rec)
        if on_rupture:
            on_rupture(rec)
        solver.alive[b] = False
    return out


def write_ruptures(path, records, ids=None, title="quasi-static"):
    """The rupture file of fix brittle/break (step = rupture number, K_tt = 1),
    so python/crack_path.py reads it."""
    ids = ids if ids is not None else np.arange(1, 2 + max(max(r["i"], r["j"], r["disk"], r["other"]) for r in records))
    with open(path, "w") as fh:
        fh.write(f"# BRITTLE-DEM ruptures ({title}): step id1 id2 xmid ymid K_tt K_tt/K_IC disk other\n")
        fh.write("# step: rupture number; each rupture at its own critical load\n")
        for n, r in enumerate(records, 1):
            a, b = sorted((ids[r["i"]], ids[r["j"]]))
            fh.write(f"{n} {a} {b} {r['xmid']:.8f} {r['ymid']:.8f} 1 1 {ids[r['disk']]} {ids[r['other']]}\n")
