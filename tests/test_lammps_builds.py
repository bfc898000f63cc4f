#!/usr/bin/python3
"""BRITTLE-DEM in LAMMPS built from source (issue 20): the package compiled
in-tree (CMake, and traditional make where built) and loaded as a plugin
into a PLUGIN-enabled LAMMPS, against the launcher on Debian's liblammps.
Each way runs the elastic example, the L/d 11 tension panel and a restart
round trip through a crack (tests/decks/in.checkpoint split at step 420);
the answers must be the launcher's: the same printed E and nu, the same
Sigma_max and first-rupture load to all digits, a continuation within
1e-12 d of its unsplit run with the same rupture records.

    test_lammps_builds.py LAUNCHER PLUGIN_LIB CACHE SOURCE_DIR
(CACHE: scripts/build-lammps-from-source.sh's directory)
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

launcher, plugin, cache, src = (os.path.abspath(a) for a in sys.argv[1:5])
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def ways():
    yield "launcher (Debian's liblammps)", launcher, False
    yield "CMake in-tree", os.path.join(cache, "intree", "lmp_intree"), False
    if os.path.exists(os.path.join(cache, "make", "lmp_mpi")):
        yield "make in-tree", os.path.join(cache, "make", "lmp_mpi"), False
    yield "plugin load", os.path.join(cache, "host", "lmp_plugin"), True


def run(exe, with_plugin, deck, d, *pairs, here=None):
    """Run deck from its own folder (or from here); with the plugin, through a
    wrapper that loads it."""
    inp = deck
    if with_plugin:
        inp = os.path.join(d, "wrap.in")
        with open(inp, "w") as f:
            f.write(f"plugin load {plugin}\ninclude {deck}\n")
    cmd = [exe, "-in", inp, "-log", "none"]
    for k, v in pairs:
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=here or os.path.dirname(deck), capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-1500:]}{p.stderr[-1500:]}")
    return p.stdout


def lines(out, prefix):
    return [l for l in out.splitlines() if l.startswith(prefix)]


ref = {}
elastic = os.path.join(src, "examples", "elastic", "in.elastic")
panel = os.path.join(src, "examples", "tension-panel", "in.panel")
ckpt = os.path.join(src, "tests", "decks", "in.checkpoint")
with tempfile.TemporaryDirectory() as d:
    for name, exe, with_plugin in ways():
        if not os.access(exe, os.X_OK):
            check(False, f"{name}: no {exe} (run scripts/build-lammps-from-source.sh)")
            continue
        try:
            e = lines(run(exe, with_plugin, elastic, d), "elastic: ")
            res = os.path.join(d, f"panel-{len(ref)}.json")
            run(exe, with_plugin, panel, d, ("Ld", 11), ("result", res))
            with open(res) as f:
                p = json.loads(f.read().strip().splitlines()[-1])
            # in the scratch folder, with plain names: the deck tests the name in an if
            tag = f"c{len(ref)}"
            run(exe, with_plugin, ckpt, d, ("every", 420), ("out", f"{tag}u"), ("final", f"{tag}u_final"),
                here=d)
            run(exe, with_plugin, ckpt, d, ("phase", "resume"), ("from", f"{tag}u.420"), ("out", f"{tag}r"),
                ("final", f"{tag}r_final"), here=d)
        except RuntimeError as err:
            check(False, f"{name}: {err}")
            continue
        a = np.loadtxt(os.path.join(d, f"{tag}u_final"), skiprows=9)
        b = np.loadtxt(os.path.join(d, f"{tag}r_final"), skiprows=9)
        recs = [[l for l in open(os.path.join(d, f"{tag}{s}.ruptures")) if not l.startswith("#")]
                for s in ("u", "r")]
        dx = float(np.abs(a[:, 1:3] - b[:, 1:3]).max())
        same_recs = recs[1] == [l for l in recs[0] if int(l.split()[0]) > 420]
        check(dx < 1e-12 and same_recs, f"{name}: restart at step 420 continues the run "
              f"({dx:.1e} d, {'the same' if same_recs else 'other'} rupture records)")
        got = dict(elastic=e, value=p["value"], value_first=p["value_first"], steps=p["steps"], final=a)
        if not ref:
            ref = got
            check(len(e) >= 2, f"{name}: elastic prints {len(e)} result lines; panel Sigma_max "
                  f"{p['value']}, first rupture {p['value_first']}, {p['steps']} steps")
            continue
        check(e == ref["elastic"], f"{name}: the elastic example prints the launcher's E and nu")
        check((p["value"], p["value_first"], p["steps"]) == (ref["value"], ref["value_first"], ref["steps"]),
              f"{name}: panel Sigma_max {p['value']}, first {p['value_first']}, {p['steps']} steps "
              f"(launcher: {ref['value']}, {ref['value_first']}, {ref['steps']})")
        check(float(np.abs(a[:, 1:3] - ref["final"][:, 1:3]).max()) == 0.0,
              f"{name}: the checkpoint deck's final positions are the launcher's, bit for bit")
print(f"{'FAILED: ' + str(len(failures)) if failures else 'all passed'}")
sys.exit(1 if failures else 0)
