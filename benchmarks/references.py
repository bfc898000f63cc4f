"""Reference values of the benchmarks (MODEL.md sections 5 and 6), shared by
the drivers and the report."""
import json
import math
import os

AL = ["3/22", "4/22", "5/22", "6/22"]

# MODEL.md section 6: exact quasi-static first-rupture load of the model,
# Sigma_max sqrt(L)/K_IC, phi = 0, for a/L = 3/22, 4/22, 5/22, 6/22
EXACT = {
    ("mt", 11): [1.3328, 1.1336, 0.9712, 0.8287],
    ("mt", 22): [1.4305, 1.2057, 1.0282, 0.8751],
    ("mt", 44): [1.4848, 1.2449, 1.0589, 0.9003],
    ("mt", 88): [1.5139, 1.2657, 1.0750, 0.9136],
    ("dent", 11): [1.4249, 1.2155, 1.0611, 0.9312],
    ("dent", 22): [1.4410, 1.2326, 1.0770, 0.9454],
    ("dent", 44): [1.4483, 1.2401, 1.0841, 0.9517],
    ("dent", 88): [1.4514, 1.2437, 1.0874, 0.9547],
}
# the beam (MODEL.md 5.2 geometry): P_first / P_ref
EXACT_BEAM = {22: 1.098, 44: 1.057, 88: 1.084}


def lefm_panel(scene, x):
    """MODEL.md 5.1: Sigma_max sqrt(L)/K_IC of a panel with a/L = x."""
    if scene == "mt":
        return math.sqrt(math.cos(math.pi * x)) / (math.sqrt(math.pi * x) * (1 - 0.1 * x ** 2 + 0.96 * x ** 4))
    return math.sqrt(1 - 2 * x) / (math.sqrt(math.pi * x) * (1.122 - 1.122 * x - 0.82 * x ** 2
                                                            + 3.768 * x ** 3 - 3.04 * x ** 4))


def mts(kI, kII):
    """MODEL.md 4: the MTS kink angle th0 (radians) and K_tt(th0)."""
    rr = math.hypot(kI, 3.0 * kII)
    th0 = math.asin(kII / rr) - math.acos(kI / rr)
    return th0, math.cos(th0 / 2) * (kI * math.cos(th0 / 2) ** 2 - 1.5 * kII * math.sin(th0))


def beam_k(m=0.1875, v=0.625):
    """MODEL.md 5.2: the beam's K_I, K_II per P / sqrt(L), for m = M/(P L) and
    v = V/P at the crack section (a/L = 0.5)."""
    return 8.76 * m * math.sqrt(math.pi * 0.5), 1.39 * v * math.sqrt(math.pi * 0.5)


def beam_mts(m=0.1875, v=0.625):
    """MODEL.md 5.2 and 4: the beam's MTS peak load and kink. m, v as in beam_k
    (the nominal geometry: 0.1875, 0.625; other values: a built lattice's crack
    and load positions). Returns (P_ref / (K_IC sqrt(L)), the MTS kink in degrees)."""
    th0, ktt = mts(*beam_k(m, v))
    return 1.0 / ktt, math.degrees(th0)


def williams_stress(th, kI, kII):
    """The near-tip stresses times sqrt(2 pi r) (crack along -x1), at angle th."""
    c, s, c3, s3 = math.cos(th / 2), math.sin(th / 2), math.cos(1.5 * th), math.sin(1.5 * th)
    s11 = kI * c * (1 - s * s3) - kII * s * (2 + c * c3)
    s22 = kI * c * (1 + s * s3) + kII * s * c * c3
    s12 = kI * c * s * c3 + kII * c * (1 - s * s3)
    return s11, s22, s12


def max_principal(kI, kII, n=7200):
    """Where the largest principal stress on a circle around the tip peaks: its
    angle (degrees), its value times sqrt(2 pi r), and the direction of the
    plane normal to its axis (degrees, within 90 of the crack axis). The pair
    criterion of MODEL.md 3 reads the principal stress, not the hoop stress
    of MTS; for mode I this peaks at +-60 deg, 3 sqrt3/4 K/sqrt(2 pi r)."""
    best = None
    for k in range(-n // 2 + 1, n // 2):
        th = math.pi * 2 * k / n
        a, b, c = williams_stress(th, kI, kII)
        s1 = 0.5 * (a + b) + math.hypot(0.5 * (a - b), c)
        if best is None or s1 > best[1] + 1e-12:
            best = (th, s1, 0.5 * math.atan2(2 * c, a - b))
    th, s1, axis = best
    plane = math.degrees(axis) + 90.0
    plane = plane - 180.0 if plane > 90.0 else plane
    return math.degrees(th), s1, plane


# Continuum finite-element answers of the benchmark geometries, from the
# scripts that compute them (read from their result files, never typed in).
_FE = {}


def _fe_results(study):
    if study not in _FE:
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", study, "results.json")
        _FE[study] = json.load(open(path)) if os.path.exists(path) else None
    return _FE[study]


def lefm_panel_fe(scene, x):
    """Sigma_max sqrt(L)/K_IC of a panel with a/L = x = n/22 by FE (benchmarks/panel_fe.py):
    MODEL.md 5.1's geometry, height 3L, ends displaced uniformly; None if not computed."""
    res = _fe_results("panel_fe")
    if res is None:
        return None
    for name, entry in zip(res["a_over_L"], res["lefm_fe"][scene]):
        n, m = name.split("/")
        if abs(int(n) / int(m) - x) < 1e-9:
            return entry["strength"]
    return None


def beam_pref_fe(Ld):
    """P_ref / (K_IC sqrt(L)) of the beam deck as built at L/d (phi = 0), by FE
    (benchmarks/beam_fe.py: the built geometry with 2d support and load patches):
    1 / K_tt at the MTS angle; None if not computed."""
    res = _fe_results("beam_fe")
    if res is None:
        return None
    for r in res["bc_sensitivity"]:
        if r["case"].startswith(f"built geometry L/d {Ld} (") and r["case"].endswith("2d patches"):
            return 1.0 / mts(r["KI"], r["KII"])[1]
    return None
