#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Elliptic Mooney-Rivlin cell in planar Poiseuille flow: a few FSI steps without error.

Deck: tests/verification/decks/fsi_poiseuille_ellipse.dat (channel H = 1, L = 5, centreline
velocity U = 1, mu = 1, Stokes; the cell a *DISK with R = a = 0.15 along the flow and RY = b =
0.075 across it, released at rest on the centreline at x = 1.7; MATERIAL=MOONEY_RIVLIN, E =
1000, NU = 0.3, C01 = 100; 6 steps of 0.05).
Checks and references:
- the run ends normally (exit 0) after 6 steps;
- deformation (L - W)/(L + W) of the cell stays at that of the ellipse, (a - b)/(a + b) = 1/3,
  within 0.01 (the cell is stiff: E / (mu U / H) = 1000);
- the cell is carried downstream slower than the centreline fluid: 0 < vx < U at the end;
- it stays on the centreline by symmetry: |y - 0.5| <= 1e-3 b;
- its volume ratio J follows the pressure of the undisturbed Poiseuille flow at its centroid,
  p = 8 mu U (L - x) / H^2 (outlet p = 0), through the volumetric law p = -K (J - 1),
  K = E / (3 (1 - 2 NU)): |J - (1 - p/K)| <= 0.01 (the cell's own disturbance of the
  pressure and the shear stresses are not in the reference; measured about 0.004).
Run time: about 10 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = pr.repo_path("tests/verification/decks/fsi_poiseuille_ellipse.dat")
STEPS = 6
A, B = 0.15, 0.075                  # semi-axes [m]
U, MU, H, L = 1.0, 1.0, 1.0, 5.0    # centreline velocity, viscosity, height, length
E, NU = 1000.0, 0.3
DEFORMATION_TOL = 0.01
Y_TOL = 1e-3                        # fraction of b
VOLUME_TOL = 0.01


def main():
    checks = pr.Checks()
    summary, wall = pr.run_deck(DECK, "ellipse")
    head, rows = pr.load_history("ellipse")
    col = lambda name: pr.history_column(head, rows, name)  # noqa: E731
    print("elliptic cell: %d steps, %.1f s (contended machine)" % (summary["steps"], wall))
    checks.check("run ends after %d steps" % STEPS, summary["steps"] == STEPS,
                 "%d steps" % summary["steps"])
    deformation = col("deformation_cell")
    shape_ref = (A - B) / (A + B)
    worst = float(np.max(np.abs(deformation - shape_ref)))
    checks.check("deformation stays (a - b)/(a + b) = %.4f within %g" % (shape_ref,
                 DEFORMATION_TOL), worst <= DEFORMATION_TOL,
                 "%s; max deviation %.2e" % (" ".join("%.4f" % v for v in deformation), worst))
    vx = float(col("vx_cell")[-1])
    checks.check("carried downstream slower than the centreline fluid: 0 < vx < U = %g" % U,
                 0.0 < vx < U, "vx %.5f" % vx)
    dy = float(np.max(np.abs(col("y_cell") - 0.5)))
    checks.check("stays on the centreline: |y - 0.5| <= %g b" % Y_TOL, dy <= Y_TOL * B,
                 "max |y - 0.5| %.2e" % dy)
    x_c = float(col("x_cell")[-1])
    pressure = 8.0 * MU * U * (L - x_c) / H**2
    bulk = E / (3.0 * (1.0 - 2.0 * NU))
    j_ref = 1.0 - pressure / bulk
    j = float(col("volume_ratio_cell")[-1])
    checks.check("volume ratio vs 1 - p(x_c)/K = %.5f (p = %.3f Pa, K = %.1f Pa) within %g"
                 % (j_ref, pressure, bulk, VOLUME_TOL), abs(j - j_ref) <= VOLUME_TOL,
                 "J %.5f, difference %.2e" % (j, j - j_ref))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
