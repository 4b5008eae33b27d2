#!/bin/bash
# pakfsi-test: timeout=60
# Good decks: the DFG 2D-1 geometry (Schaefer & Turek 1996: channel [0,2.2] x [0,0.41] m,
# cylinder R = 0.05 m at (0.2, 0.2), parabolic inflow peak 0.3 m/s) read by read_model must dump
# the deck's values in SI; the same deck written in micrometres (*UNITS, LENGTH=UM) must dump the
# same numbers (relative tolerance 1e-12: the only error is the rounding of x * 1e-6).
DUMP="${PAKFSI_BUILD:?}/tests/deck_dump"
DECKS="${PAKFSI_ROOT:?}/tests/deck/decks"
"$DUMP" "$DECKS/dfg_2d1.dat" > si.txt || { echo "FAIL: dfg_2d1.dat exit $?"; exit 1; }
"$DUMP" "$DECKS/dfg_2d1_um.dat" > um.txt || { echo "FAIL: dfg_2d1_um.dat exit $?"; exit 1; }
exec /usr/bin/python3 - si.txt um.txt <<'PYEOF'
import re
import os, sys
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.environ["PAKFSI_ROOT"], "tests", "deck"))
from dump_checks import DumpChecks
RTOL = 1e-12
si = open(sys.argv[1]).read().splitlines()
um = open(sys.argv[2]).read().splitlines()
checks = DumpChecks(RTOL)
check, check_number = checks.check, checks.check_number

def number(line_start, field=None, index=0, lines=si):
    """The index-th number after 'field=' (or after the key) on the line starting with line_start."""
    for line in lines:
        if line.startswith(line_start):
            text = line.split(field + "=", 1)[1] if field else line[len(line_start):]
            return float(text.split()[index])
    raise SystemExit(f"FAIL: no line '{line_start}' in the dump")

check("title", si[0], "title DFG 2D-1 cylinder in a channel")
check("parts", [l.split()[2] + " " + l.split()[3] for l in si if re.match(r"part \d+ \w+ bc=", l)],
      ["wall bc=noslip", "outlet bc=outflow", "inlet bc=velocity", "cylinder bc=noslip"])
check_number("outlet corner x [m]", number("piece 2 point 2"), 2.2)
check_number("channel height [m]", number("piece 2 point 2", index=1), 0.41)
check_number("cylinder centre x [m]", number("obstacle 1", "center"), 0.2)
check_number("cylinder radius [m]", number("obstacle 1", "radius"), 0.05)
check_number("inlet peak velocity [m/s]", number("part 3 inlet", "velocity"), 0.3)
check("inlet profile", "profile=parabolic" in next(l for l in si if l.startswith("part 3 inlet")), True)
check_number("mesh size [m]", number("mesh", "size"), 0.02)
check_number("refine size [m]", number("refine 1", "size"), 0.004)
check_number("viscosity [Pa s]", number("fluid", "viscosity"), 1e-3)
check_number("probe front x [m]", number("probe 1 front"), 0.15)
check_number("LREF [m]", number("coefficients", "lref"), 0.1)
check("Navier-Stokes, planar, Laplacian", "flow equations=1 geometry=0 viscous=0" in si, True)
check("solver UMFPACK (2)", "solver kind=2" in si, True)
check_number("length_unit of the UM deck [m]", number("length_unit", lines=um), 1e-6)

# The UM deck must give the same SI numbers everywhere (lines and title differ by design).
def numbers(line):
    return [float(x) for x in re.findall(r"-?\d\.\d+E[+-]\d+", line)]
skip = re.compile(r"^(title|length_unit)|line=")
pairs = [(a, b) for a, b in zip(si, um) if not skip.search(a)]
check("dump lengths (SI vs UM deck)", len(si), len(um))
worst = 0.0
for a, b in pairs:
    na, nb = numbers(a), numbers(b)
    if len(na) != len(nb) or re.sub(r"-?\d\.\d+E[+-]\d+", "#", a) != re.sub(r"-?\d\.\d+E[+-]\d+", "#", b):
        print(f"FAIL: lines differ beyond numbers:\n  {a}\n  {b}")
        checks.count(False)
        continue
    for x, y in zip(na, nb):
        scale = max(abs(x), abs(y))
        if scale > 0:
            worst = max(worst, abs(x - y) / scale)
print(f"check UM deck == SI deck over {len(pairs)} lines: worst relative difference {worst:.3g}, "
      f"tolerance {RTOL}: {'ok' if worst <= RTOL else 'FAIL'}")
checks.count(worst <= RTOL)
checks.finish()
PYEOF
