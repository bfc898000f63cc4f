"""Reference values of the benchmarks (MODEL.md sections 5 and 6), shared by
the drivers and the report."""
import math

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


def beam_mts(m=0.1875, v=0.625):
    """MODEL.md 5.2 and 4: the beam's MTS peak load and kink. m = M/(P L) and
    v = V/P at the crack section (the nominal geometry: 0.1875, 0.625; other
    values: a built lattice's crack and load positions, the same a/L = 0.5).
    Returns (P_ref / (K_IC sqrt(L)), the MTS kink in degrees)."""
    kI = 8.76 * m * math.sqrt(math.pi * 0.5)
    kII = 1.39 * v * math.sqrt(math.pi * 0.5)
    rr = math.hypot(kI, 3.0 * kII)
    th0 = math.asin(kII / rr) - math.acos(kI / rr)
    ktt = math.cos(th0 / 2) * (kI * math.cos(th0 / 2) ** 2 - 1.5 * kII * math.sin(th0))
    return 1.0 / ktt, math.degrees(th0)
