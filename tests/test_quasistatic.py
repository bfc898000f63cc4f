"""brittle/quasistatic against the independent Python solver
(python/brittle_static.py, scipy's sparse LU and its own assembly) and
against MODEL.md 6: the same ruptures in the same order, each at the same
load factor to 1e-9, on the tension panels (MT and DENT, L/d 11 and 22)
and the beam (L/d 22); the same sequence on 1 and 2 ranks; the decks'
quasi-static mode with the dynamic decks' result keys.

    test_quasistatic.py LMP MPIEXEC SOURCE_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile

lmp, mpiexec, src = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
sys.path.insert(0, os.path.join(src, "python"))
sys.path.insert(0, os.path.join(src, "benchmarks"))
import static_reference as sr  # noqa: E402

failed = checks = 0
RUPTURES = 14


def check(ok, what):
    global failed, checks
    print(f"{'ok  ' if ok else 'FAIL'} {what}")
    failed += not ok
    checks += 1


def run(deck, vars_, ranks=1):
    cmd = ([mpiexec, "-np", str(ranks), "--allow-run-as-root", "--oversubscribe"] if ranks > 1 else [])
    cmd += [lmp, "-log", "none", "-in", deck]
    for name, value in vars_:
        cmd += ["-var", name, str(value)]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=os.path.dirname(deck) if False else None)
    if p.returncode != 0:
        print(p.stdout[-2000:], p.stderr[-2000:])
    return p


def records(path):
    """(step, xmid, ymid) of each rupture"""
    out = []
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                v = line.split()
                out.append((int(v[0]), float(v[3]), float(v[4])))
    return out


def series(path):
    """lambda per event"""
    with open(path) as f:
        return [float(line.split()[2]) for line in f if not line.startswith("#")]


def compare(name, py, deck_recs, deck_lambda):
    """the deck's ruptures (midpoints: loaded, so within 0.05 d) and load
    factors against the Python records, as many as both have"""
    n = min(len(py), len(deck_recs), RUPTURES)
    same = all(math.hypot(py[k]["xmid"] - deck_recs[k][1], py[k]["ymid"] - deck_recs[k][2]) < 0.05
               for k in range(n))
    worst = max(abs(deck_lambda[k] / py[k]["factor"] - 1) for k in range(n))
    check(n >= 8 and same and worst < 1e-9,
          f"{name}: {n} ruptures in the same order, load factors within {worst:.2e} of the Python solver's")
    return worst


with tempfile.TemporaryDirectory() as tmp:
    panel_deck = os.path.join(src, "examples", "tension-panel", "in.panel")
    for kind, Ld in (("mt", 11), ("dent", 11), ("mt", 22), ("dent", 22)):
        value, _, _ = sr.panel(kind, 4 / 22, Ld, ruptures=RUPTURES)
        py = sr.panel.records
        rup, ser, res = (os.path.join(tmp, f"{kind}{Ld}.{e}") for e in ("rup", "ser", "json"))
        p = run(panel_deck, [("scene", kind), ("Ld", Ld), ("solver", "quasistatic"), ("rule", "worst"),
                             ("contact", "no"), ("ruptures", rup), ("series", ser), ("result", res),
                             ("drop", 0.05)])
        check(p.returncode == 0, f"panel {kind} L/d {Ld}: the deck runs")
        if p.returncode != 0:
            continue
        compare(f"panel {kind} 4/22 L/d {Ld}", py, records(rup), series(ser))
        line = json.loads(open(res).read().splitlines()[-1])
        check(abs(line["value"] / value - 1) < 1e-6 and line["solver"] == "quasistatic",
              f"panel {kind} L/d {Ld}: Sigma_max sqrt(L) {line['value']} = Python {value:.6f}")

    # MODEL.md 6's table: the exact model within 0.1% (its printed digits)
    model = {("mt", 44): 1.2449, ("dent", 44): 1.2401}
    for (kind, Ld), want in model.items():
        res = os.path.join(tmp, f"model{kind}.json")
        run(panel_deck, [("scene", kind), ("Ld", Ld), ("solver", "quasistatic"), ("result", res), ("drop", 0.9)])
        got = json.loads(open(res).read().splitlines()[-1])["value"]
        check(abs(got / want - 1) < 1e-3, f"panel {kind} 4/22 L/d {Ld}: {got:.5f} against MODEL.md 6's {want}")

    # lattice_factor alpha: every critical load factor scales by alpha, the sequence stays
    lines = {}
    for factor in ("none", "0.9"):
        res, rup = os.path.join(tmp, f"lf{factor}.json"), os.path.join(tmp, f"lf{factor}.rup")
        run(panel_deck, [("scene", "mt"), ("Ld", 11), ("solver", "quasistatic"), ("result", res),
                         ("ruptures", rup), ("lattice_factor", factor)])
        pairs = [tuple(line.split()[1:3]) for line in open(rup) if not line.startswith("#")]
        lines[factor] = (json.loads(open(res).read().splitlines()[-1]), pairs)
    (a, ra), (b, rb) = lines["none"], lines["0.9"]
    check(abs(b["value"] / a["value"] - 0.9) < 1e-6 and ra == rb and len(ra) > 5,
          f"lattice_factor 0.9: Sigma_max {b['value']} = 0.9 x {a['value']}, the same {len(ra)} ruptures")

    # the beam: the deck's growth against the Python solver's
    s, lat, crit, reaction, tip, info = sr.beam(22)
    py = sr.bs.grow(s, sr.bs.Criterion(1.0, 1.0, sr.E, sr.NU), crit, RUPTURES, reaction=reaction)
    beam_deck = os.path.join(src, "examples", "beam", "in.beam")
    rup, ser = os.path.join(tmp, "beam.rup"), os.path.join(tmp, "beam.ser")
    p = run(beam_deck, [("Ld", 22), ("solver", "quasistatic"), ("rule", "worst"), ("contact", "no"), ("crackcontact", "no"),
                        ("ruptures", rup), ("series", ser), ("kinktool", "no"), ("dump", "no"),
                        ("stop", 0.5)])
    check(p.returncode == 0, "beam L/d 22: the deck runs")
    if p.returncode == 0:
        compare("beam L/d 22", py, records(rup), series(ser))

    # two ranks: the same sequence and load factors as one
    one, two = (os.path.join(tmp, f"np{n}.rup") for n in (1, 2))
    sers = [os.path.join(tmp, f"np{n}.ser") for n in (1, 2)]
    for ranks, rup, ser in ((1, one, sers[0]), (2, two, sers[1])):
        run(panel_deck, [("scene", "mt"), ("Ld", 22), ("solver", "quasistatic"), ("ruptures", rup),
                         ("series", ser), ("drop", 0.3)], ranks)
    a, b = [(r[0],) for r in records(one)], [(r[0],) for r in records(two)]
    ids = lambda path: [tuple(line.split()[:3]) for line in open(path) if not line.startswith("#")]
    check(len(ids(one)) > 10 and ids(one) == ids(two) and series(sers[0]) == series(sers[1]),
          f"MT L/d 22: {len(ids(one))} ruptures, identical on 1 and 2 ranks (IDs, steps and load factors)")
    # dump frames: every N events and at the last, each the lattice after
    # its event's ruptures; the configuration left behind is the last frame
    qs_deck = os.path.join(src, "tests", "decks", "in.quasistatic")

    def frames(every, stop):
        d = tempfile.mkdtemp(dir=tmp)
        p = run(qs_deck, [("case", "dumps"), ("dir", d), ("every", every), ("stop", stop)])
        got = {}
        for name in os.listdir(d):
            with open(os.path.join(d, name)) as f:
                lines = f.read().splitlines()
            at = lines.index("ITEM: ATOMS id x y") + 1
            xy = [tuple(map(float, line.split()[1:])) for line in lines[at:]]
            got["left" if name == "left.txt" else int(name.split(".")[1])] = xy
        return p, got

    def apart(a, b):
        return max(max(abs(p[0] - q[0]), abs(p[1] - q[1])) for p, q in zip(a, b))

    p, natural = frames(1, "print 10")
    events = max(k for k in natural if k != "left")
    check(p.returncode == 0 and sorted(k for k in natural if k != "left") == list(range(1, events + 1))
          and apart(natural["left"], natural[events]) < 1e-12,
          f"dump 1, natural end: a frame at each of {events} events; the atoms are left as the last one")
    p, every3 = frames(3, "print 10")
    want = sorted(set(range(3, events + 1, 3)) | {events})
    check(sorted(k for k in every3 if k != "left") == want
          and all(apart(every3[k], natural[k]) < 1e-12 for k in want),
          f"dump 3: frames at events {want}, the same as with dump 1")
    p, stopped = frames(2, "stop ruptures 5")
    check(sorted(k for k in stopped if k != "left") == [2, 4, 5]
          and apart(stopped[5], natural[5]) < 1e-12 and apart(stopped["left"], natural[5]) < 1e-12
          and apart(natural[5], natural[4]) > 1e-6,
          "dump 2, stop ruptures 5: frames at 2, 4, 5; the last frame and the atoms left are the "
          "lattice after the 5th event's ruptures (as the natural run's frame 5)")
print(f"{checks - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
