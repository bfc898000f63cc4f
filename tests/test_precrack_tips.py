#!/usr/bin/python3
"""A pre-crack's tips under pairs track (issue 14): brittle/crack keeps, for
each end of its segment that lies in the lattice, the end itself as the tip's
ideal point and the segment's direction, with the bond it cut nearest that
end (brittle_tip_lines.h). Checked against the geometry, exactly:
- tests/decks/in.precrack_tips cuts an interior crack (two ends in the
  plate) and an edge crack (one end outside): three lines, each on a bond the
  segment crosses, the crossing nearest its end, with the bond's midpoint plus
  the kept point equal to the end (1e-12 d) and the direction the unit
  segment, outward;
- the lines go through a restart file and a data file written before any
  fix brittle/break exists, on 1 and on 2 ranks, and read back on 1 and on 2
  ranks, digit for digit;
- the first tip advance (brittle/quasistatic, pairs track) starts from the
  exact end: its ideal line passes through the end (1e-9 d), where a line
  fitted to the cut's triangle centroids would start up to 0.3 d away.

    test_precrack_tips.py LAUNCHER MPIEXEC SOURCE_DIR
"""
import math
import os
import subprocess
import sys
import tempfile

lmp, mpiexec, src = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
deck = os.path.join(src, "tests", "decks", "in.precrack_tips")
# the deck's segments: (x1 y1)-(x2 y2) interior, (x3 y3)-(x4 y4) from outside the plate
SEGMENTS = [((12.3, 15.1), (25.7, 22.9)), ((-5.0, 30.2), (9.35, 30.2))]
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def run(d, ranks, *pairs):
    cmd = [lmp, "-in", deck, "-log", "none", "-screen", "none"]
    if ranks > 1:
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    for k, v in pairs:
        cmd += ["-var", k, str(v)]
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")


def read(path):
    """atom positions by ID, the 'pretip' and 'tipline' lines (as text and as numbers)"""
    with open(path) as f:
        lines = f.read().splitlines()
    pos, pretip, tipline = {}, [], []
    at = next(k for k, l in enumerate(lines) if l.startswith("Atoms")) + 2
    while at < len(lines) and lines[at].strip():
        v = lines[at].split()
        pos[int(v[0])] = (float(v[2]), float(v[3]))
        at += 1
    for l in lines:
        if l.startswith("pretip "):
            pretip.append(l)
        elif l.startswith("tipline "):
            tipline.append(l)
    return pos, pretip, tipline


def numbers(line):
    v = line.split()[1:]
    return int(v[0]), int(v[1]), [float(x) for x in v[2:]]


def crossing(p1, p2, q1, q2):
    """where along q1-q2 (0..1) the open segments cross, None if they do not"""
    r = (p2[0] - p1[0], p2[1] - p1[1])
    s = (q2[0] - q1[0], q2[1] - q1[1])
    den = s[0] * r[1] - s[1] * r[0]
    if den == 0.0:
        return None
    w = (p1[0] - q1[0], p1[1] - q1[1])
    t_q = (w[0] * r[1] - w[1] * r[0]) / den
    t_p = (w[0] * s[1] - w[1] * s[0]) / den
    return t_q if 0.0 < t_q < 1.0 and 0.0 < t_p < 1.0 else None


def bonds_of(pos):
    """every nearest-neighbour pair of the hex lattice (bond length 1)"""
    ids = sorted(pos)
    cell = {}
    for i in ids:
        cell.setdefault((math.floor(pos[i][0]), math.floor(pos[i][1])), []).append(i)
    out = []
    for i in ids:
        cx, cy = math.floor(pos[i][0]), math.floor(pos[i][1])
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cell.get((cx + dx, cy + dy), []):
                    if j > i and abs(math.dist(pos[i], pos[j]) - 1.0) < 0.05:
                        out.append((i, j))
    return out


with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "t")
    run(d, 1, ("out", out))
    pos, pretip, _ = read(out + ".data")
    bonds = bonds_of(pos)

    # the expected tips: per end in the lattice, the crossed bond nearest it
    expected = {}
    for q1, q2 in SEGMENTS:
        cut = [(crossing(pos[a], pos[b], q1, q2), a, b) for a, b in bonds]
        cut = [c for c in cut if c[0] is not None]
        for end, other, pick in ((q1, q2, min), (q2, q1, max)):
            s, a, b = pick(cut, key=lambda c: c[0])
            mid = ((pos[a][0] + pos[b][0]) / 2, (pos[a][1] + pos[b][1]) / 2)
            if math.dist(mid, end) < 1.0:
                expected[(a, b)] = (end, other)
    check(len(expected) == 3, f"the deck's cracks have 3 ends in the plate (found {len(expected)})")
    check(len(pretip) == len(expected), f"{len(pretip)} pretip lines for {len(expected)} tips")
    for line in pretip:
        a, b, v = numbers(line)
        if (a, b) not in expected:
            check(False, f"pretip on bond {a}-{b}, which is not the cut bond nearest an end in the plate")
            continue
        end, other = expected[(a, b)]
        mid = ((pos[a][0] + pos[b][0]) / 2, (pos[a][1] + pos[b][1]) / 2)
        miss = math.dist((mid[0] + v[0], mid[1] + v[1]), end)
        length = math.dist(end, other)
        t = ((end[0] - other[0]) / length, (end[1] - other[1]) / length)
        turn = math.hypot(v[2] - t[0], v[3] - t[1])
        check(miss < 1e-12 and turn < 1e-12,
              f"bond {a}-{b}: tip point {miss:.1e} d from the end {end}, direction {turn:.1e} from the segment's")

    # through restart and data files, written and read on 1 and 2 ranks
    for write_ranks in (1, 2):
        o = os.path.join(d, f"w{write_ranks}")
        run(d, write_ranks, ("out", o))
        for kind in ("restart", "data"):
            for read_ranks in (1, 2):
                run(d, read_ranks, ("out", o), ("phase", kind))
                _, again, _ = read(o + f".from_{kind}.data")
                check(again == pretip, f"{kind} file written on {write_ranks} rank(s), read on {read_ranks}: "
                                       f"pretip lines {'equal' if again == pretip else 'differ'}")
                os.rename(o + f".from_{kind}.data", o + f".from_{kind}_{read_ranks}.data")

    # the first advance starts at the exact end
    pos, _, tipline = read(out + ".grown.data")
    advances = [numbers(l) for l in tipline if (numbers(l)[0], numbers(l)[1]) not in expected]
    check(len(advances) == 1, f"one tip advance kept after the first rupture (found {len(advances)})")
    for a, b, v in advances:
        mid = ((pos[a][0] + pos[b][0]) / 2, (pos[a][1] + pos[b][1]) / 2)
        p = (mid[0] + v[0], mid[1] + v[1])
        off = min(abs((p[0] - e[0][0]) * v[3] - (p[1] - e[0][1]) * v[2]) for e in expected.values())
        check(off < 1e-9, f"the advance's line through bond {a}-{b} passes {off:.1e} d from a crack end")
if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
