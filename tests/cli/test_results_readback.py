#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Output files of a short transient run read back (docs/outputs.md): deck
inputs/examples/channel_ramp.dat (channel [0,2] x [0,0.5], parabolic inflow of peak U = 1 m/s
ramped by r(t) = (1 - cos(pi t / T)) / 2, T = 1 s; DT = 0.1 s, END = 0.6 s, OUTPUT_EVERY = 2).

Checks (reference, tolerance):
  - exit 0; stderr holds the progress lines "step k/6" for k = 1..6 (exact);
  - results.h5 (h5py): /meshes/<mesh>/coordinates (n,2), connectivity (ne,4) 0-based within
    [0, n); /steps/ are exactly the output steps 2, 4, 6 (every 2nd step and the last), each with
    attrs step = k and time = k * DT (relative 1e-12); fluid/velocity (n,3) with z = 0,
    fluid/pressure (n,); no NaN/Inf anywhere;
  - results.xdmf parses (xml.etree), has one temporal child per output step whose Time equals
    the step's time attribute, and every DataItem "results.h5:/path" exists in results.h5 with
    the stated Dimensions;
  - history.csv: one row per step (6), step = 1..6, time strictly increasing and = k * DT
    (relative 1e-12), no NaN;
  - inlet flux: what is exact. The nodal inlet velocities are the prescribed values
    r(t) 4 U s (1 - s), and pakfsi integrates v.n exactly for the piecewise-linear trace, i.e.
    by the trapezoid rule over the inlet nodes. So flux_inlet(t) = -r(t) Q_h exactly (relative
    1e-8), with Q_h the trapezoid sum of 4 U s (1 - s) over the inlet node coordinates of
    results.h5. Q_h is not the exact 2 U H / 3: for a parabola the trapezoid rule errs by
    (2 U / (3 H^2)) sum h_i^3 (printed, not asserted);
  - mass balance: flux_outlet = -flux_inlet (relative 1e-8): with no pressure constraint the
    continuity equations summed over all nodes give exactly the boundary integral of v.n
    (the PSPG term carries grad q = 0); the walls are no-slip (flux 0).
Run time: about 1 s.
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "verification"))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/channel_ramp.dat"
DT, NSTEPS, OUTPUT_EVERY = 0.1, 6, 2          # as in the deck [s], [-], [-]
U_PEAK, H, RAMP_T = 1.0, 0.5, 1.0             # inflow peak [m/s], channel height [m], ramp [s]
TIME_RTOL = 1e-12
FLUX_RTOL = 1e-8
INLET_X = 0.0                                 # the inlet lies on x = 0 [m]
COORD_ATOL = 1e-12                            # [m]


def ramp(t):
    """Ramp factor (1 - cos(pi t / T)) / 2 for t < T, else 1."""
    return 0.5 * (1.0 - math.cos(math.pi * t / RAMP_T)) if t < RAMP_T else 1.0


def trapezoid_inlet_flux(xy):
    """Trapezoid sum of the full inflow profile 4 U s (1 - s) over the inlet nodes; and sum h^3."""
    y = np.sort(xy[np.abs(xy[:, 0] - INLET_X) <= COORD_ATOL, 1])
    s = y / H
    v = 4.0 * U_PEAK * s * (1.0 - s)
    h = np.diff(y)
    return float(np.sum(0.5 * h * (v[1:] + v[:-1]))), float(np.sum(h ** 3)), y.size


def check_h5(checks, out):
    """Structure of results.h5; returns {step: time} and the inlet nodes' coordinates."""
    times = {}
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        meshes = list(f["meshes"])
        checks.check("one mesh in /meshes", len(meshes) == 1, str(meshes))
        mesh = f["meshes"][meshes[0]]
        xy, conn = mesh["coordinates"][:], mesh["connectivity"][:]
        n = xy.shape[0]
        checks.check("coordinates (n,2), connectivity (ne,4) 0-based in [0,n)",
                     xy.shape == (n, 2) and conn.ndim == 2 and conn.shape[1] == 4
                     and conn.min() == 0 and conn.max() < n,
                     "coordinates %s, connectivity %s, range [%d, %d]"
                     % (xy.shape, conn.shape, conn.min(), conn.max()))
        steps = sorted(f["steps"])
        wanted = ["%06d" % k for k in range(1, NSTEPS + 1)
                  if k % OUTPUT_EVERY == 0 or k == NSTEPS]
        checks.check("output steps %s" % wanted, steps == wanted, "found %s" % steps)
        for name in steps:
            grp = f["steps"][name]
            k, t = int(grp.attrs["step"]), float(grp.attrs["time"])
            times[name] = t
            checks.check("step %s: attrs step = %d, time = %d * dt = %.6g" % (name, int(name),
                                                                               int(name),
                                                                               int(name) * DT),
                         k == int(name) and abs(t - k * DT) <= TIME_RTOL * k * DT,
                         "step %d, time %.17g" % (k, t))
            vel, pre = grp["fluid"]["velocity"][:], grp["fluid"]["pressure"][:]
            checks.check("step %s: velocity (n,3) with z = 0, pressure (n,), all finite" % name,
                         vel.shape == (n, 3) and pre.shape == (n,) and not vel[:, 2].any()
                         and np.isfinite(vel).all() and np.isfinite(pre).all(),
                         "velocity %s, pressure %s" % (vel.shape, pre.shape))
        finite = all(np.isfinite(ds[()]).all() for ds in iter_datasets(f)
                     if ds.dtype.kind == "f")
        checks.check("no NaN/Inf in any float dataset", finite)
    return times, xy


def iter_datasets(f):
    """All datasets of an open HDF5 file."""
    found = []
    f.visititems(lambda _, obj: found.append(obj) if isinstance(obj, h5py.Dataset) else None)
    return found


def check_xdmf(checks, out, times):
    """results.xdmf parses; its times match the steps; every HDF path exists with its shape."""
    try:
        tree = ET.parse(os.path.join(out, "results.xdmf"))
    except (ET.ParseError, OSError) as err:
        checks.check("results.xdmf parses", False, str(err))
        return
    checks.check("results.xdmf parses", True)
    temporal = tree.getroot().find("Domain/Grid")
    children = temporal.findall("Grid") if temporal is not None else []
    xdmf_times = [float(g.find("Time").get("Value")) for g in children]
    h5_times = [times[k] for k in sorted(times)]
    checks.check("temporal collection: one child per output step, Time = step time attribute",
                 temporal is not None and temporal.get("CollectionType") == "Temporal"
                 and xdmf_times == h5_times, "xdmf %s, h5 %s" % (xdmf_times, h5_times))
    bad, count = [], 0
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        for item in tree.getroot().iter("DataItem"):
            if item.get("Format") != "HDF":
                continue
            count += 1
            fname, _, path = item.text.strip().partition(":")
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            if fname != "results.h5" or path not in f or f[path].shape != dims:
                bad.append("%s (%s)" % (item.text.strip(), item.get("Dimensions")))
    checks.check("every HDF DataItem of results.xdmf exists with its Dimensions (%d items)"
                 % count, count > 0 and not bad, "bad: %s" % bad)


def check_history(checks, out, q_h):
    """history.csv rows, times and the inlet / outlet fluxes."""
    names, rows = pr.load_history(out)
    col = {name: i for i, name in enumerate(names)}
    checks.check("history.csv: %d rows, all finite" % NSTEPS,
                 rows.shape[0] == NSTEPS and np.isfinite(rows).all(), "shape %s" % (rows.shape,))
    if rows.shape[0] != NSTEPS:
        return
    step, time = rows[:, col["step"]], rows[:, col["time"]]
    k = np.arange(1, NSTEPS + 1)
    checks.check("history step = 1..6, time strictly increasing, time = k * dt (rel %g)"
                 % TIME_RTOL, np.array_equal(step, k) and np.all(np.diff(time) > 0)
                 and np.all(np.abs(time - k * DT) <= TIME_RTOL * k * DT), "time %s" % time)
    inlet, outlet = rows[:, col["flux_inlet"]], rows[:, col["flux_outlet"]]
    expected = np.array([-ramp(t) * q_h for t in time])
    err_in = np.max(np.abs(inlet / expected - 1.0))
    err_bal = np.max(np.abs(outlet / -inlet - 1.0))
    print("   t       ramp       flux_inlet             -ramp*Q_h              flux_outlet")
    for t, fi, fe, fo in zip(time, inlet, expected, outlet):
        print("   %.2f   %.6f   %.15e  %.15e  %.15e" % (t, ramp(t), fi, fe, fo))
    checks.check("inlet flux = -ramp(t) Q_h (rel %g)" % FLUX_RTOL, err_in <= FLUX_RTOL,
                 "max rel. diff %.3e" % err_in)
    checks.check("outlet flux = -inlet flux (rel %g)" % FLUX_RTOL, err_bal <= FLUX_RTOL,
                 "max rel. diff %.3e" % err_bal)


def main():
    checks = pr.Checks()
    proc, _ = pr.run_pakfsi([pr.repo_path(DECK), "--out", "out"])        # exit 0 required
    progress = ["step %d/%d" % (k, NSTEPS) for k in range(1, NSTEPS + 1)]
    lines = proc.stderr.splitlines()
    missing = [p for p in progress if not any(line.startswith(p + " ") for line in lines)]
    checks.check("stderr progress lines 'step k/6', k = 1..6", not missing,
                 "missing %s; stderr:\n%s" % (missing, proc.stderr) if missing else
                 "%d progress lines" % len(progress))
    times, xy = check_h5(checks, "out")
    check_xdmf(checks, "out", times)
    q_h, sum_h3, n_inlet = trapezoid_inlet_flux(xy)
    q_exact = 2.0 * U_PEAK * H / 3.0
    print("   inlet: %d nodes; Q_h (trapezoid over the nodes) = %.15e, exact 2UH/3 = %.15e,"
          " Q_h/Q - 1 = %.3e (trapezoid error -(2U/(3H^2)) sum h^3 / Q = %.3e)"
          % (n_inlet, q_h, q_exact, q_h / q_exact - 1.0,
             -(2.0 * U_PEAK / (3.0 * H ** 2)) * sum_h3 / q_exact))
    check_history(checks, "out", q_h)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
