#!/bin/bash
# pakfsi-test: timeout=60
# A clockwise outer boundary with an arc (decks/arc_clockwise.dat, axisymmetric, pressures in
# cmH2O) must be stored counter-clockwise: piece order reversed (first piece = the deck's last
# card, line 15), polylines reversed, arc angles swapped (-90, 90 deg -> -pi/2, pi/2 rad), junction
# points exact (angles to the dump's 10 digits, 1e-9); P = 10 cmH2O must become 980.665 Pa (1 cmH2O = 98.0665 Pa).
DUMP="${PAKFSI_BUILD:?}/tests/deck_dump"
"$DUMP" "${PAKFSI_ROOT:?}/tests/deck/decks/arc_clockwise.dat" > cw.txt || { echo "FAIL: exit $?"; exit 1; }
exec /usr/bin/python3 - cw.txt <<'PYEOF'
import math, re, sys
lines = open(sys.argv[1]).read().splitlines()
failures = 0
def check(what, measured, reference, tol=0.0):
    global failures
    ok = (abs(measured - reference) <= tol) if isinstance(reference, float) else measured == reference
    print(f"check {what}: reference {reference!r}, measured {measured!r}, tolerance {tol}: "
          f"{'ok' if ok else 'FAIL'}")
    failures += not ok
def line(start):
    return next(l for l in lines if l.startswith(start))
pieces = [l for l in lines if re.match(r"piece \d+ line=", l)]
check("piece order (deck lines)", [int(re.search(r"line=(\d+)", l).group(1)) for l in pieces], [15, 14, 11, 8])
arc = line("piece 2 line=")
a0, a1 = (float(x) for x in arc.split("angles=")[1].split())
check("arc start angle [rad]", a0, -math.pi / 2, 1e-9)
check("arc end angle [rad]", a1, math.pi / 2, 1e-9)
pts = {}
for l in lines:
    m = re.match(r"piece (\d+) point (\d+) (\S+) (\S+)", l)
    if m:
        pts.setdefault(int(m.group(1)), []).append((float(m.group(3)), float(m.group(4))))
check("axis piece reversed: first point", pts[1][0], (0.0, 0.0))
check("axis piece reversed: last point", pts[1][-1], (1.0, 0.0))
joins = [pts[k][-1] == pts[k % 4 + 1][0] for k in range(1, 5)]
check("junctions exactly equal (4 of 4)", joins, [True] * 4)
area = 0.0
for k in range(1, 5):
    p = pts[k]
    if k == 2:   # the arc, sampled: centre (1, 0.5), R 0.5
        n = 64
        p = [(1 + 0.5 * math.cos(a0 + (a1 - a0) * i / n), 0.5 + 0.5 * math.sin(a0 + (a1 - a0) * i / n)) for i in range(n + 1)]
    area += sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(p, p[1:]))
check("signed area > 0 (counter-clockwise)", area > 0, True)
pressure = float(line("part 3 outlet").split("pressure=")[1].split()[0])
check("traction P [Pa] = 10 * 98.0665", pressure, 980.665, 1e-9)
check("axisymmetric Stokes, stress form", "flow equations=0 geometry=1 viscous=1" in lines, True)
check("axis part is symmetry", "bc=symmetry" in line("part 4 axis"), True)
check("transient dt end output_every", line("time"), "time steady=F dt=1.000000000E-002 end=1.000000000E+000 output_every=5")
print("PASS" if failures == 0 else f"FAIL: {failures} checks failed")
sys.exit(1 if failures else 0)
PYEOF
