#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Elliptic obstacle (*CIRCLE with RY) in a Stokes channel: mesh hole area vs pi a b.

Deck: tests/verification/decks/stokes_ellipse_obstacle.dat (channel [0,4] x [0,1], ellipse of
semi-axes a = 0.3, b = 0.15 at (1.5, 0.5), boundary size h = 0.02, steady Stokes).
Checks and references:
- the run ends normally;
- the mesh nodes on the hole boundary lie on the ellipse ((x/a)^2 + (y/b)^2 = 1 to 1e-12:
  placed by the PSLG on the curve, midpoints snapped onto it);
- the hole's area (4 minus the mesh area) is that of an inscribed polygon of pi a b: below it,
  by at most the chord bound P h^2 kappa_max / 12 (P the ellipse's perimeter, kappa_max = a/b^2
  its largest curvature, h the boundary size: 6.4e-4, 4.5e-3 of pi a b);
- the lift of the obstacle, symmetric about the channel's centreline, vanishes: |Fy| <= 1e-3 |Fx|.
Run time: about 5 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = pr.repo_path("tests/verification/decks/stokes_ellipse_obstacle.dat")
CENTRE, A, B = np.array([1.5, 0.5]), 0.3, 0.15
CHANNEL_AREA, H_BOUNDARY = 4.0, 0.02
ON_CURVE_TOL, NEAR_CURVE = 1e-12, 1e-3
LIFT_TOL = 1e-3


def quad_areas(xy, conn):
    """Shoelace areas of the quads (n, 4 node ids) [m^2]."""
    x, y = xy[conn, 0], xy[conn, 1]
    return 0.5 * np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1)


def ellipse_perimeter(a, b, n=100000):
    """Perimeter of the ellipse by the polygon of n points (converged to 1e-9) [m]."""
    t = np.linspace(0.0, 2.0 * np.pi, n + 1)
    pts = np.stack([a * np.cos(t), b * np.sin(t)], axis=1)
    return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))


def main():
    checks = pr.Checks()
    summary, wall = pr.run_deck(DECK, "ellipse_obstacle")
    print("elliptic obstacle: %d unknowns, %.1f s (contended machine)" % (summary["dofs"], wall))
    fields = pr.read_fields("ellipse_obstacle")
    xy, conn = fields["xy"], fields["conn"]
    rho = np.sqrt(((xy[:, 0] - CENTRE[0]) / A) ** 2 + ((xy[:, 1] - CENTRE[1]) / B) ** 2)
    near = np.abs(rho - 1.0) < NEAR_CURVE
    worst = float(np.max(np.abs(rho[near] ** 2 - 1.0))) if near.any() else np.inf
    checks.check("hole-boundary nodes on the ellipse (tol %g)" % ON_CURVE_TOL,
                 near.sum() > 0 and worst <= ON_CURVE_TOL,
                 "%d nodes, max |(x/a)^2 + (y/b)^2 - 1| %.2e" % (near.sum(), worst))
    hole = CHANNEL_AREA - float(np.sum(quad_areas(xy, conn)))
    exact = np.pi * A * B
    bound = ellipse_perimeter(A, B) * H_BOUNDARY ** 2 * (A / B ** 2) / 12.0
    checks.check("hole area = pi a b = %.8f minus an inscribed-polygon defect in [0, %.2e]"
                 % (exact, bound), 0.0 <= exact - hole <= bound,
                 "hole %.8f, defect %.3e (%.2e of pi a b)" % (hole, exact - hole,
                                                              (exact - hole) / exact))
    fx, fy = summary["forces"]["ellipse"]
    checks.check("lift of the symmetric obstacle |Fy| <= %g |Fx|" % LIFT_TOL,
                 abs(fy) <= LIFT_TOL * abs(fx), "Fx %.6f, Fy %.3e N/m" % (fx, fy))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
