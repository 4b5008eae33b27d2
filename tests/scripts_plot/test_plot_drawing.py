#!/usr/bin/python3
# pakfsi-test: timeout=120
"""scripts/pakfsi_results.py (the reader and drawing module of plot_fields / animate) on the
tiny FSI case of plot_test_kit.py: what is drawn is where the results put it.

Checks (reference: results.h5 read with plain h5py; tolerances):
  - Results.steps lists steps 1, 2, 3 with times 0.2, 0.4, 0.6 s (exact, as stored);
    read_history gives 3 rows whose time column equals those step times (relative 1e-15,
    history.csv holds 17 digits) and read_summary gives steps = 3, complete = true (exact);
  - the deformed disk of Results.solid_deformed equals x0 + u read independently (max abs
    difference <= 1e-12 x model size 4.5 m); the displacement is large (max |u| > 0.1 m, i.e.
    1e11 x the tolerance), so reference coordinates x0 would fail;
  - the solid outline drawn (segments of the thick LineCollection of draw_frame) is the set of
    outline edges of x0 + u, outline found independently by counting each element edge
    (same set of segments, coordinates within 1e-12 x 4.5 m); the outline is closed (every
    node on 2 outline edges);
  - the pressure field drawn: its colour limits are min / max of the pressure (relative 1e-15)
    and its triangles cover the fluid quads: the total triangle area equals the shoelace area
    of the quads (relative 1e-12), 2 triangles per quad;
  - --mirror data: the mirrored fluid mesh has n + (nodes off the axis y = 0) nodes and y
    ranges over [-max y, max y] (exact); the mirrored disk outline is closed too.
Run time: about 3 s.
"""

import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_test_kit as kit  # noqa: E402
import pakfsi_results as res  # noqa: E402

MODEL_SIZE = 4.5            # channel length [m]
COORD_ATOL = 1e-12 * MODEL_SIZE
MIN_DISPLACEMENT = 0.1      # [m]
CLIM_RTOL = 1e-15
AREA_RTOL = 1e-12
HISTORY_RTOL = 1e-15
STEP = 3


def quad_areas(xy, conn):
    """Shoelace areas of quads (ne,)."""
    x, y = xy[conn, 0], xy[conn, 1]
    return 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))


def triangle_areas(tri):
    """Areas of the triangles of a matplotlib Triangulation (nt,)."""
    x, y = tri.x[tri.triangles], tri.y[tri.triangles]
    return 0.5 * np.abs((x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0])
                        - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0]))


def segment_key(seg):
    """A drawn segment (2, 2) as an order-free key rounded to the coordinate tolerance."""
    a, b = (tuple(np.round(p / COORD_ATOL).astype(np.int64)) for p in seg)
    return (min(a, b), max(a, b))


def closed(segments):
    """Whether every end point of a set of segments is shared by exactly two of them."""
    count = {}
    for seg in segments:
        for p in segment_key(seg):
            count[p] = count.get(p, 0) + 1
    return bool(count) and all(n == 2 for n in count.values())


def results_reference(h5):
    """Reference coordinates x0 (n, 2) [m] of the disk, read with plain h5py."""
    import h5py
    with h5py.File(h5, "r") as f:
        return f["meshes"]["solid_" + kit.SOLID]["coordinates"][:]


def check_outline(checks, h5, artists, frame):
    """The drawn outline against x0 + u from plain h5py."""
    xy, conn, umax = kit.h5_solid_deformed(h5, kit.SOLID, STEP)
    with res.Results("run") as results:
        mine = results.solid_deformed(kit.SOLID, STEP)
    diff = float(np.abs(mine.xy - xy).max())
    checks.check("reader's x0 + u = h5py x0 + u", diff <= COORD_ATOL and umax > MIN_DISPLACEMENT,
                 f"max |difference| {diff:.1e} m <= {COORD_ATOL:.1e} m; max |u| {umax:.3f} m "
                 f"> {MIN_DISPLACEMENT:g} m")
    expected = {segment_key(xy[[a, b]]) for a, b in kit.outline_by_counting(conn)}
    drawn = [np.asarray(s) for s in artists["outline"][0].get_segments()]
    drawn_keys = {segment_key(s) for s in drawn}
    checks.check("drawn outline = outline of x0 + u", drawn_keys == expected
                 and len(drawn) == len(expected),
                 f"{len(drawn)} segments drawn, {len(expected)} expected, "
                 f"{len(drawn_keys ^ expected)} differ")
    x0 = results_reference(h5)
    x0_keys = {segment_key(x0[[a, b]]) for a, b in kit.outline_by_counting(conn)}
    checks.check("the outline at x0 would not pass", not (x0_keys & drawn_keys),
                 f"{len(x0_keys & drawn_keys)} of {len(x0_keys)} x0 segments coincide")
    checks.check("drawn outline closed", closed(drawn), f"{len(drawn)} segments")
    checks.check("solid in the frame data = x0 + u", len(frame["solids"]) == 1
                 and float(np.abs(frame["solids"][0][1] - xy).max()) <= COORD_ATOL,
                 f"solids {[s[0] for s in frame['solids']]}")


def check_field(checks, h5, artists, frame):
    """Colour limits and triangle cover of the drawn pressure."""
    p = kit.h5_fluid_pressure(h5, STEP)
    vmin, vmax = artists["field"].get_clim()
    err = max(abs(vmin - p.min()), abs(vmax - p.max())) / np.abs(p).max()
    checks.check("drawn colour limits = h5py min/max of p", err <= CLIM_RTOL,
                 f"clim [{vmin:.17g}, {vmax:.17g}], h5py [{p.min():.17g}, {p.max():.17g}]")
    tri = artists["triangulation"]
    a_tri = triangle_areas(tri).sum()
    a_quad = quad_areas(frame["fluid_xy"], frame["fluid_conn"]).sum()
    ntri, nquad = len(tri.triangles), len(frame["fluid_conn"])
    checks.check("triangles cover the quads", abs(a_tri - a_quad) <= AREA_RTOL * a_quad
                 and ntri == 2 * nquad,
                 f"area {a_tri:.15g} vs {a_quad:.15g} m^2; {ntri} triangles, {nquad} quads")


def check_mirror(checks, results, frame):
    """Mirrored picture data."""
    mirrored = res.build_frame(results, STEP, "pressure", "m", mirror=True)
    y = frame["fluid_xy"][:, 1]
    n_expected = len(y) + int(np.count_nonzero(y != 0.0))
    my = mirrored["fluid_xy"][:, 1]
    checks.check("mirror: node count and y range", len(my) == n_expected
                 and len(mirrored["values"]) == n_expected
                 and my.min() == -y.max() and my.max() == y.max(),
                 f"{len(my)} nodes ({n_expected} expected), y in [{my.min():g}, {my.max():g}]")
    _, sxy, sconn = mirrored["solids"][0]
    outline = sxy[res.boundary_edges(sconn)]
    checks.check("mirror: disk outline closed", closed(outline), f"{len(outline)} segments")


def main():
    """Run the case and the checks; return the exit code."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    checks = kit.run.Checks()
    h5 = os.path.join(kit.tiny_run(), "results.h5")
    with res.Results("run") as results:
        steps = [(s.step, s.time) for s in results.steps]
        checks.check("output steps and times", steps == list(zip(kit.TINY_STEPS, kit.TINY_TIMES)),
                     f"{steps}")
        times = [s.time for s in results.steps]
        hist = res.read_history("run")
        summ = res.read_summary("run")
        err = float(np.abs(hist["time"] - times).max() / max(times)) \
            if len(hist["time"]) == len(times) else float("inf")
        checks.check("history.csv time = output step times", err <= HISTORY_RTOL,
                     f"{len(hist['time'])} rows, relative error {err:.1e} <= {HISTORY_RTOL:g}")
        checks.check("summary.json steps and complete", summ.get("steps") == len(times)
                     and summ.get("complete") is True,
                     f"steps {summ.get('steps')}, complete {summ.get('complete')}")
        frame = res.build_frame(results, STEP, "pressure", "m")
        limits = res.view_limits(res.frame_bounds(frame))
        norm = res.colour_norm(res.visible_range(frame))
        fig, ax, _ = res.new_figure(limits, "pressure", 72)
        artists = res.draw_frame(ax, frame, norm, limits, "m")
        check_outline(checks, h5, artists, frame)
        check_field(checks, h5, artists, frame)
        check_mirror(checks, results, frame)
        plt.close(fig)
    return checks.finish()


if __name__ == "__main__":
    kit.run.main_guard(main)
