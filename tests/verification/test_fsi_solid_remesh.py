#!/usr/bin/python3
# pakfsi-test: timeout=240
"""FSI with a remeshed cell (*SOLID REZONE_MODE=REMESH) against the same run on its fixed mesh.

Deck: inputs/ctc_capillary.dat, the default scene (D = 10 um, E = 100 Pa, incompressible
Kelvin-Voigt cell, 64 contour nodes, 10 cmH2O), run (a) as built (REZONE = 0) and (b) with
REZONE = 1.5 REZONE_MODE=REMESH: the cell gets a new mesh whenever its longest contour segment
exceeds 1.5 times the mean or the mean 1.25 times the built spacing (about every 6 steps once it
enters the taper; its contour grows from 33 to about 53 nodes).
References:
 - exact incompressibility: the volume ratio is 1 up to Newton's tolerance in (a); a remesh
   keeps it (the redistributed contour is offset to the old polygon's volume and the reference
   stretches have det 1), so |volume_ratio - 1| <= 1e-6 at every step of (b);
 - the fixed-mesh run (a), where that mesh is still good (this scene needs no rezoning): the
   passage time within 1 % (measured 0.0006 %) and the deformation index (L - W)/(L + W) within
   0.01 absolute of (a) (measured 0.0086) at (a)'s step times ((b) interpolated: its steps are
   smaller, MAX_MOVE follows its finer contour);
 - restart: (b) stopped with --steps after its first remesh and continued with --restart ends
   with the history of the uninterrupted run (rtol 1e-9: the checkpoint holds the new mesh, its
   reference stretches and x_mat);
 - results.h5: each output step's solid group names the mesh its fields live on
   (solid_cell_m<kkk> after the k-th remesh, as many as summary.json's remeshes), its
   displacement has that mesh's node count, and the deformed meshes enclose the volume of the
   built one within 1e-6 (axisymmetric polygon volume of the boundary).
Run time: about 25 s (four runs of 6-7 s).
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_capillary.dat"
REMESH = ["--set", "REZONE=1.5", "--set", "REZONE_MODE=REMESH"]
VOLUME_TOL = 1e-6
PASSAGE_RTOL = 0.01
DEFORMATION_ATOL = 0.01
RESTART_RTOL = 1e-9
MIN_REMESHES = 3


def boundary_volume(xy, conn):
    """Volume of revolution (y = r) of a quad mesh: sum of its elements' 2 pi int r dA."""
    vol = 0.0
    for quad in conn:
        pts = xy[quad]
        for i in range(4):
            x1, y1 = pts[i]
            x2, y2 = pts[(i + 1) % 4]
            vol += (x1 * y2 - x2 * y1) * (y1 + y2) / 6.0
    return 2.0 * math.pi * vol


def check_results_meshes(checks, out, remeshes):
    """Mesh names, node counts and enclosed volumes of every output step of results.h5."""
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        built = f["meshes"]["solid_cell"]
        vol_built = boundary_volume(built["coordinates"][:], built["connectivity"][:])
        names, worst_vol, shapes_ok = set(), 0.0, True
        for step in sorted(f["steps"]):
            grp = f["steps"][step]["solid_cell"]
            name = grp.attrs["mesh"]
            name = name.decode() if isinstance(name, bytes) else str(name)
            names.add(name)
            mesh = f["meshes"][name]
            xy = mesh["coordinates"][:]
            u = grp["displacement"][:, :2]
            shapes_ok = shapes_ok and u.shape == xy.shape
            if u.shape == xy.shape:
                vol = boundary_volume(xy + u, mesh["connectivity"][:])
                worst_vol = max(worst_vol, abs(vol / vol_built - 1.0))
        last = name
    checks.check("each step's solid group names its mesh; displacements match its nodes",
                 shapes_ok and last == "solid_cell_m%03d" % remeshes,
                 "%d meshes used, last %s, summary remeshes %d" % (len(names), last, remeshes))
    checks.check("deformed meshes in results.h5 enclose the built volume within %g" % VOLUME_TOL,
                 worst_vol <= VOLUME_TOL, "worst |V/V0 - 1| = %.2e" % worst_vol)


def check_restart(checks, header, rows, first_remesh_step):
    """Stop after the first remesh, continue with --restart, compare with the full run."""
    stop = first_remesh_step + 2
    pr.run_pakfsi([pr.repo_path(DECK), "--out", "split", "--quiet", "--steps", stop] + REMESH)
    pr.run_pakfsi([pr.repo_path(DECK), "--out", "split", "--quiet", "--restart"] + REMESH)
    h2, r2 = pr.load_history("split")
    same_shape = h2 == header and r2.shape == rows.shape
    worst = 0.0
    if same_shape:
        scale = np.maximum(np.max(np.abs(rows), axis=0), 1e-300)
        worst = float(np.max(np.abs(r2 - rows) / scale))
    checks.check("restart after the remesh of step %d (stopped at %d) ends with the straight "
                 "run's history (rtol %g)" % (first_remesh_step, stop, RESTART_RTOL),
                 same_shape and worst <= RESTART_RTOL,
                 "%d rows vs %d, worst relative difference %.2e" % (len(r2), len(rows), worst))


def main():
    checks = pr.Checks()
    base, _ = pr.run_deck(pr.repo_path(DECK), "fixed")
    proc, _ = pr.run_pakfsi([pr.repo_path(DECK), "--out", "remesh", "--quiet"] + REMESH)
    remesh = pr.load_summary("remesh")
    steps = [int(line.split()[1]) for line in proc.stderr.splitlines()
             if line.startswith("step ") and " remeshed (mesh " in line]
    n = remesh["solids"]["cell"]["remeshes"]
    checks.check("the cell is remeshed at least %d times, each reported" % MIN_REMESHES,
                 n >= MIN_REMESHES and len(steps) == n,
                 "%d remeshes (summary), %d messages, at steps %s" % (n, len(steps), steps))
    hb, rb = pr.load_history("fixed")
    hr, rr = pr.load_history("remesh")
    vol = pr.history_column(hr, rr, "volume_ratio_cell")
    checks.check("volume ratio within %g of 1 at every step" % VOLUME_TOL,
                 float(np.max(np.abs(vol - 1.0))) <= VOLUME_TOL,
                 "worst |ratio - 1| = %.2e (fixed mesh: %.2e)"
                 % (np.max(np.abs(vol - 1.0)),
                    np.max(np.abs(pr.history_column(hb, rb, "volume_ratio_cell") - 1.0))))
    tp_fixed = base["solids"]["cell"].get("passage_time")
    tp_remesh = remesh["solids"]["cell"].get("passage_time")
    ok = tp_fixed is not None and tp_remesh is not None
    checks.check("both pass; passage time within %g %% of the fixed-mesh run" % (100 * PASSAGE_RTOL),
                 ok and abs(tp_remesh / tp_fixed - 1.0) <= PASSAGE_RTOL,
                 "fixed %s s, remeshed %s s" % (tp_fixed, tp_remesh))
    # The step sizes differ (MAX_MOVE follows the contour spacing): compare at the fixed run's
    # times, the remeshed run interpolated linearly between its steps.
    t_fixed = pr.history_column(hb, rb, "time")
    t_remesh = pr.history_column(hr, rr, "time")
    inside = t_fixed <= t_remesh[-1]
    dev = np.abs(np.interp(t_fixed[inside], t_remesh, pr.history_column(hr, rr, "deformation_cell"))
                 - pr.history_column(hb, rb, "deformation_cell")[inside])
    checks.check("deformation index within %g of the fixed-mesh run at its step times"
                 % DEFORMATION_ATOL, float(np.max(dev)) <= DEFORMATION_ATOL,
                 "worst difference %.4f over %d times (%d and %d steps)"
                 % (np.max(dev), np.count_nonzero(inside), len(rb), len(rr)))
    check_results_meshes(checks, "remesh", n)
    if steps:
        check_restart(checks, hr, rr, steps[0])
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
