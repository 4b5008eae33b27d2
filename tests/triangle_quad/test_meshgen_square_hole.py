#!/usr/bin/python3
"""meshgen + tri2quad on the unit square with a square hole [0.4,0.6]^2.
Checks: areas (1 - 0.04, rel 1e-12), input nodes kept bit-for-bit, boundary edges = input
segments, node markers, min angle >= 28 deg except where a boundary segment blocks refinement
(circumcentre outside or in a segment's diametral disk: the no-edge-refinement mesher drops such
faces by design), longest edge <= h except there; tri2quad: Q = 3T, nodes = N + E + T (Euler
V - E + T = 0 for a domain with one hole), quad areas, scaled Jacobians > 0, boundary edge markers,
exact midpoints and centroids."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshtools as mt

MIN_ANGLE = 28.0
H = 0.06
OUTER_SPACING = 0.125
HOLE_SPACING = 0.04
AREA = 1.0 - 0.2 * 0.2

c = mt.Checker()
nodes, segs = [], []
# Outer spacing coarser than h: near the outer wall refinement is blocked and the input forces
# smaller angles and longer edges there (this is what the exceptions below are for).
mt.add_loop(nodes, segs, mt.rectangle(0.0, 0.0, 1.0, 1.0, OUTER_SPACING), 1)
mt.add_loop(nodes, segs, mt.rectangle(0.4, 0.4, 0.6, 0.6, HOLE_SPACING)[::-1], 2)
mt.write_pslg("sq.pslg", nodes, segs, [(0.5, 0.5)], H, MIN_ANGLE)
c.run_tool([mt.MESHGEN, "sq.pslg", "sq.tri"], "meshgen exit code")
header, xy, mk, tri, edges = mt.read_trimesh("sq.tri")
c.check(header == "pakfsi-trimesh 1", "trimesh header", "pakfsi-trimesh 1", "exact", header)
n_in = len(nodes)
inp = mt.read_pslg_nodes("sq.pslg")
c.check(np.array_equal(xy[:n_in], inp), "input nodes are output nodes 1..N, coordinates bit-for-bit",
        "identical doubles", "exact", "%d of %d equal" % ((xy[:n_in] == inp).all(1).sum(), n_in))
seg = np.array(segs)
c.check(np.array_equal(edges[:, :2] + 1, seg[:, :2]) and np.array_equal(edges[:, 2], seg[:, 2]),
        "boundary edges = input segments (order, nodes, markers)", "%d segments" % len(seg), "exact",
        "%d edges" % len(edges))
bnd = mt.unique_edges(tri)
once = {}
for t in tri:
    for k in range(3):
        e = tuple(sorted((t[k], t[(k + 1) % 3])))
        once[e] = once.get(e, 0) + 1
mesh_boundary = {e for e, n in once.items() if n == 1}
c.check(mesh_boundary == {tuple(sorted(e)) for e in edges[:, :2]}, "mesh boundary edges are exactly the segments",
        len(seg), "exact", len(mesh_boundary))
exp_mk = np.zeros(len(xy), dtype=int)
for a, b, m in segs[::-1]:  # the marker of the first segment through a node wins
    exp_mk[a - 1] = exp_mk[b - 1] = m
c.check(np.array_equal(mk, exp_mk), "node markers (1 outer, 2 hole, 0 interior)", "as input", "exact",
        "%d differ" % (mk != exp_mk).sum())
areas = mt.polygon_areas(xy, tri)
c.check(areas.min() > 0, "triangles counter-clockwise", "area > 0", "strict", "min area %.3e" % areas.min())
c.check(abs(areas.sum() - AREA) <= 1e-12 * AREA, "sum of triangle areas", AREA, "rel 1e-12",
        "%.17g" % areas.sum())
ang = mt.triangle_angles(xy, tri)
small = ang.min(1) < MIN_ANGLE - 1e-9
lmax = mt.edge_lengths(xy, tri).max(1)
blocked = mt.refinement_blocked(xy, tri, edges, only=small | (lmax > H * (1 + 1e-12)))
c.check(not (small & ~blocked).any(), "min angle >= %g deg where refinement is allowed" % MIN_ANGLE,
        "%g deg" % MIN_ANGLE, "1e-9 deg", "min %.3f deg over %d unblocked triangles, %.3f deg overall (%d blocked)" % (
            ang.min(1)[~blocked].min(), (~blocked).sum(), ang.min(), blocked.sum()))
c.check(not ((lmax > H * (1 + 1e-12)) & ~blocked).any(), "longest edge <= h_global where refinement is allowed",
        H, "rel 1e-12", "max %.6f over unblocked triangles" % lmax[~blocked].max())

c.run_tool([mt.TRI2QUAD, "sq.tri", "sq.quad"], "tri2quad exit code")
qh, qxy, qmk, quad, qedges = mt.read_quadmesh("sq.quad")
T, V, E = len(tri), len(xy), len(bnd)
c.check(qh == "pakfsi-quadmesh 1", "quadmesh header", "pakfsi-quadmesh 1", "exact", qh)
c.check(len(quad) == 3 * T, "quad count", "3T = %d" % (3 * T), "exact", len(quad))
c.check(V - E + T == 0, "Euler relation V - E + T (one hole)", 0, "exact", V - E + T)
c.check(len(qxy) == V + E + T, "quad node count N + E + T", V + E + T, "exact", len(qxy))
c.check(np.array_equal(qxy[:V], xy) and np.array_equal(qmk[:V], mk), "triangle nodes first, same ids/markers",
        "identical", "exact", "%d differ" % (~(qxy[:V] == xy).all(1)).sum())
qa = mt.polygon_areas(qxy, quad)
c.check(abs(qa.sum() - AREA) <= 1e-12 * AREA, "sum of quad areas", AREA, "rel 1e-12", "%.17g" % qa.sum())
p = qxy[quad]
sj = []
for k in range(4):
    u = p[:, (k + 1) % 4] - p[:, k]
    w = p[:, (k + 3) % 4] - p[:, k]
    sj.append((u[:, 0] * w[:, 1] - u[:, 1] * w[:, 0]) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1)))
sj = np.array(sj)
c.check(sj.min() > 0, "scaled Jacobian at every quad corner", "> 0", "strict", "%.4f..%.4f" % (sj.min(), sj.max()))
# Midpoints and centroids: quad 3t+k = (v_k, mid(v_k, v_k+1), centroid_t, mid(v_k-1, v_k)).
mid_err = 0
for k in range(3):
    a, b = tri[:, k], tri[:, (k + 1) % 3]
    mid_err += (qxy[quad[k::3, 1]] != 0.5 * (xy[a] + xy[b])).any(1).sum()
cen = (xy[tri[:, 0]] + xy[tri[:, 1]] + xy[tri[:, 2]]) / 3.0
cen_err = sum((qxy[quad[k::3, 2]] != cen).any(1).sum() for k in range(3))
c.check(mid_err == 0 and cen_err == 0, "quad nodes at exact edge midpoints and centroids", "0.5(a+b), (a+b+c)/3",
        "exact", "%d midpoint, %d centroid mismatches" % (mid_err, cen_err))
n_mid = len(np.unique(quad[:, 1]))
c.check(n_mid == E and quad[:, 1].min() == V and quad[:, 1].max() == V + E - 1,
        "one shared midpoint per triangulation edge, numbered after the nodes", E, "exact", n_mid)
c.check(len(qedges) == 2 * len(edges), "two quad boundary edges per triangle boundary edge", 2 * len(edges), "exact",
        len(qedges))
ok = True
for i, (a, b, m) in enumerate(edges):
    e1, e2 = qedges[2 * i], qedges[2 * i + 1]
    ok &= e1[0] == a and e2[1] == b and e1[1] == e2[0] and e1[2] == m and e2[2] == m and qmk[e1[1]] == m
    ok &= bool((qxy[e1[1]] == 0.5 * (xy[a] + xy[b])).all())
c.check(ok, "quad boundary edges (a,mid,m),(mid,b,m) in input order, midpoint marker m", "as input", "exact", ok)
interior_marked = (qmk[V:] != 0).sum() - len(edges)
c.check(interior_marked == 0, "interior midpoints and centroids have marker 0", 0, "exact", interior_marked)
c.finish()
