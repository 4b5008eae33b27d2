#!/usr/bin/python3
# pakfsi-test: timeout=180
"""FSI: an exactly incompressible cell does not feel the pressure level (interface pressure on
the current contour, docs/theory.md 3.6).

Deck: inputs/ctc_capillary.dat (axisymmetric CTC, D = 10 um, E = 100 Pa, FORM=INCOMPRESSIBLE,
P = 10 cmH2O) on a coarse mesh (*MESH SIZE = 5 um, 48 contour nodes), fixed DT = 60 us, the
first 30 steps (the cell enters the taper and reaches the capillary, deformation index ~0.5).
Case pair: the inlet at p = 0 and the outlet at -P (the deck), and both raised by G = P =
980.665 Pa (inlet +G, outlet G - P, both ramped like the deck's outlet).
Reference: a uniform pressure added to the fluid changes an incompressible solid's stress by
-G I and nothing else (the Stokes fluid's velocity and the cell's motion are unchanged), so the
two runs must give the same history. Tolerances: centroid x within 1e-5 of its travel and the
deformation index within 1e-5 at every common step (solver tolerance level; the test prints
the measured differences).
Control (the test can fail): the same pair with *COUPLING PRESSURE=FROZEN (the pressure load on
the contour of the step's start) differs by more than 10 times those tolerances (measured 6.1e-2 of the
travel and 3.9e-2 in the deformation index), so the invariance is the coupling's doing.
Run time: about 15 s (four runs of 3-4 s).
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_capillary.dat"
GAUGE_PA = 980.665
STEPS = 30
X_RTOL, DEFORMATION_ATOL = 1e-5, 1e-5
CONTROL_FACTOR = 10.0


def gauge_deck(coupling):
    """The CTC deck with a GAUGE parameter on inlet and outlet, fixed DT, the coupling given."""
    return pr.derive_deck(DECK, "ctc_gauge_%s.dat" % coupling.lower(), replace=[
        ("AXIS = 0.5\n", "AXIS = 0.5\nGAUGE = 0\n"),
        ("*TRACTION, PART=inlet, P=0.0", "*TRACTION, PART=inlet, P={GAUGE}, RAMP={0.01/P_CMH2O}"),
        ("*TRACTION, PART=outlet, P={-98.0665*P_CMH2O}",
         "*TRACTION, PART=outlet, P={GAUGE-98.0665*P_CMH2O}"),
        ("*MESH, SIZE=4.0", "*MESH, SIZE=5.0"),
        ("*TRANSIENT, DT={0.002/P_CMH2O}", "*COUPLING, PRESSURE=%s\n*TRANSIENT, DT={0.0006/P_CMH2O}"
         % coupling),
        ("MAX_MOVE=0.5", "MAX_MOVE=0")])


def history_pair(coupling):
    """(time, x_cell, deformation_cell) of the runs at gauge 0 and G, on their common steps."""
    deck = gauge_deck(coupling)
    runs = []
    for gauge in (0.0, GAUGE_PA):
        out = "%s_%g" % (coupling.lower(), gauge)
        pr.run_pakfsi([deck, "--out", out, "--set", "GAUGE=%r" % gauge, "--set", "N_CONTOUR=48",
                       "--steps", STEPS, "--quiet"])
        header, rows = pr.load_history(out)
        runs.append({name: pr.history_column(header, rows, name)
                     for name in ("time", "x_cell", "deformation_cell")})
    base, shifted = runs
    common = np.intersect1d(np.round(base["time"], 12), np.round(shifted["time"], 12))
    picked = []
    for run in runs:
        index = [int(np.argmin(abs(run["time"] - t))) for t in common]
        picked.append({k: v[index] for k, v in run.items()})
    return common, picked[0], picked[1]


def differences(coupling):
    """Largest relative centroid difference and deformation difference over the common steps."""
    times, base, shifted = history_pair(coupling)
    travel = abs(base["x_cell"][-1] - base["x_cell"][0]) + 1e-30
    dx = np.max(abs(base["x_cell"] - shifted["x_cell"])) / travel
    ddef = np.max(abs(base["deformation_cell"] - shifted["deformation_cell"]))
    return len(times), dx, ddef, travel


def main():
    checks = pr.Checks()
    n, dx, ddef, travel = differences("FOLLOWER")
    checks.check("FOLLOWER: centroid x independent of the pressure level within %.0e of its "
                 "travel" % X_RTOL, n >= 20 and dx <= X_RTOL,
                 "%d common steps, travel %.3f um, max difference %.2e" % (n, travel * 1e6, dx))
    checks.check("FOLLOWER: deformation index independent of the pressure level within %.0e"
                 % DEFORMATION_ATOL, ddef <= DEFORMATION_ATOL, "max difference %.2e" % ddef)
    n, dx_frozen, ddef_frozen, _ = differences("FROZEN")
    checks.check("control: FROZEN differs by more than %g times the tolerances"
                 % CONTROL_FACTOR, n >= 5 and (dx_frozen > CONTROL_FACTOR * X_RTOL
                                               or ddef_frozen > CONTROL_FACTOR * DEFORMATION_ATOL),
                 "%d common steps, centroid %.2e of the travel, deformation %.2e"
                 % (n, dx_frozen, ddef_frozen))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
