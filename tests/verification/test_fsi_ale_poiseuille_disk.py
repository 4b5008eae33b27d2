#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Remesh on demand (ALE between remeshes): neutrally buoyant disk in planar Poiseuille flow.

Same case, reference and tolerance as tests/verification/test_fsi_poiseuille_disk.py (Stokes,
channel H = 1, centreline velocity 1, disk R = 0.1 released at rest on the centreline, 12 steps
of 0.05 s), with *REMESH, STRATEGY=ON_DEMAND, MOVE_FRACTION=50: the disk moves ~6 local element
sizes per step, so the mesh quality (MIN_QUALITY 0.2, default) decides when to remesh. Between
remeshes the Stokes equations carry the ALE term -rho (w . grad) v. Measured: at this Reynolds
number (rho U R / mu = 0.1) the term is too small to show in the speed (with w forced to 0 the
final speed changes by 5e-6 relative), so this test checks the mesh motion, the criterion and the
coupling on a moving mesh, not the ALE term itself: that is tests/pak_f77 (test_flu4q_patch and
test_flu4q_tangent with w /= 0).
Reference: the force-free speed V* = F(0) / (F(0) - F(1)) of a rigid disk held on the centreline
(two steady fluid-only Stokes solves, test_fsi_poiseuille_disk.reference_drag).
Pass: steady speed (change over the last 4 steps <= 1e-3); final speed within 0.5 % of V*;
|y - 0.5| <= 1e-3 R; fewer remeshes than steps (remesh_count < 12, at least 2).
Run time: about 20 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402
import test_fsi_poiseuille_disk as ref  # noqa: E402

REMESH_CARD = "*REMESH, STRATEGY=ON_DEMAND, MOVE_FRACTION=50"


def main():
    checks = pr.Checks()
    v_star, f0, f1 = ref.force_free_speed(0.5)
    print("force-free reference at (%g, 0.5): F(0) = %.6f, F(1) = %.6f N/m -> V* = %.6f"
          % (ref.X_REF, f0, f1, v_star))
    deck = pr.derive_deck(ref.DECK, "ale.dat", append=[REMESH_CARD])
    summary, wall = pr.run_deck(deck, "ale")
    head, rows = pr.load_history("ale")
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    nsteps = len(col("time"))
    print("ON_DEMAND: %d unknowns, %d steps, %d remeshes (%s), %.1f s"
          % (summary["dofs"], nsteps, summary["remesh_count"],
             "".join("%d" % r for r in col("remeshed")), wall))
    v = ref.check_steady(checks, col, "ON_DEMAND")
    checks.check("ON_DEMAND: speed = force-free speed V* = %.5f (rtol %g)" % (v_star, ref.SPEED_RTOL),
                 abs(v / v_star - 1.0) <= ref.SPEED_RTOL, "%.5f, relative difference %.2e"
                 % (v, v / v_star - 1.0))
    dy = float(np.max(np.abs(col("y_disk") - 0.5)))
    checks.check("ON_DEMAND: stays on the centreline (tol %g R)" % ref.Y_TOL_CENTRE,
                 dy <= ref.Y_TOL_CENTRE * ref.R, "max |y - 0.5| %.2e m" % dy)
    count = summary["remesh_count"]
    checks.check("2 <= remesh_count < steps = %d" % nsteps, 2 <= count < nsteps, "%d" % count)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
