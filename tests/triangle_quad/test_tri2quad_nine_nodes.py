#!/usr/bin/python3
"""tri2quad --nodes 9 on a meshgen mesh of the unit square with a square hole [0.4,0.6]^2.
Reference: the 4-node mesh that tri2quad writes from the same triangles (pakfsi-quadmesh 1) and
the construction stated in docs/mesh_formats.md (pakfsi-quadmesh 2). Checks, all exact unless
said: header; node count N4 + E4 + Q (E4 the quad edges); nodes 1..N4, the quads' corners and
the boundary edges' end nodes identical to the 4-node file; midsides exactly 0.5 (a + b), one per
quad edge, shared by the quads of that edge, numbered in order of first use; centres exactly
0.25 (n1 + n2 + n3 + n4) numbered after them; markers (boundary midside: its edge's; others 0);
sum of areas 1 - 0.04 (rel 1e-12); a bad --nodes value is exit 2 and leaves no file."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshtools as mt

AREA = 1.0 - 0.2 * 0.2

c = mt.Checker()
nodes, segs = [], []
mt.add_loop(nodes, segs, mt.rectangle(0.0, 0.0, 1.0, 1.0, 0.1), 1)
mt.add_loop(nodes, segs, mt.rectangle(0.4, 0.4, 0.6, 0.6, 0.04)[::-1], 2)
mt.write_pslg("sq9.pslg", nodes, segs, [(0.5, 0.5)], 0.08, 28.0)
code, out, err = mt.run([mt.MESHGEN, "sq9.pslg", "sq9.tri", "--quiet"])
c.check(code == 0, "meshgen exit code", 0, "exact", code)
code4, _, _ = mt.run([mt.TRI2QUAD, "sq9.tri", "sq9_4.quad", "--quiet"])
code9, out, _ = mt.run([mt.TRI2QUAD, "sq9.tri", "sq9_9.quad", "--nodes", "9"])
print(out.strip())
c.check(code4 == 0 and code9 == 0, "tri2quad exit codes (--nodes 4 default, --nodes 9)", "0 0", "exact",
        "%d %d" % (code4, code9))
if code4 or code9:
    c.finish()
_, xy4, mk4, q4, e4 = mt.read_quadmesh("sq9_4.quad")
head, xy, mk, q9, e9 = mt.read_quadmesh9("sq9_9.quad")
n4, nq = len(xy4), len(q4)
edges4 = mt.unique_edges(q4)
c.check(head == "pakfsi-quadmesh 2", "header", "pakfsi-quadmesh 2", "exact", head)
c.check(len(xy) == n4 + len(edges4) + nq, "node count N4 + E4 + Q", n4 + len(edges4) + nq, "exact", len(xy))
c.check(np.array_equal(xy[:n4], xy4) and np.array_equal(mk[:n4], mk4), "nodes 1..N4 = the 4-node mesh's",
        "identical doubles and markers", "exact", "%d differ" % (~(xy[:n4] == xy4).all(1)).sum())
c.check(np.array_equal(q9[:, :4], q4), "corners 1-4 = the 4-node quads", "identical", "exact",
        "%d differ" % (q9[:, :4] != q4).any(1).sum())
mid_err = sum((xy[q9[:, 4 + k]] != 0.5 * (xy[q4[:, k]] + xy[q4[:, (k + 1) % 4]])).any(1).sum() for k in range(4))
c.check(mid_err == 0, "midside k+5 exactly 0.5 (n_k + n_k+1)", "0.5 (a + b)", "exact", "%d mismatches" % mid_err)
cen = 0.25 * (xy4[q4[:, 0]] + xy4[q4[:, 1]] + xy4[q4[:, 2]] + xy4[q4[:, 3]])
c.check(np.array_equal(xy[q9[:, 8]], cen) and np.array_equal(q9[:, 8], n4 + len(edges4) + np.arange(nq)),
        "centre 9 exactly 0.25 (n1+n2+n3+n4), numbered after the midsides in quad order", "as stated", "exact",
        "%d mismatches" % (xy[q9[:, 8]] != cen).any(1).sum())
pairs = {}
order_ok = True
next_id = n4
for q in range(nq):
    for k in range(4):
        key = tuple(sorted((q9[q, k], q9[q, (k + 1) % 4])))
        if key not in pairs:
            order_ok &= q9[q, 4 + k] == next_id
            next_id += 1
            pairs[key] = q9[q, 4 + k]
        order_ok &= pairs[key] == q9[q, 4 + k]
c.check(order_ok and len(pairs) == len(edges4), "one shared midside per quad edge, numbered in order of first use",
        len(edges4), "exact", len(pairs))
c.check(np.array_equal(e9[:, [0, 1, 3]], e4), "boundary edges (a, b, m) = the 4-node edges, same order",
        len(e4), "exact", len(e9))
edge_mid_ok = all(pairs.get(tuple(sorted((a, b)))) == m for a, b, m, _ in e9)
c.check(edge_mid_ok, "boundary edge midside = that quad edge's midside node", "as stated", "exact", edge_mid_ok)
expect_mk = np.zeros(len(xy) - n4, dtype=int)
expect_mk[e9[:, 2] - n4] = e9[:, 3]
c.check(np.array_equal(mk[n4:], expect_mk), "markers: boundary midside its edge's, other new nodes 0", "as stated",
        "exact", "%d differ" % (mk[n4:] != expect_mk).sum())
areas = mt.polygon_areas(xy, q9[:, [0, 4, 1, 5, 2, 6, 3, 7]])
c.check(areas.min() > 0 and abs(areas.sum() - AREA) <= 1e-12 * AREA, "8-node boundary polygons: ccw, total area",
        AREA, "rel 1e-12", "%.17g (min %.3e)" % (areas.sum(), areas.min()))
for bad in (["--nodes", "8"], ["--nodes"]):
    code, _, err = mt.run([mt.TRI2QUAD, "sq9.tri", "bad.quad"] + bad, expect_code=2)
    c.check(code == 2 and err.startswith("*ERROR in tri2quad: --nodes takes 4 or 9") and not os.path.exists("bad.quad"),
            "tri2quad %s: exit 2, one error line, no file" % " ".join(bad), 2, "exact", "%d %s" % (code, err.strip()))
c.finish()
