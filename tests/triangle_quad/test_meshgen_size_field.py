#!/usr/bin/python3
"""meshgen size field h(x) = min(h_global, min_k [h_k + g_k max(0, d_k(x) - r_k)]) and
--split-boundary.
Case: rectangle [0,4]x[0,2] (marker 1, spacing h_global), a disk hole of radius 0.25 at (1,1)
(marker 2, spacing h_k), refine entry (2, h_k = 0.02, r_k = 0.15, g_k = 0.3), h_global = 0.2.
Checks: (1) every triangle whose refinement is not blocked by a segment has its longest edge
<= h(centroid), h evaluated here independently (brute-force distances); (2) mean edge length of
the triangles with centroid within r_k - h_k of the disk is in [0.5, 1.0] h_k, and (3) the same
far away (h = h_global) in [0.5, 1.0] h_global. Why this band: the mesher refines a triangle
whose longest edge exceeds h, inserting its circumcentre at distance R >= l_max/2 > h/2 from its
vertices, so edges end up between h/2 and h (a mean outside this band means the field is wrong;
with no refine entry the near-disk mean would be ~h_global = 10 h_k).
--split-boundary: the 4-node unit square with h = 0.3 gets ceil(1/0.3) = 4 equal pieces per side,
new nodes on the sides carrying the side's marker, nodes 1..4 unchanged."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshtools as mt

H_GLOBAL, H_K, R_K, G_K = 0.2, 0.02, 0.15, 0.3
RADIUS, CX, CY = 0.25, 1.0, 1.0

c = mt.Checker()
nodes, segs = [], []
mt.add_loop(nodes, segs, mt.rectangle(0.0, 0.0, 4.0, 2.0, H_GLOBAL), 1)
n_disk = int(math.ceil(2 * math.pi * RADIUS / H_K))
disk = [(CX + RADIUS * math.cos(2 * math.pi * k / n_disk), CY + RADIUS * math.sin(2 * math.pi * k / n_disk))
        for k in range(n_disk)]
mt.add_loop(nodes, segs, disk, 2)
mt.write_pslg("sf.pslg", nodes, segs, [(CX, CY)], H_GLOBAL, 25.0, [(2, H_K, R_K, G_K)])
c.run_tool([mt.MESHGEN, "sf.pslg", "sf.tri"], "meshgen exit code")
_, xy, mk, tri, edges = mt.read_trimesh("sf.tri")
cen = xy[tri].mean(1)
# Distance from each centroid to the union of the marker-2 segments (brute force).
part = edges[edges[:, 2] == 2]
a, b = xy[part[:, 0]], xy[part[:, 1]]
ab = b - a
t = np.clip((((cen[:, None, :] - a[None]) * ab[None]).sum(2)) / (ab ** 2).sum(1)[None], 0.0, 1.0)
d = np.linalg.norm(cen[:, None, :] - (a[None] + t[..., None] * ab[None]), axis=2).min(1)
h = np.minimum(H_GLOBAL, H_K + G_K * np.maximum(0.0, d - R_K))
lengths = mt.edge_lengths(xy, tri)
lmax = lengths.max(1)
blocked = mt.refinement_blocked(xy, tri, edges)
worst = (lmax / h)[~blocked].max()
c.check(worst <= 1.0 + 1e-9, "longest edge <= h(centroid) where refinement is allowed", "ratio <= 1", "1e-9",
        "max ratio %.4f over %d triangles (%d blocked)" % (worst, (~blocked).sum(), blocked.sum()))
near = d <= R_K - H_K
mean_near = lengths[near].mean()
c.check(0.5 * H_K <= mean_near <= H_K, "mean edge length within r_k - h_k of the refined part",
        "h_k = %g" % H_K, "[0.5, 1.0] h_k", "%.5f (%d triangles)" % (mean_near, near.sum()))
far = d >= R_K + (H_GLOBAL - H_K) / G_K + H_GLOBAL
mean_far = lengths[far].mean()
c.check(0.5 * H_GLOBAL <= mean_far <= H_GLOBAL, "mean edge length far from the refined part",
        "h_global = %g" % H_GLOBAL, "[0.5, 1.0] h_global", "%.5f (%d triangles)" % (mean_far, far.sum()))

# --split-boundary on a coarse square.
mt.write_pslg("split.pslg", [(0, 0), (1, 0), (1, 1), (0, 1)], [(1, 2, 1), (2, 3, 2), (3, 4, 3), (4, 1, 4)], [],
              0.3, 20.0)
c.run_tool([mt.MESHGEN, "split.pslg", "split.tri", "--split-boundary"], "meshgen --split-boundary exit code")
_, xy, mk, tri, edges = mt.read_trimesh("split.tri")
c.check(len(edges) == 16, "boundary pieces", "4 sides x ceil(1/0.3) = 16", "exact", len(edges))
elen = np.linalg.norm(xy[edges[:, 1]] - xy[edges[:, 0]], axis=1)
c.check(np.allclose(elen, 0.25, rtol=1e-12, atol=0), "equal pieces", 0.25, "rel 1e-12",
        "%.15g..%.15g" % (elen.min(), elen.max()))
chain = all(edges[i, 1] == edges[(i + 1) % 16, 0] for i in range(16))
c.check(chain and edges[0, 0] == 0 and edges[4, 0] == 1 and edges[8, 0] == 2 and edges[12, 0] == 3,
        "pieces in input order from n1 to n2", "closed chain 1..4", "exact", chain)
side_ok = all((edges[4 * s:4 * s + 4, 2] == s + 1).all() for s in range(4))
new_mk = mk[4:4 + 12]
exp_new = np.repeat([1, 2, 3, 4], 3)
c.check(side_ok and np.array_equal(new_mk, exp_new), "pieces and new nodes inherit the segment marker",
        "1,2,3,4 per side", "exact", list(new_mk))
c.check(np.array_equal(xy[:4], [[0, 0], [1, 0], [1, 1], [0, 1]]), "input nodes stay nodes 1..4", "corners", "exact",
        xy[:4].tolist())
c.finish()
