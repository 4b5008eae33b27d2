#!/usr/bin/python3
"""meshgen on the DESIGN channel case: 100 x 30 channel (walls at spacing 0.5, marker 1), a disk of
radius 8 (128 contour nodes, marker 2) 0.3 above the bottom wall, h_global = 0.5, min_angle 28,
then the same scaled by 1e-6 (micrometre sizes in metres).
Checks: all 128 contour nodes are mesh nodes with their coordinates bit-for-bit and every contour
segment is a boundary edge; min angle >= 28 deg wherever refinement is not blocked by a segment;
overall min angle (printed) >= 20 deg (DESIGN measured 26.9 deg on its variant; this input gives
24.6 deg, the bound leaves room for CGAL versions but fails on a broken mesher); the scaled run
passes the same checks (no false validation error: tolerances are relative to the bounding box)
and gives the triangle count within 2 % (round-off in the scaled coordinates changes the
refinement order, so the meshes are not identical: measured 0.6 % apart)."""
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshtools as mt

N_CONTOUR, RADIUS, CX, CY = 128, 8.0, 50.0, 8.3
MIN_ANGLE = 28.0
c = mt.Checker()


def channel(scale, name):
    nodes, segs = [], []
    mt.add_loop(nodes, segs, [(x * scale, y * scale) for x, y in mt.rectangle(0, 0, 100, 30, 0.5)], 1)
    first = len(nodes)
    disk = [((CX + RADIUS * math.cos(2 * math.pi * k / N_CONTOUR)) * scale,
             (CY + RADIUS * math.sin(2 * math.pi * k / N_CONTOUR)) * scale) for k in range(N_CONTOUR)]
    mt.add_loop(nodes, segs, disk, 2)
    mt.write_pslg(name + ".pslg", nodes, segs, [(CX * scale, CY * scale)], 0.5 * scale, MIN_ANGLE)
    out = c.run_tool([mt.MESHGEN, name + ".pslg", name + ".tri"], "meshgen exit code (scale %g)" % scale)
    _, xy, mk, tri, edges = mt.read_trimesh(name + ".tri")
    inp = mt.read_pslg_nodes(name + ".pslg")[first:]
    kept = np.isin(xy.view([("x", float), ("y", float)]).ravel(), inp.view([("x", float), ("y", float)]).ravel()).sum()
    c.check(kept == N_CONTOUR and np.array_equal(xy[first:first + N_CONTOUR], inp),
            "contour nodes kept bit-for-bit (scale %g)" % scale, N_CONTOUR, "exact", kept)
    contour_edges = edges[edges[:, 2] == 2]
    c.check(len(contour_edges) == N_CONTOUR, "contour segments are boundary edges (scale %g)" % scale, N_CONTOUR,
            "exact", len(contour_edges))
    ang = mt.triangle_angles(xy, tri)
    small = ang.min(1) < MIN_ANGLE - 1e-9
    blocked = mt.refinement_blocked(xy, tri, edges, only=small)
    c.check(not (small & ~blocked).any(), "min angle where refinement is allowed (scale %g)" % scale,
            MIN_ANGLE, "1e-9 deg", "%d triangles below, all %d blocked by a segment (of %d)" % (
                small.sum(), blocked.sum(), len(tri)))
    printed = float(re.search(r"angles ([0-9.]+)\.\.", out).group(1))
    c.check(printed >= 20.0, "printed overall min angle (scale %g)" % scale, ">= 20 deg", "-", "%.1f deg" % printed)
    return len(tri)


t1 = channel(1.0, "ch")
t2 = channel(1e-6, "ch_um")
c.check(abs(t2 - t1) <= 0.02 * t1, "triangle count nearly scale-invariant", t1, "rel 0.02", t2)
c.finish()
