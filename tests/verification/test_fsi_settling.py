#!/usr/bin/python3
# pakfsi-test: timeout=200
"""Stability of the monolithic FSI step at rho_s/rho_f = 1 over two decades of DT.

Deck: inputs/examples/fsi_settling_disk.dat (disk R = 0.5 released at rest under gravity g = 1 on
the solid only, in a box of fluid at rest, rho_s = rho_f = 1, mu = 0.01; flow time scale
T = sqrt(R/g)). This is the added-mass regime where a partitioned scheme diverges. Runs
DT = 1e-3 T, 1e-2 T, 1e-1 T, 8 steps each.
Pass, for every DT: exit 0 (Newton converged every step), every history value finite; the disk
falls (vy < 0) no faster than free fall (|vy| <= g t, the fluid only resists); its centroid stays
within 1e-3 R of x = 2 (symmetry) and moves down by at most g t (t + dt) / 2 (free fall under
backward Euler, y_n = y_n-1 + dt v_n); area within 1e-3; fluid
force on it bounded by its weight rho_s g A (no growth). For DT = 0.1 T: the mean acceleration over
the first step, vy/dt, within 15 % of the inviscid added-mass value g / (1 + C_a), C_a = 1.11 (a
cylinder in a concentric circular box of radius 2.2, (b^2 + a^2)/(b^2 - a^2)).
Printed, not asserted: the first-step acceleration at the smaller DT (1e-3 T: 0.91 g). It was
0.97 g when tau lacked the (2 rho/dt)^2 term, which let PSPG outweigh continuity as DT -> 0; that
is fixed (TAU_DT=YES, the default). Run time: about 10 s.
Note: the first-step acceleration is compared with the rigid added-mass value only at the largest
DT. This disk (E = 1e3, elastic wave speed 32 m/s) is not rigid over shorter steps: its interior
falls freely until the waves cross it (R / c = 0.016 s), so 0.91 g at DT = 1e-3 T is physical;
test_fsi_added_mass.py checks the added mass at small DT with a stiff disk.
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_settling_disk.dat"
TIME_CARD = "*TRANSIENT, DT=0.0707, END=0.5656, OUTPUT_EVERY=8"
G, R, RHO, CONTOUR, X0 = 1.0, 0.5, 1.0, 32, 2.0
T_FLOW = math.sqrt(R / G)
DT_FRACTIONS = (1e-3, 1e-2, 1e-1)
STEPS = 8
C_ADDED = (2.2**2 + R**2) / (2.2**2 - R**2)
ADDED_MASS_RTOL = 0.15
SYMMETRY_TOL, AREA_TOL = 1e-3, 1e-3


def run(fraction):
    """Run with DT = fraction T; return (history column function, dt)."""
    dt = fraction * T_FLOW
    tag = "dt_%g" % fraction
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        (TIME_CARD, "*TRANSIENT, DT=%.10g, END=%.10g, OUTPUT_EVERY=%d" % (dt, STEPS * dt, STEPS))])
    summary, wall = pr.run_deck(deck, tag)
    head, rows = pr.load_history(tag)
    print("DT = %g T = %.4g s: %d steps, %d unknowns, Newton iterations %d, %.1f s"
          % (fraction, dt, summary["steps"], summary["dofs"], summary["newton_iterations"], wall))
    if not np.all(np.isfinite(rows)):
        raise pr.TestFailure("%s: history.csv has non-finite values" % tag)
    return (lambda name: pr.history_column(head, rows, name)), dt


def main():
    checks = pr.Checks()
    weight = RHO * G * 0.5 * CONTOUR * R**2 * math.sin(2 * math.pi / CONTOUR)
    a_added = G / (1.0 + C_ADDED)
    for fraction in DT_FRACTIONS:
        col, dt = run(fraction)
        t, vy = col("time"), col("vy_disk")
        tag = "DT = %g T" % fraction
        checks.check("%s: %d steps done" % (tag, STEPS), len(t) == STEPS, "%d rows" % len(t))
        checks.check("%s: falls, no faster than free fall (0 < -vy <= g t)" % tag,
                     bool(np.all(vy < 0) and np.all(-vy <= G * t)),
                     "-vy/(g t) from %.3f to %.3f" % (np.min(-vy / (G * t)), np.max(-vy / (G * t))))
        drop = 2.0 - col("y_disk")
        checks.check("%s: centroid drop within [0, g t (t + dt)/2], |x - 2| <= %g R"
                     % (tag, SYMMETRY_TOL),
                     bool(np.all(drop >= 0) and np.all(drop <= 0.5 * G * t * (t + dt))
                          and np.all(np.abs(col("x_disk") - X0) <= SYMMETRY_TOL * R)),
                     "final drop %.3e m, max |x - 2| %.2e m" % (drop[-1],
                                                                 np.max(np.abs(col("x_disk") - X0))))
        area = float(np.max(np.abs(col("volume_ratio_disk") - 1.0)))
        force = float(np.max(np.hypot(col("fx_disk"), col("fy_disk"))))
        checks.check("%s: area within %g, fluid force <= weight %.4f N/m" % (tag, AREA_TOL, weight),
                     area <= AREA_TOL and force <= weight, "area %.2e, max |F| %.4f N/m"
                     % (area, force))
        a_first = -vy[0] / dt
        print("   first-step acceleration %.4f g (added-mass value %.4f g)" % (a_first / G,
                                                                             a_added / G))
        if fraction == DT_FRACTIONS[-1]:
            checks.check("%s: first-step acceleration = g/(1 + C_a) = %.4f (rtol %g)"
                         % (tag, a_added, ADDED_MASS_RTOL),
                         abs(a_first / a_added - 1.0) <= ADDED_MASS_RTOL,
                         "%.4f, relative difference %.3f" % (a_first, a_first / a_added - 1.0))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
