#!/usr/bin/python3
# pakfsi-test: timeout=600
"""FSI interface patch tests: a disk carried by uniform flow, and a disk at rest under gravity.

1. Uniform flow (inputs/examples/fsi_disk_uniform.dat): slip channel, uniform inflow U = 1, a
   neutrally buoyant neo-Hookean disk (R = 0.5, centre (3, 2)) starting with the flow's velocity.
   Exact: rigid translation with U, no deformation, no relative flow. Checked per step (history)
   and per output step (results.h5): centroid x = x0 + U t, y = y0 (tol 1e-8 R); mean velocity U
   (tol 1e-8 U); volume ratio 1 (tol 1e-10); fluid force on the disk 0 (tol 1e-8 rho U^2 R);
   max over the solid nodes |u - U t e_x| (tol 1e-8 R); max over the fluid nodes |v - U e_x|
   (tol 1e-8 U).
2. Hydrostatics (inputs/examples/fsi_hydrostatic_disk.dat): box with a do-nothing top, fluid body
   force -rho g, disk with GY = -g (same force per mass), rho = 1, g = 1, R = 0.5, centre depth 2.
   What is exact (continuum): v = 0; p = rho g (H - y); the disk's stress is -p(y) I, linear in
   depth (NOT homogeneous: the brief's guess), so a compressible disk strains by -p/(2K) per axis
   (K = lambda + mu, plane strain) with a quadratic displacement field that bilinear quads cannot
   represent: element stresses are checked against -p(y_e) I with tolerance 2 % of rho g R
   (discretisation, not round-off). The area shrinks by exactly p(centroid)/K to first order (mean
   stress theorem): checked within 1 % of that estimate. The fluid force on the disk is the
   buoyancy rho g A_h, A_h the contour polygon's area, exact in the discrete equations when v = 0
   (p linear is in the FE space): tol 1e-4 relative (the compression transient). The compressed
   disk is denser than the fluid by p/K and settles (Stokes-like, ~1e-7 per s): not asserted.
   With FORMULATION=INCOMPRESSIBLE (E = 1e3) the disk stays in place: centroid drift <= 1e-5 R,
   fluid speed <= 1e-8 rho g R^2 / mu after 2.5 s (the small discrete deformation settles), volume
   ratio 1 within 1e-10, stress as above (one pressure per element cannot carry the linear p
   exactly: 2 % of rho g R).
Run time: about 15 s.
"""
import math
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

UNIFORM_DECK = "inputs/examples/fsi_disk_uniform.dat"
HYDRO_DECK = "inputs/examples/fsi_hydrostatic_disk.dat"
U, X0, Y0, R, RHO = 1.0, 3.0, 2.0, 0.5, 1.0          # uniform case [m/s, m, m, m, kg/m^3]
G, H_BOX, E_HYDRO, NU_HYDRO, CONTOUR = 1.0, 4.0, 1.0e6, 0.3, 32   # hydrostatic case
E_INCOMPRESSIBLE = 1.0e3
TIGHT = 1e-8                       # round-off level relative tolerance of the exact patch
VOLUME_TOL = 1e-10
BUOYANCY_RTOL = 1e-4
AREA_RTOL = 1e-2
STRESS_TOL = 0.02                  # fraction of rho g R
DRIFT_TOL = 1e-5                   # fraction of R
REST_TOL = 1e-8                    # fraction of rho g R^2 / mu (decaying settling transient)


def uniform_flow(checks):
    """Rigid translation of a disk carried by uniform flow."""
    summary, wall = pr.run_deck(pr.repo_path(UNIFORM_DECK), "uniform")
    head, rows = pr.load_history("uniform")
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    t = col("time")
    print("uniform flow: %d steps, %d unknowns, %.1f s" % (len(t), summary["dofs"], wall))
    checks.check("history has one row per step", len(t) == summary["steps"] and len(t) > 0,
                 "%d rows, %d steps" % (len(t), summary["steps"]))
    err_x = np.max(np.abs(col("x_disk") - (X0 + U * t)))
    err_y = np.max(np.abs(col("y_disk") - Y0))
    err_v = np.max(np.hypot(col("vx_disk") - U, col("vy_disk")))
    err_vol = np.max(np.abs(col("volume_ratio_disk") - 1.0))
    force = np.max(np.hypot(col("fx_disk"), col("fy_disk")))
    checks.check("centroid x = x0 + U t (tol %g R)" % TIGHT, err_x <= TIGHT * R,
                 "max error %.3e m" % err_x)
    checks.check("centroid y = y0 (tol %g R)" % TIGHT, err_y <= TIGHT * R, "max error %.3e m" % err_y)
    checks.check("mean velocity = U (tol %g U)" % TIGHT, err_v <= TIGHT * U, "max |v - U| %.3e" % err_v)
    checks.check("volume ratio 1 (tol %g)" % VOLUME_TOL, err_vol <= VOLUME_TOL, "max %.3e" % err_vol)
    checks.check("fluid force 0 (tol %g rho U^2 R = %g N/m)" % (TIGHT, TIGHT * RHO * U**2 * R),
                 force <= TIGHT * RHO * U**2 * R, "max |F| %.3e N/m" % force)
    worst_u, worst_f, nout = 0.0, 0.0, 0
    for step in output_steps("uniform"):
        s = pr.read_solid_fields("uniform", "disk", step)
        rigid = np.column_stack([np.full(len(s["xy"]), U * s["time"]), np.zeros(len(s["xy"]))])
        worst_u = max(worst_u, float(np.max(np.linalg.norm(s["displacement"] - rigid, axis=1))))
        f = pr.read_fields("uniform", step)
        worst_f = max(worst_f, float(np.max(np.hypot(f["velocity"][:, 0] - U, f["velocity"][:, 1]))))
        nout += 1
    checks.check("results.h5: max over the solid |u - U t e_x| (tol %g R), %d output steps"
                 % (TIGHT, nout), nout > 0 and worst_u <= TIGHT * R, "%.3e m" % worst_u)
    checks.check("results.h5: max over the fluid |v - U e_x| (tol %g U)" % TIGHT,
                 nout > 0 and worst_f <= TIGHT * U, "%.3e m/s" % worst_f)


def output_steps(out):
    """Step numbers stored in results.h5 of folder out."""
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        return [int(name) for name in sorted(f["steps"])]


def polygon_area():
    """Area of the disk's contour polygon, (CONTOUR/2) R^2 sin(2 pi/CONTOUR) [m^2]."""
    return 0.5 * CONTOUR * R**2 * math.sin(2.0 * math.pi / CONTOUR)


def stress_error(out):
    """Max over the elements of |sigma - (-p(y_e) I)| / (rho g R), p = rho g (H - y)."""
    s = pr.read_solid_fields(out, "disk")
    xy = s["xy"] + s["displacement"]
    y_e = xy[s["conn"]].mean(axis=1)[:, 1]
    p = RHO * G * (H_BOX - y_e)
    err = np.max(np.abs(np.column_stack([s["stress"][:, 0] + p, s["stress"][:, 1] + p,
                                         s["stress"][:, 2]])))
    return err / (RHO * G * R)


def hydrostatic_compressible(checks):
    """Compressible disk under hydrostatic pressure: buoyancy, area change, stress."""
    summary, wall = pr.run_deck(pr.repo_path(HYDRO_DECK), "hydro")
    head, rows = pr.load_history("hydro")
    fy = pr.history_column(head, rows, "fy_disk")[-1]
    yc = pr.history_column(head, rows, "y_disk")[-1]
    ratio = pr.history_column(head, rows, "volume_ratio_disk")[-1]
    print("hydrostatic, nu = 0.3: %d unknowns, %.1f s" % (summary["dofs"], wall))
    buoyancy = RHO * G * polygon_area()
    checks.check("fluid force = buoyancy rho g A_h = %.8f N/m (rtol %g)" % (buoyancy, BUOYANCY_RTOL),
                 abs(fy / buoyancy - 1.0) <= BUOYANCY_RTOL, "fy %.8f, rel. error %.2e"
                 % (fy, abs(fy / buoyancy - 1.0)))
    lam = E_HYDRO * NU_HYDRO / ((1 + NU_HYDRO) * (1 - 2 * NU_HYDRO))
    bulk = lam + E_HYDRO / (2 * (1 + NU_HYDRO))
    expected = -RHO * G * (H_BOX - yc) / bulk
    checks.check("area change = -p(centroid)/K = %.5e (K = lambda + mu = %.6g Pa, rtol %g)"
                 % (expected, bulk, AREA_RTOL), abs((ratio - 1.0) / expected - 1.0) <= AREA_RTOL,
                 "measured %.5e" % (ratio - 1.0))
    err = stress_error("hydro")
    checks.check("element stress = -rho g (H - y_e) I (tol %g rho g R)" % STRESS_TOL,
                 err <= STRESS_TOL, "max error %.3e rho g R" % err)


def hydrostatic_incompressible(checks):
    """Incompressible disk under hydrostatic pressure: stays exactly in place."""
    deck = pr.derive_deck(HYDRO_DECK, "hydro_inc.dat", replace=[
        ("E=1.0e6, NU=0.3,", "E=%g, FORMULATION=INCOMPRESSIBLE," % E_INCOMPRESSIBLE),
        ("DT=0.1, END=0.5,", "DT=0.5, END=2.5,")])
    summary, wall = pr.run_deck(deck, "hydro_inc")
    head, rows = pr.load_history("hydro_inc")
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    print("hydrostatic, incompressible: %d unknowns, %.1f s" % (summary["dofs"], wall))
    drift = np.max(np.hypot(col("x_disk") - 2.0, col("y_disk") - 2.0))
    checks.check("centroid stays at (2, 2) (tol %g R)" % DRIFT_TOL, drift <= DRIFT_TOL * R,
                 "max drift %.3e m" % drift)
    err_vol = np.max(np.abs(col("volume_ratio_disk") - 1.0))
    checks.check("volume ratio 1 (tol %g)" % VOLUME_TOL, err_vol <= VOLUME_TOL, "%.3e" % err_vol)
    f = pr.read_fields("hydro_inc")
    vmax = float(np.max(np.abs(f["velocity"])))
    scale = RHO * G * R**2 / 1.0
    checks.check("fluid at rest (tol %g rho g R^2/mu)" % REST_TOL, vmax <= REST_TOL * scale,
                 "max |v| %.3e m/s" % vmax)
    perr = float(np.max(np.abs(f["pressure"] - RHO * G * (H_BOX - f["xy"][:, 1]))))
    checks.check("fluid p = rho g (H - y) (tol %g rho g R)" % TIGHT, perr <= TIGHT * RHO * G * R,
                 "max error %.3e Pa" % perr)
    err = stress_error("hydro_inc")
    checks.check("element stress = -rho g (H - y_e) I (tol %g rho g R)" % STRESS_TOL,
                 err <= STRESS_TOL, "max error %.3e rho g R" % err)


def main():
    checks = pr.Checks()
    uniform_flow(checks)
    hydrostatic_compressible(checks)
    hydrostatic_incompressible(checks)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
