"""The quasi-static reference solver (python/brittle_static.py) against exact answers.

    test_static_reference.py patch       homogeneous strain and rigid rotation
    test_static_reference.py panels      MODEL.md 6's independent solution, L/d 11
    test_static_reference.py beam        MODEL.md 6's beam first-rupture load, L/d 22
    test_static_reference.py kfield      the LEFM field (finite differences) and the
                                         boundary-layer factors of MODEL.md 6
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, os.path.join(HERE, "..", "benchmarks"))
import brittle_static as bs  # noqa: E402
import static_reference as sr  # noqa: E402

failures = []


def check(name, ok, detail):
    print(f"{'ok  ' if ok else 'FAIL'} {name}: {detail}")
    if not ok:
        failures.append(name)


def patch():
    """Interior forces vanish under a homogeneous strain (theta = 0) and a
    rigid rotation (theta = omega); the pair criterion then returns the
    continuum principal stress of plane stress, sigma = E/(1-nu^2) (...)."""
    x = sr.hex_rows(12, 12)
    lat = bs.Lattice(x, bs.Lattice.neighbours(x))
    s = bs.Solver(lat, sr.KN, sr.KT, [], [])
    K = s.stiffness()
    interior = np.flatnonzero((x[:, 0] > 1.2) & (x[:, 0] < 9.8) & (x[:, 1] > 1.2) & (x[:, 1] < 8.3))
    idof = np.concatenate([3 * interior, 3 * interior + 1, 3 * interior + 2])
    rng = np.random.default_rng(7)
    crit = bs.Criterion(1.0, 1.0, sr.E, sr.NU)
    worst_f = worst_s = 0.0
    for _ in range(5):
        eps = rng.normal(size=(2, 2)) * 1e-3
        eps = 0.5 * (eps + eps.T)
        u = np.zeros(3 * len(x))
        u[0::3] = x @ eps[0]
        u[1::3] = x @ eps[1]
        f = K @ u
        worst_f = max(worst_f, np.abs(f[idof]).max() / (sr.KN * np.abs(eps).max()))
        # continuum plane stress
        c = sr.E / (1 - sr.NU ** 2)
        sig = c * ((1 - sr.NU) * eps + sr.NU * np.trace(eps) * np.eye(2))
        dn, dt, N, T = s.bond_response(u)
        P = lat.pairs
        k = P[:, 0].astype(int)
        use = np.isin(k, interior)
        si6, sj6 = bs.pair_samples(lat, P[use], dn, dt, N, T)
        ktt = crit.ktt(si6, sj6)
        # s_I is the principal stress whose axis is within 45 deg of the pair bisector
        n = (si6[:, :2] + sj6[:, :2]) / math.sqrt(3.0)
        w, v = np.linalg.eigh(sig)
        near_first = np.abs(n @ v[:, 0]) > np.abs(n @ v[:, 1])
        expect = np.where(near_first, w[0], w[1]) * math.sqrt(math.pi / 2)
        worst_s = max(worst_s, np.abs(ktt - expect).max() / np.abs(w).max())
    check("homogeneous strain: interior forces", worst_f < 1e-12, f"max |f|/(kn |eps|) = {worst_f:.2e}")
    check("homogeneous strain: pair K_tt = continuum s_I sqrt(pi d/2)", worst_s < 1e-12,
          f"max error / |sigma| = {worst_s:.2e} over {len(ktt)} pairs x 5 strains")
    om = 1e-3
    u = np.zeros(3 * len(x))
    u[0::3] = -om * x[:, 1]
    u[1::3] = om * x[:, 0]
    u[2::3] = om
    f = K @ u
    check("rigid rotation: no force anywhere", np.abs(f).max() < 1e-12 * sr.KN,
          f"max |f| = {np.abs(f).max():.2e} (kn {sr.KN:g})")


def panels():
    """MODEL.md 6's table at L/d = 11 (an independent sparse direct solver),
    given to 4 decimals: agreement to rounding."""
    table = {("mt", "3/22"): 1.3328, ("mt", "6/22"): 0.8287, ("dent", "3/22"): 1.4249,
             ("dent", "6/22"): 0.9312}
    from fractions import Fraction
    for (kind, aL), ref in table.items():
        v, rec, ncut = sr.panel(kind, float(Fraction(aL)), 11)
        check(f"panel {kind.upper()} {aL} L/d 11", abs(v - ref) <= 6e-5,
              f"Sigma_max sqrt(L)/K_IC = {v:.5f}, MODEL.md 6: {ref:.4f}, {ncut} bonds cut")


def beam():
    """MODEL.md 6: P_first/P_ref = 1.098 at L/d 22 (3 decimals); its tip is in.beam's
    lean away at that size (the plain rule's tip; README.md of examples/beam)."""
    s, lat, crit, reaction, tip, info = sr.beam(22, lean="away")
    rec = bs.grow(s, bs.Criterion(1.0, 1.0, sr.E, sr.NU), crit, 1, reaction=reaction)
    ratio = rec[0]["load"] / info["Pref"]
    check("beam L/d 22 first rupture", abs(ratio - 1.098) <= 6e-4,
          f"P_first/P_ref = {ratio:.5f}, MODEL.md 6: 1.098; at ({rec[0]['xmid']:.2f}, {rec[0]['ymid']:.2f}),"
          f" tip ({info['xc']}, {info['ytip']:.3f})")


def kfield():
    """The imposed LEFM field is exact: finite-difference stresses of
    lefm_displacement give sigma_22 = K_I/sqrt(2 pi r), sigma_12 = K_II/sqrt(2 pi r)
    ahead of the tip, traction-free faces, and equilibrium. Then the lattice
    reads it as MODEL.md 6's boundary-layer solution does (nu 1/7, phi 0 there:
    the crack along a lattice row, in.beam's phi = pi/6): mode I alpha 0.928 at
    R = 20 d, mode II max K_tt/K_II 1.079 at R = 40 d, within the +-2.5% of the
    tip configuration."""
    kI, kII, h = 0.7, 0.3, 1e-4
    c = sr.E / (1.0 - sr.NU ** 2)

    def stress(x1, x2):
        def grad(f):
            return [(f(x1 + h, x2) - f(x1 - h, x2)) / (2 * h), (f(x1, x2 + h) - f(x1, x2 - h)) / (2 * h)]
        (u11, u12), (u21, u22) = grad(lambda a, b: sr.lefm_displacement(a, b, kI, kII)[0]), \
            grad(lambda a, b: sr.lefm_displacement(a, b, kI, kII)[1])
        e11, e22, g12 = u11, u22, u12 + u21
        return c * (e11 + sr.NU * e22), c * (e22 + sr.NU * e11), c * (1 - sr.NU) / 2 * g12

    r = 3.0
    s11, s22, s12 = stress(np.array(r), np.array(0.0))
    f = math.sqrt(2 * math.pi * r)
    check("LEFM field ahead of the tip", abs(s22 * f / kI - 1) < 1e-6 and abs(s12 * f / kII - 1) < 1e-6,
          f"sigma_22 sqrt(2 pi r) = {s22 * f:.8f} (K_I {kI}), sigma_12 sqrt(2 pi r) = {s12 * f:.8f} (K_II {kII})")
    worst = 0.0
    for sgn in (1.0, -1.0):       # the faces, 1e-3 rad off so the stencil stays on one side
        th = sgn * (math.pi - 1e-3)
        _, t22, t12 = stress(np.array(r * math.cos(th)), np.array(r * math.sin(th)))
        worst = max(worst, abs(t22), abs(t12))
    check("LEFM faces traction-free", worst * f < 2e-3 * kI, f"largest face traction x sqrt(2 pi r): {worst * f:.2e}")
    th = np.linspace(-2.5, 2.5, 11)
    p1, p2, H = 2.0 * np.cos(th), 2.0 * np.sin(th), 1e-3
    div1 = (stress(p1 + H, p2)[0] - stress(p1 - H, p2)[0] + stress(p1, p2 + H)[2] - stress(p1, p2 - H)[2]) / (2 * H)
    div2 = (stress(p1 + H, p2)[2] - stress(p1 - H, p2)[2] + stress(p1, p2 + H)[1] - stress(p1, p2 - H)[1]) / (2 * H)
    scale = abs(stress(p1, p2)[1]).max() / 2.0
    err = max(abs(div1).max(), abs(div2).max()) / scale
    check("LEFM field in equilibrium", err < 1e-3, f"|div sigma| / (|sigma| / r) = {err:.1e}")
    # the references the kink is read against: MTS and the largest principal stress
    refs = sr.references
    worst = 0.0
    for t in np.linspace(-3.0, 3.0, 13):     # Williams's stresses = those of the imposed displacements
        fd = stress(np.array(r * math.cos(t)), np.array(r * math.sin(t)))
        worst = max(worst, max(abs(a * f - b) for a, b in zip(fd, refs.williams_stress(t, kI, kII))))
    check("Williams stresses of the references", worst < 1e-6,
          f"largest difference from the field's finite-difference stresses, x sqrt(2 pi r): {worst:.1e}")
    th, ktt = refs.mts(0.0, 1.0)
    check("MTS, pure mode II", abs(math.degrees(th) + math.degrees(math.acos(1 / 3))) < 1e-9
          and abs(ktt - 2 / math.sqrt(3)) < 1e-12, f"th0 {math.degrees(th):.4f} deg, K_tt/K_II {ktt:.6f}")
    where, s1, plane = refs.max_principal(1.0, 0.0)
    check("largest principal stress, mode I", abs(abs(where) - 60) < 1e-9 and abs(s1 - 0.75 * math.sqrt(3)) < 1e-12
          and abs(plane) < 1e-9, f"at {where:.3f} deg, {s1:.6f} K_I/sqrt(2 pi r) (3 sqrt3/4), plane {plane:.3f}")
    crit = bs.Criterion(1.0, 1.0, sr.E, sr.NU)
    for name, R, k1, k2, ref in (("mode I alpha", 20, 1.0, 0.0, 0.928), ("mode II K_tt/K_II", 40, 0.0, 1.0, 1.079)):
        s, lat, evaluated, tip, info = sr.kfield(R, k1, k2, rot=True)
        rec = bs.grow(s, crit, evaluated, 1)[0]
        v = rec["ktt_unit"]
        check(f"K field R {R}: {name}", abs(v / ref - 1) < 0.025,
              f"{v:.4f}, MODEL.md 6: {ref} ({100 * (v / ref - 1):+.2f}%); {info['disks']} disks, "
              f"rupture at ({rec['xmid'] - tip[0]:.2f}, {rec['ymid'] - tip[1]:.2f}) from the tip")


if __name__ == "__main__":
    {"patch": patch, "panels": panels, "beam": beam, "kfield": kfield}[sys.argv[1]]()
    print(f"{'FAIL' if failures else 'passed'}: {len(failures)} failed")
    sys.exit(1 if failures else 0)
