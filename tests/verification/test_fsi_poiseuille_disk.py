#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Neutrally buoyant disk in planar Poiseuille flow (Stokes): steady speed and force-free reference.

FSI deck: inputs/examples/fsi_poiseuille_disk.dat (channel H = 1, centreline velocity 1, mu = 1,
rho = 1, disk R = 0.1 released at rest at (1.7, 0.5), 12 steps of 0.05).
Reference (computed here, cheaply): in Stokes flow the drag on a rigid disk held at x = 2 on the
centreline with prescribed speed V is linear in V, F(V) = F(0) + V (F(1) - F(0)) (two fluid-only
steady Stokes runs: *CIRCLE with *VELOCITY, PROFILE=UNIFORM, VX=V, same mesh size, *REFINE at the
FSI interface spacing); the free disk moves at V* = F(0) / (F(0) - F(1)), below the centreline
velocity (no rotation at the centreline by symmetry).
Pass, centreline run: the speed is steady (change over the last 4 steps <= 1e-3); the final speed
is within 0.5 % of V*; V* < 1; |y - 0.5| <= 1e-3 R.
Off-centre run (released at y = 0.35): no force-free reference with rotation can be built from
fluid-only decks (a *VELOCITY cannot prescribe a rotation); checked: steady (as above), speed
between 0 and the undisturbed fluid velocity u(y) = 4 y (1 - y) at the centroid, lateral speed
bounded: |vy| <= 1 % of vx over the last 4 steps. Stokes reversibility predicts vy = 0 for a rigid
disk (a deformable one drifts towards the centreline); pakfsi gives a steady drift of about
-2.4e-3 (0.27 % of vx) TOWARDS THE WALL, cause not isolated (particle inertia, St = rho gamma R^2
/ mu ~ 0.03, or the field transfer of each remesh): printed, reported, bounded only. Run for 8
steps (END = 0.4). The non-rotating force-free speed at y = 0.35 is printed for information.
Run time: about 30 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_poiseuille_disk.dat"
SOLID_CARD = "*SOLID, NAME=disk, MATERIAL=NEOHOOKE, DENSITY=1.0, E=1000.0, NU=0.3"
DISK_CARD = "*DISK, SOLID=disk, CX=1.7, CY=0.5, R=0.1, CONTOUR=48, LAYERS=3"
TIME_CARD = "*TRANSIENT, DT=0.05, END=0.6, OUTPUT_EVERY=12"
R, CONTOUR, X_REF = 0.1, 48, 2.0
Y_OFF = 0.35
STEADY_TOL = 1e-3          # |change of vx over the last 4 steps| / centreline velocity
SPEED_RTOL = 5e-3
Y_TOL_CENTRE = 1e-3        # fraction of R
LATERAL_TOL = 1e-2         # |vy| / vx off the centreline
END_OFF = "END=0.4"        # shorter off-centre run


def reference_drag(cy, speed):
    """x-force on a rigid disk at (X_REF, cy) moving at `speed` (steady Stokes, fluid only)."""
    tag = "ref_%g_%g" % (cy, speed)
    h = 2.0 * np.pi * R / (CONTOUR // 2)
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        (SOLID_CARD, "*CIRCLE, PART=cylinder, CX=%g, CY=%g, R=%g" % (X_REF, cy, R)),
        (DISK_CARD, "*REFINE, PART=cylinder, SIZE=%.10g, DISTANCE=0, GROWTH=0.2" % h),
        (TIME_CARD, "*STEADY")], append=[
        "*VELOCITY, PART=cylinder, PROFILE=UNIFORM, VX=%g" % speed,
        "*FORCE, NAME=cyl, PARTS=cylinder"])
    summary, _ = pr.run_deck(deck, tag)
    return summary["forces"]["cyl"][0]


def force_free_speed(cy):
    """Speed at which the non-rotating disk at height cy feels no drag."""
    f0, f1 = reference_drag(cy, 0.0), reference_drag(cy, 1.0)
    return f0 / (f0 - f1), f0, f1


def run_fsi(cy, tag, end=None):
    """FSI run with the disk released at height cy (end: replacement of END=0.6); returns
    (history column function, dofs)."""
    time_card = TIME_CARD if end is None else TIME_CARD.replace("END=0.6", end)
    deck = pr.derive_deck(DECK, tag + ".dat", replace=[
        (DISK_CARD, DISK_CARD.replace("CY=0.5", "CY=%g" % cy)), (TIME_CARD, time_card)])
    summary, wall = pr.run_deck(deck, tag)
    head, rows = pr.load_history(tag)
    print("%s: %d unknowns, %d steps, %.1f s" % (tag, summary["dofs"], summary["steps"], wall))
    return (lambda name: pr.history_column(head, rows, name)), summary["dofs"]


def check_steady(checks, col, tag):
    """Speed steady over the last 4 steps; returns the final speed."""
    vx = col("vx_disk")
    change = float(np.max(vx[-4:]) - np.min(vx[-4:]))
    checks.check("%s: steady speed (change over the last 4 steps <= %g)" % (tag, STEADY_TOL),
                 change <= STEADY_TOL, "vx %s, change %.2e" %
                 (" ".join("%.5f" % v for v in vx), change))
    return float(vx[-1])


def main():
    checks = pr.Checks()
    v_star, f0, f1 = force_free_speed(0.5)
    print("force-free reference at (%g, 0.5): F(0) = %.6f, F(1) = %.6f N/m -> V* = %.6f"
          % (X_REF, f0, f1, v_star))
    col, _ = run_fsi(0.5, "centre")
    v = check_steady(checks, col, "centreline")
    checks.check("centreline: speed = force-free speed V* = %.5f (rtol %g)" % (v_star, SPEED_RTOL),
                 abs(v / v_star - 1.0) <= SPEED_RTOL, "%.5f, relative difference %.2e"
                 % (v, v / v_star - 1.0))
    checks.check("centreline: V* below the centreline fluid velocity 1", 0.0 < v_star < 1.0,
                 "%.5f" % v_star)
    dy = float(np.max(np.abs(col("y_disk") - 0.5)))
    checks.check("centreline: stays on the centreline (tol %g R)" % Y_TOL_CENTRE,
                 dy <= Y_TOL_CENTRE * R, "max |y - 0.5| %.2e m" % dy)
    col, _ = run_fsi(Y_OFF, "offcentre", END_OFF)
    v = check_steady(checks, col, "off-centre")
    y_end = float(col("y_disk")[-1])
    u_fluid = 4.0 * y_end * (1.0 - y_end)
    checks.check("off-centre: 0 < speed < u(y_c) = %.5f" % u_fluid, 0.0 < v < u_fluid, "%.5f" % v)
    lateral = float(np.max(np.abs(col("vy_disk")[-4:] / col("vx_disk")[-4:])))
    checks.check("off-centre: lateral speed bounded, |vy| <= %g vx (Stokes, rigid: 0)"
                 % LATERAL_TOL, lateral <= LATERAL_TOL, "vy %s; max |vy|/vx %.2e"
                 % (" ".join("%.2e" % v for v in col("vy_disk")), lateral))
    v_nr, _, _ = force_free_speed(Y_OFF)
    print("   information: non-rotating force-free speed at y = %g: %.5f; FSI (free to rotate) "
          "%.5f (difference %.2e)" % (Y_OFF, v_nr, v, v / v_nr - 1.0))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
