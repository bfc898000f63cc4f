#!/usr/bin/python3
"""benchmarks/fe_growth.py, the continuum crack-growth reference, against exact answers:
- its mesh of a cut polyline: an inclined straight crack (35 deg) in a square whose
  boundary holds the exact Williams field (K_I 1, K_II 0.45, T -0.7) returns K_I and K_II
  by the interaction integral in the tip's own frame (to the discretisation: 1e-5 measured);
- the kink measure of a path (python/crack_path.py's, on a continuum path): a straight
  path returns its angle, a two-segment path the direction of its exact mean vector;
- the extrapolation to da -> 0: a series a + b da^p at da, da/2, da/4 returns a.

    test_fe_growth.py SOURCE_DIR
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.abspath(sys.argv[1]), "benchmarks"))
import fe_growth    # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


v = fe_growth.verify((0.04, math.pi / 12, 2.5e-4), 0.0)
err = max(abs(v["KI"] - 1.0), abs(v["KII"] - 0.45) / 0.45)
check(err < 1e-4, f"inclined crack in the exact Williams field: K_I {v['KI']:.7f} K_II {v['KII']:.7f} "
      f"(exact 1, 0.45; rel error {err:.1e}, bar 1e-4), {v['dofs']} dofs")

# a straight path at -30 deg from the axis (90 deg)
th = math.radians(90.0 - 30.0)
path = [[0.0, 0.0], [2.0 * math.cos(th), 2.0 * math.sin(th)]]
k = fe_growth.kink_of_path(path, 90.0, 1.0)
check(abs(k + 30.0) < 1e-9, f"straight path at -30 deg: kink {k:.12f}")

# two segments inside the radius: length a along u, then b along w; the mean point of a uniform
# arc-length distribution is (a (a/2) u + b (a u + (b/2) w)) / (a + b)
a, b = 0.4, 0.3
u = np.array([math.cos(math.radians(60.0)), math.sin(math.radians(60.0))])
w = np.array([math.cos(math.radians(20.0)), math.sin(math.radians(20.0))])
p1 = a * u
path = [[0.0, 0.0], list(p1), list(p1 + b * w)]
mean = (a * 0.5 * a * u + b * (a * u + 0.5 * b * w)) / (a + b)
want = math.degrees(math.atan2(mean[1], mean[0])) - 90.0
k = fe_growth.kink_of_path(path, 90.0, 1.0)
check(abs(k - want) < 1e-3, f"two-segment path: kink {k:.6f} against its exact mean vector's {want:.6f}")

# Richardson: a + b da^p
for p in (1.0, 1.5, 2.0):
    series = [2.0 + 3.0 * h ** p for h in (0.02, 0.01, 0.005)]
    lim, corr = fe_growth.extrapolated(series)
    check(abs(lim - 2.0) < 1e-12, f"extrapolation of 2 + 3 da^{p}: {lim:.15f} (correction {corr:.2e})")

if failures:
    print(f"FAIL: {len(failures)} check(s)")
    sys.exit(1)
print("all checks passed")
