#!/usr/bin/python3
# pakfsi-test: timeout=900
"""Conservation through a remeshing FSI run: a soft disk carried through a channel constriction.

Deck: inputs/examples/fsi_constriction_disk.dat (channel of height 1 narrowed to 0.6 by polyline
ramps, Navier-Stokes, mu = 0.1, inflow ramped in over 0.5 s; disk R = 0.15, E = 200, rho = 1,
released at rest at x = 1; 20 steps of 0.1 s, it passes the constriction).
Checks, every step (history.csv, fluxes are outward flow rates of each part):
  - mass balance flux_inlet + flux_outlet + flux_wall + flux_solid_disk = 0, tolerance 1e-10 times
    the peak inflow (continuity tested with q = 1 is exact in the discrete equations: the PSPG
    term has grad q = 0; anything larger means a dropped or doubled continuity row);
  - the interface flux is the disk's area change, exactly: the step's fluid mesh lies at the
    start-of-step contour x (the flux_solid_disk of step n is taken there with the end-of-step
    velocity v, linear along each edge), and the contour polygon's area is quadratic in its
    vertices, so A(x + dt v) - A(x) = -dt flux_solid + dt^2 A(v), A(v) = 1/2 sum v_k x v_k+1
    (v from results.h5, every step). Tolerance 1e-9 times dt |flux| scale (U_max times the
    perimeter); a plain finite difference (A_n - A_n-1)/dt differs from -flux by dt A(v) (up to
    1.2e-4 here, printed);
  - nu = 0.3 (compressible): the area change follows the mean surrounding pressure,
    A/A0 - 1 = -p_mean / K, K = lambda + mu = 192.3 Pa (plane strain, small strain), p_mean the
    mean fluid pressure over the contour nodes (results.h5; for a linear pressure field it equals
    the pressure at the centroid, the disk's mean stress by the mean stress theorem). The viscous
    normal stress (mu U/R ~ 1 Pa here) and the nonlinearity (strain up to 7 %) are neglected:
    tolerance 3 % of |p_mean/K| + 2e-4;
  - FORMULATION=INCOMPRESSIBLE: the area stays within 0.5 % (brief) and, measured, within 1e-6;
  - both disks pass the constriction (final centroid x > 3).
Run time: about 40 s (release; about 5x that with PROFILE=debug).
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_constriction_disk.dat"
E, NU, DT, R, CONTOUR = 200.0, 0.3, 0.1, 0.15, 32
BALANCE_RTOL = 1e-10
FLUX_IDENTITY_RTOL = 1e-9
PRESSURE_RTOL, PRESSURE_ATOL = 0.03, 2e-4
AREA_TOL_BRIEF, AREA_TOL_MEASURED = 5e-3, 1e-6
X_PASSED = 3.0


def bulk_modulus():
    """Plane-strain in-plane bulk modulus lambda + mu [Pa]."""
    return E * NU / ((1 + NU) * (1 - 2 * NU)) + E / (2 * (1 + NU))


def contour_mean_pressure(out, step):
    """Mean fluid pressure over the fluid nodes on the disk contour at output step `step`.

    The fluid mesh written for a step is moved with the solids to the end of the step, so its
    interface nodes are the contour nodes at x0 + u."""
    s = pr.read_solid_fields(out, "disk", step)
    f = pr.read_fields(out, step)
    contour = contour_nodes(out)
    x = s["xy"][contour] + s["displacement"][contour]
    dist = ((f["xy"][None, :, :] - x[:, None, :])**2).sum(axis=2)
    nearest = dist.argmin(axis=1)
    gap = float(np.sqrt(dist.min(axis=1).max()))
    if gap > 1e-9 * R:
        raise pr.TestFailure("step %d: contour node %.3e m away from its fluid node" % (step, gap))
    return float(f["pressure"][nearest].mean())


def contour_nodes(out):
    """Indices of the disk's contour nodes, counter-clockwise (from the reference mesh)."""
    s = pr.read_solid_fields(out, "disk")
    rel = s["xy"] - s["xy"].mean(axis=0)
    radius = np.hypot(rel[:, 0], rel[:, 1])
    contour = np.where(np.abs(radius - radius.max()) <= 1e-9 * R)[0]
    if len(contour) != CONTOUR:
        raise pr.TestFailure("found %d contour nodes, expected %d" % (len(contour), CONTOUR))
    return contour[np.argsort(np.arctan2(rel[contour, 1], rel[contour, 0]))]


def polygon_area(x):
    """Signed area of the closed polygon with vertices x (n, 2), counter-clockwise > 0."""
    return 0.5 * float(np.sum(x[:, 0] * np.roll(x[:, 1], -1) - np.roll(x[:, 0], -1) * x[:, 1]))


def fluxes(checks, col, out, tag):
    """Mass balance and interface flux against the exact polygon area change, every step."""
    inflow = float(np.max(np.abs(col("flux_inlet"))))
    balance = col("flux_inlet") + col("flux_outlet") + col("flux_wall") + col("flux_solid_disk")
    worst = float(np.max(np.abs(balance)))
    checks.check("%s: inflow + outflow + wall + interface flux = 0 every step (tol %g x %.3f)"
                 % (tag, BALANCE_RTOL, inflow), worst <= BALANCE_RTOL * inflow,
                 "max |sum| %.2e m^2/s" % worst)
    contour = contour_nodes(out)
    worst_exact, worst_fd, scale = 0.0, 0.0, 0.0
    for i, step in enumerate(col("step").astype(int)):
        s = pr.read_solid_fields(out, "disk", step)
        x_end = s["xy"][contour] + s["displacement"][contour]
        v = s["velocity"][contour]
        x_start = x_end - DT * v
        change = polygon_area(x_end) - polygon_area(x_start)
        flux = col("flux_solid_disk")[i]
        worst_exact = max(worst_exact, abs(change + DT * flux - DT**2 * polygon_area(v)))
        worst_fd = max(worst_fd, abs(change / DT + flux))
        perimeter = float(np.sum(np.linalg.norm(np.roll(x_start, -1, axis=0) - x_start, axis=1)))
        scale = max(scale, float(np.max(np.linalg.norm(v, axis=1))) * perimeter)
    tol = FLUX_IDENTITY_RTOL * DT * scale
    checks.check("%s: A(x + dt v) - A(x) = -dt flux + dt^2 A(v) every step (tol %.2e m^2)"
                 % (tag, tol), worst_exact <= tol, "max residual %.2e m^2 (plain difference "
                 "|dA/dt + flux| up to %.2e m^2/s)" % (worst_exact, worst_fd))


def compressible(checks):
    """nu = 0.3 disk: balance and area change against the surrounding pressure."""
    summary, wall = pr.run_deck(pr.repo_path(DECK), "compressible")
    head, rows = pr.load_history("compressible")
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    print("compressible disk: %d steps, %d unknowns, %.1f s" % (summary["steps"], summary["dofs"],
                                                                 wall))
    fluxes(checks, col, "compressible", "nu = 0.3")
    bulk = bulk_modulus()
    print("   step  x_disk   A/A0-1      -p_mean/K   difference   (K = %.4g Pa)" % bulk)
    worst, ok = 0.0, True
    for i, step in enumerate(col("step").astype(int)):
        p_mean = contour_mean_pressure("compressible", step)
        strain, estimate = col("volume_ratio_disk")[i] - 1.0, -p_mean / bulk
        diff = strain - estimate
        ok = ok and abs(diff) <= PRESSURE_RTOL * abs(estimate) + PRESSURE_ATOL
        worst = max(worst, abs(diff) / (abs(estimate) + PRESSURE_ATOL / PRESSURE_RTOL))
        print("   %4d  %.3f   %+.5f    %+.5f    %+.2e" % (step, col("x_disk")[i], strain, estimate,
                                                         diff))
    checks.check("nu = 0.3: A/A0 - 1 = -p_mean/K every step (tol %g |p_mean/K| + %g)"
                 % (PRESSURE_RTOL, PRESSURE_ATOL), ok, "worst |diff| / (|estimate| + %g) = %.3f"
                 % (PRESSURE_ATOL / PRESSURE_RTOL, worst))
    checks.check("nu = 0.3: the disk passes the constriction (x > %g)" % X_PASSED,
                 col("x_disk")[-1] > X_PASSED, "final x %.3f" % col("x_disk")[-1])


def incompressible(checks):
    """Incompressible disk: balance and constant area."""
    deck = pr.derive_deck(DECK, "incompressible.dat", replace=[
        ("E=200.0, NU=0.3", "E=200.0, FORMULATION=INCOMPRESSIBLE")])
    summary, wall = pr.run_deck(deck, "incompressible")
    head, rows = pr.load_history("incompressible")
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    print("incompressible disk: %d steps, %d unknowns, %.1f s" % (summary["steps"],
                                                                   summary["dofs"], wall))
    fluxes(checks, col, "incompressible", "incompressible")
    dev = float(np.max(np.abs(col("volume_ratio_disk") - 1.0)))
    checks.check("incompressible: area within %g (brief) over the run" % AREA_TOL_BRIEF,
                 dev <= AREA_TOL_BRIEF, "max |A/A0 - 1| %.2e" % dev)
    checks.check("incompressible: area within %g (measured level)" % AREA_TOL_MEASURED,
                 dev <= AREA_TOL_MEASURED, "max |A/A0 - 1| %.2e" % dev)
    checks.check("incompressible: the disk passes the constriction (x > %g)" % X_PASSED,
                 col("x_disk")[-1] > X_PASSED, "final x %.3f" % col("x_disk")[-1])


def main():
    checks = pr.Checks()
    compressible(checks)
    incompressible(checks)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
