#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Remesh on demand (ALE between remeshes): interface patch, GCL-type uniform-flow check, restart.

Deck: inputs/examples/fsi_disk_uniform.dat (slip channel, uniform flow U = 1, neutrally buoyant
disk R = 0.5 starting with U; 20 steps of 0.05 s) with *REMESH, STRATEGY=ON_DEMAND,
MOVE_FRACTION=3 and fields written every step.
1. Exact (as for EVERY_STEP, tests/verification/test_fsi_patch.py): rigid translation with U, no
   deformation, no relative flow. Centroid x0 + U t, y0 (tol 1e-8 R); mean velocity U (tol 1e-8
   U); volume ratio 1 (tol 1e-10); fluid force 0 (tol 1e-8 rho U^2 R).
2. Fewer remeshes than steps: 2 <= remesh_count < steps (the criterion trips, and not always),
   remesh_count = the sum of history.csv's `remeshed` column, row 1 remeshed.
3. GCL-type check: on every step without a remesh the fluid mesh has moved non-rigidly (the
   interior nodes' displacement varies: max - min of |dx| over the interior nodes >= 0.2 U dt, so
   the mesh velocity w is non-uniform) and the fluid stays uniform: max |v - U e_x| <= 1e-8 U
   over all fluid nodes of every step (results.h5), the ALE terms rho grad v . w vanishing only
   because grad v = 0 is preserved.
4. Restart: the run stopped after 7 steps (--steps 7) and continued with --restart gives the
   uninterrupted run's history (every column, rtol 1e-12 of the column's scale) and remesh_count.
Run time: about 30 s.
"""
import os
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_disk_uniform.dat"
TIME_CARD = "*TRANSIENT, DT=0.05, END=1.0, OUTPUT_EVERY=5"
REMESH_CARD = "*REMESH, STRATEGY=ON_DEMAND, MOVE_FRACTION=3"
U, X0, Y0, R, RHO, DT = 1.0, 3.0, 2.0, 0.5, 1.0, 0.05
TIGHT = 1e-8
VOLUME_TOL = 1e-10
NONRIGID_MIN = 0.2          # fraction of U dt: spread of the interior nodes' step displacement
RESTART_RTOL = 1e-12
STOP_AFTER = 7


def make_deck():
    """The ON_DEMAND deck, fields every step."""
    return pr.derive_deck(DECK, "ale.dat", replace=[
        (TIME_CARD, TIME_CARD.replace("OUTPUT_EVERY=5", "OUTPUT_EVERY=1"))], append=[REMESH_CARD])


def rigid_translation(checks, summary, head, rows):
    """Checks 1 and 2 from history.csv and summary.json."""
    col = lambda name: pr.history_column(head, rows, name)   # noqa: E731
    t = col("time")
    err_x = np.max(np.abs(col("x_disk") - (X0 + U * t)))
    err_y = np.max(np.abs(col("y_disk") - Y0))
    err_v = np.max(np.hypot(col("vx_disk") - U, col("vy_disk")))
    err_vol = np.max(np.abs(col("volume_ratio_disk") - 1.0))
    force = np.max(np.hypot(col("fx_disk"), col("fy_disk")))
    checks.check("centroid x = x0 + U t (tol %g R)" % TIGHT, err_x <= TIGHT * R, "%.3e m" % err_x)
    checks.check("centroid y = y0 (tol %g R)" % TIGHT, err_y <= TIGHT * R, "%.3e m" % err_y)
    checks.check("mean velocity = U (tol %g U)" % TIGHT, err_v <= TIGHT * U, "%.3e m/s" % err_v)
    checks.check("volume ratio 1 (tol %g)" % VOLUME_TOL, err_vol <= VOLUME_TOL, "%.3e" % err_vol)
    checks.check("fluid force 0 (tol %g rho U^2 R)" % TIGHT, force <= TIGHT * RHO * U**2 * R,
                 "%.3e N/m" % force)
    remeshed = col("remeshed")
    count = summary["remesh_count"]
    checks.check("2 <= remesh_count < steps = %d" % len(t), 2 <= count < len(t),
                 "remesh_count %d, remeshed per step %s" % (count, "".join("%d" % r for r in remeshed)))
    checks.check("remesh_count = sum of history's remeshed, step 1 remeshed",
                 count == int(round(remeshed.sum())) and remeshed[0] == 1.0,
                 "sum %g" % remeshed.sum())
    return remeshed


def moving_mesh_uniform_flow(checks, remeshed):
    """Check 3 from results.h5: non-rigid mesh motion between remeshes, uniform flow kept."""
    worst_v, spread_min, moved_steps = 0.0, np.inf, 0
    with h5py.File("ale/results.h5", "r") as f:
        names = sorted(f["steps"])
    previous = None
    for name in names:
        fields = pr.read_fields("ale", int(name))
        worst_v = max(worst_v, float(np.max(np.hypot(fields["velocity"][:, 0] - U,
                                                     fields["velocity"][:, 1]))))
        step = fields["step"]
        if previous is not None and remeshed[step - 1] == 0.0:
            interior = fields["marker"] == 0
            disp = np.linalg.norm(fields["xy"][interior] - previous["xy"][interior], axis=1)
            spread_min = min(spread_min, float(disp.max() - disp.min()))
            moved_steps += 1
        previous = fields
    checks.check("steps without a remesh: interior displacement spread >= %g U dt (w non-uniform)"
                 % NONRIGID_MIN, moved_steps > 0 and spread_min >= NONRIGID_MIN * U * DT,
                 "%d moved steps, smallest spread %.3e m (U dt = %g m)" % (moved_steps, spread_min,
                                                                           U * DT))
    checks.check("fluid uniform on the moving mesh: max |v - U e_x| (tol %g U), %d steps"
                 % (TIGHT, len(names)), worst_v <= TIGHT * U, "%.3e m/s" % worst_v)


def restart(checks, deck, head, rows, count):
    """Check 4: stop after STOP_AFTER steps, restart, compare with the uninterrupted run."""
    pr.run_deck(deck, "split", extra=["--steps", str(STOP_AFTER)])
    summary, _ = pr.run_deck(deck, "split", extra=["--restart"])
    head2, rows2 = pr.load_history("split")
    same_shape = head2 == head and rows2.shape == rows.shape
    worst = np.inf
    if same_shape:
        scale = np.maximum(np.max(np.abs(rows), axis=0), 1e-300)
        worst = float(np.max(np.abs(rows2 - rows) / scale))
    checks.check("restart after step %d: history = uninterrupted run (rtol %g of column scale)"
                 % (STOP_AFTER, RESTART_RTOL), same_shape and worst <= RESTART_RTOL,
                 "shape %s vs %s, worst relative difference %.3e" % (rows2.shape, rows.shape, worst))
    checks.check("restart: same remesh_count", summary["remesh_count"] == count,
                 "%d vs %d" % (summary["remesh_count"], count))


def main():
    checks = pr.Checks()
    deck = make_deck()
    summary, wall = pr.run_deck(deck, "ale")
    head, rows = pr.load_history("ale")
    print("ON_DEMAND uniform flow: %d steps, %d remeshes, %d unknowns, %.1f s"
          % (summary["steps"], summary["remesh_count"], summary["dofs"], wall))
    remeshed = rigid_translation(checks, summary, head, rows)
    moving_mesh_uniform_flow(checks, remeshed)
    restart(checks, deck, head, rows, summary["remesh_count"])
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
