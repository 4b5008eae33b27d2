"""Helpers shared by the triangle_quad tests: write PSLG files, read trimesh/quadmesh files, run
the tools. Not a test itself (no test_ prefix)."""
import math
import os
import subprocess
import sys

import numpy as np

ROOT = os.environ.get("PAKFSI_ROOT", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BIN = os.environ.get("PAKFSI_BIN", os.path.join(ROOT, "bin"))
MESHGEN = os.path.join(BIN, "meshgen")
TRI2QUAD = os.path.join(BIN, "tri2quad")


def write_pslg(path, nodes, segments, holes, h_global, min_angle, refine=()):
    """Write a pakfsi-pslg 1 file. nodes: (N,2); segments: (a, b, marker) with 1-based ids;
    holes: (H,2); refine: (marker, h, r, g) tuples."""
    lines = ["pakfsi-pslg 1", "nodes %d" % len(nodes)]
    lines += ["%d %.17g %.17g" % (i + 1, x, y) for i, (x, y) in enumerate(nodes)]
    lines.append("segments %d" % len(segments))
    lines += ["%d %d %d %d" % (i + 1, a, b, m) for i, (a, b, m) in enumerate(segments)]
    lines.append("holes %d" % len(holes))
    lines += ["%d %.17g %.17g" % (i + 1, x, y) for i, (x, y) in enumerate(holes)]
    lines.append("size %.17g" % h_global)
    lines.append("min_angle %.17g" % min_angle)
    lines.append("refine %d" % len(refine))
    lines += ["%d %.17g %.17g %.17g" % tuple(r) for r in refine]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def add_loop(nodes, segments, points, marker):
    """Append a closed polygon (list of (x, y)) as nodes and segments (counter-clockwise or not)."""
    first = len(nodes) + 1
    n = len(points)
    nodes.extend(points)
    for k in range(n):
        segments.append((first + k, first + (k + 1) % n, marker))


def polyline(p, q, spacing):
    """Points from p (included) to q (excluded) at equal spacing <= spacing."""
    n = max(1, int(math.ceil(math.dist(p, q) / spacing - 1e-9)))
    return [(p[0] + (q[0] - p[0]) * k / n, p[1] + (q[1] - p[1]) * k / n) for k in range(n)]


def rectangle(x0, y0, x1, y1, spacing):
    """Counter-clockwise rectangle boundary points at the given spacing."""
    c = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    pts = []
    for k in range(4):
        pts += polyline(c[k], c[(k + 1) % 4], spacing)
    return pts


def read_mesh(path, cell_word, cell_size, edge_nodes=2):
    """Read a pakfsi-trimesh/quadmesh file: returns (header, xy (N,2), markers (N,),
    cells (C,cell_size) 0-based, edges (E,edge_nodes+1) with 0-based nodes and marker)."""
    with open(path) as f:
        rows = [l.split("#")[0].split() for l in f]
    rows = [r for r in rows if r]
    header = " ".join(rows[0])
    i = 1
    assert rows[i][0] == "nodes"
    n = int(rows[i][1])
    nodes = rows[i + 1:i + 1 + n]
    i += 1 + n
    xy = np.array([[float(r[1]), float(r[2])] for r in nodes]).reshape(n, 2)
    markers = np.array([int(r[3]) for r in nodes], dtype=int)
    assert rows[i][0] == cell_word
    c = int(rows[i][1])
    cells = np.array([[int(v) - 1 for v in r[1:1 + cell_size]] for r in rows[i + 1:i + 1 + c]], dtype=int).reshape(c, cell_size)
    i += 1 + c
    assert rows[i][0] == "edges"
    e = int(rows[i][1])
    edges = np.array([[int(v) - 1 for v in r[1:1 + edge_nodes]] + [int(r[1 + edge_nodes])] for r in rows[i + 1:i + 1 + e]],
                     dtype=int).reshape(e, edge_nodes + 1)
    return header, xy, markers, cells, edges


def read_trimesh(path):
    return read_mesh(path, "triangles", 3)


def read_quadmesh(path):
    return read_mesh(path, "quads", 4)


def read_quadmesh9(path):
    """Read a pakfsi-quadmesh 2 file (9-node quads; edges (E,4): a, b, mid 0-based, marker)."""
    return read_mesh(path, "quads", 9, edge_nodes=3)


def run(args, expect_code=0):
    """Run a tool; returns (code, stdout, stderr). Prints the command."""
    p = subprocess.run(args, capture_output=True, text=True)
    if expect_code is not None and p.returncode != expect_code:
        print("command %s exited %d (expected %d)\nstdout: %s\nstderr: %s" % (" ".join(args), p.returncode, expect_code, p.stdout, p.stderr))
    return p.returncode, p.stdout, p.stderr


def triangle_angles(xy, tri):
    """(T,3) interior angles [deg] of triangles."""
    p = xy[tri]
    ang = np.empty(tri.shape)
    for k in range(3):
        u = p[:, (k + 1) % 3] - p[:, k]
        v = p[:, (k + 2) % 3] - p[:, k]
        ang[:, k] = np.degrees(np.arctan2(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0], (u * v).sum(1)))
    return ang


def polygon_areas(xy, cells):
    """Signed areas (shoelace) of polygons given as (C,k) node indices."""
    p = xy[cells]
    x, y = p[..., 0], p[..., 1]
    return 0.5 * (x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y).sum(1)


class Checker:
    """Collects named checks, prints each with reference, tolerance and measured value."""

    def __init__(self):
        self.failed = 0
        self.count = 0

    def check(self, ok, what, reference, tolerance, measured):
        self.count += 1
        status = "PASS" if ok else "FAIL"
        if not ok:
            self.failed += 1
        print("%s  %s | reference: %s | tolerance: %s | measured: %s" % (status, what, reference, tolerance, measured))

    def finish(self):
        print("%d checks, %d failed" % (self.count, self.failed))
        sys.exit(1 if self.failed else 0)

    def run_tool(self, args, what):
        """Run a mesh tool (args: program and arguments), print its stdout and check its exit
        code `what` against 0; a failed run ends the test (finish). Returns the stdout."""
        code, out, _ = run(args)
        print(out.strip())
        self.check(code == 0, what, 0, "exact", code)
        if code != 0:
            self.finish()
        return out


def point_in_domain(points, xy, edges):
    """Ray-parity test of points (P,2) against the closed boundary given by edges (E,3):
    True where an odd number of boundary edges is crossed by the ray in +x direction."""
    a = xy[edges[:, 0]]
    b = xy[edges[:, 1]]
    px = points[:, 0:1]
    py = points[:, 1:2]
    straddle = (a[:, 1] > py) != (b[:, 1] > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        xcut = a[:, 0] + (py - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
    return ((straddle & (xcut > px)).sum(1) % 2) == 1


def circumcentres(xy, tri):
    """(T,2) circumcentres of triangles."""
    p = xy[tri]
    ax, ay = p[:, 0, 0], p[:, 0, 1]
    bx, by = p[:, 1, 0] - ax, p[:, 1, 1] - ay
    cx, cy = p[:, 2, 0] - ax, p[:, 2, 1] - ay
    d = 2.0 * (bx * cy - by * cx)
    ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d
    uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d
    return np.column_stack([ax + ux, ay + uy])


def refinement_blocked(xy, tri, edges, only=None, rel_tol=1e-9):
    """True for triangles whose circumcentre CGAL's no-edge-refinement mesher may not insert:
    outside the domain, or in the closed diametral disk of a boundary edge (non-Gabriel).
    only: optional boolean mask of the triangles to examine (the others are reported False)."""
    if only is not None:
        result = np.zeros(len(tri), dtype=bool)
        if only.any():
            result[only] = refinement_blocked(xy, tri[only], edges, None, rel_tol)
        return result
    cc = circumcentres(xy, tri)
    outside = ~point_in_domain(cc, xy, edges)
    a = xy[edges[:, 0]]
    b = xy[edges[:, 1]]
    mid = 0.5 * (a + b)
    r2 = 0.25 * ((b - a) ** 2).sum(1)
    d2 = ((cc[:, None, :] - mid[None, :, :]) ** 2).sum(2)
    encroach = (d2 <= r2[None, :] * (1.0 + rel_tol)).any(1)
    return outside | encroach


def edge_lengths(xy, tri):
    """(T,3) edge lengths of triangles (edge k from vertex k to k+1)."""
    p = xy[tri]
    return np.linalg.norm(p[:, [1, 2, 0]] - p, axis=2)


def unique_edges(cells):
    """Sorted unique undirected edges (K,2) of polygons (C,k)."""
    k = cells.shape[1]
    e = np.concatenate([cells[:, [i, (i + 1) % k]] for i in range(k)])
    return np.unique(np.sort(e, axis=1), axis=0)


def read_pslg_nodes(path):
    """Coordinates (N,2) of the nodes section of a pslg file, parsed exactly as Python floats."""
    with open(path) as f:
        rows = [l.split("#")[0].split() for l in f]
    rows = [r for r in rows if r]
    n = int(rows[1][1])
    return np.array([[float(r[1]), float(r[2])] for r in rows[2:2 + n]])
