#!/usr/bin/python3
"""Every input error class of meshgen and tri2quad: exit code 2, one line
'*ERROR in <tool>: <file>[:<line>]: <what>' on stderr naming the problem (grep), and no output
file (nor OUT.tmp) left behind. One valid run of each tool first, so a tool that refuses
everything fails this test."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import meshtools as mt

c = mt.Checker()

SQUARE = """pakfsi-pslg 1
nodes 4
1 0 0
2 1 0
3 1 1
4 0 1
segments 4
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
holes 0
size 0.2
min_angle 25
refine 0
"""


def with_hole(points, hole, outer_extra="", size="0.2", min_angle="25", refine="refine 0\n"):
    """Unit square plus an inner loop of points (marker 2) and the given hole points."""
    pts = [(0, 0), (1, 0), (1, 1), (0, 1)] + points
    segs = [(1, 2), (2, 3), (3, 4), (4, 1)]
    n = len(points)
    segs += [(5 + k, 5 + (k + 1) % n) for k in range(n)]
    text = "pakfsi-pslg 1\nnodes %d\n" % len(pts)
    text += "".join("%d %r %r\n" % (i + 1, x, y) for i, (x, y) in enumerate(pts))
    text += "segments %d\n" % len(segs)
    text += "".join("%d %d %d %d\n" % (i + 1, a, b, 1 if i < 4 else 2) for i, (a, b) in enumerate(segs))
    text += "holes %d\n" % len(hole) + "".join("%d %r %r\n" % (i + 1, x, y) for i, (x, y) in enumerate(hole))
    return text + "size %s\nmin_angle %s\n" % (size, min_angle) + refine


INNER = [(0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.6)]
BOWTIE = SQUARE.replace("1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1", "1 1 3 1\n2 3 2 1\n3 2 4 1\n4 4 1 1")
MESHGEN_CASES = [
    # (name, file text or None for a missing file, extra args, grep pattern, line expected in message)
    ("missing file", None, [], "cannot open file", None),
    ("bad header", SQUARE.replace("pakfsi-pslg 1", "pakfsi-mesh 1"), [], "bad header", 1),
    ("bad version", SQUARE.replace("pakfsi-pslg 1", "pakfsi-pslg 2"), [], "bad version", 1),
    ("short line", SQUARE.replace("3 1 1\n", "3 1\n"), [], "short line", 5),
    ("garbled line", SQUARE.replace("3 1 1\n", "3 1 x1\n"), [], "garbled line", 5),
    ("extra field", SQUARE.replace("2 2 3 1\n", "2 2 3 1 7\n"), [], "garbled line", 9),
    ("non-consecutive id", SQUARE.replace("3 1 1\n", "5 1 1\n"), [], "consecutive", 5),
    ("node index out of range", SQUARE.replace("2 2 3 1\n", "2 2 9 1\n"), [], "out of range", 9),
    ("truncated file", SQUARE.replace("size 0.2\nmin_angle 25\nrefine 0\n", ""), [], "missing 'size' line", None),
    ("trailing content", SQUARE + "nodes 1\n", [], "unexpected content", 16),
    ("open boundary", SQUARE.replace("4 4 1 1\n", "4 4 2 1\n"), [], "open boundary", None),
    ("isolated node", SQUARE.replace("nodes 4\n", "nodes 5\n").replace("4 0 1\n", "4 0 1\n5 0.5 0.5\n"), [],
     "used by no segment", 7),
    ("duplicate node", with_hole([(0.4, 0.4), (0.6, 0.4), (0.4, 0.4)], [(0.45, 0.42)]), [], "duplicate node", 9),
    ("zero-length segment", SQUARE.replace("segments 4", "segments 5") + "", [], None, None),  # replaced below
    ("crossing segments", BOWTIE, [], "segments 1 (line 8) and 3 cross", 10),
    ("touching segments", with_hole([(0.5, 0.0), (0.6, 0.5), (0.4, 0.5)], [(0.5, 0.3)]), [],
     "segments 1 (line 11) and 5 touch", 15),
    ("nearly touching segments", with_hole([(0.5, 1e-12), (0.6, 0.5), (0.4, 0.5)], [(0.5, 0.3)]), [],
     "segments 1 (line 11) and 5 touch (distance 1e-12", 15),
    ("overlapping segments", with_hole([(0.5, 0.0), (0.2, 0.0), (0.4, 0.5)], []), [],
     "segments 1 (line 11) and 5 overlap", 15),
    ("folded-back segments", with_hole([(0.2, 0.2), (0.8, 0.2), (0.5, 0.2)], []), [], "overlap", None),
    ("hole point outside the domain", with_hole(INNER, [(1.5, 0.5)]), [], "outside the domain", None),
    ("hole point in no hole loop", with_hole(INNER, [(0.2, 0.2)]), [], "inside no hole loop", None),
    ("hole point on a segment", with_hole(INNER, [(0.5, 0.4)]), [], "lies on segment", None),
    ("hole loop without hole point", with_hole(INNER, []), [], "mesh on both sides", None),
    ("size <= 0", SQUARE.replace("size 0.2", "size 0"), [], "degenerate size", 13),
    ("size NaN", SQUARE.replace("size 0.2", "size nan"), [], "not finite", 13),
    ("size too small", SQUARE.replace("size 0.2", "size 1e-6"), [], "max-triangles", 13),
    ("refine h_k <= 0", SQUARE.replace("refine 0", "refine 1\n1 -0.1 0 0"), [], "degenerate size", 16),
    ("refine unknown marker", SQUARE.replace("refine 0", "refine 1\n7 0.1 0 0"), [], "carried by no segment", 16),
    ("min_angle too large", SQUARE.replace("min_angle 25", "min_angle 40"), [], "min_angle", 14),
    ("--max-triangles exceeded", SQUARE.replace("size 0.2", "size 0.01"), ["--max-triangles", "1000"],
     "max-triangles", 13),
    ("unknown option", SQUARE, ["--bogus"], "unknown option", None),
]
ZERO = SQUARE.replace("segments 4\n1 1 2 1\n", "segments 5\n1 1 2 1\n").replace("4 4 1 1\n", "4 4 1 1\n5 3 3 1\n")
MESHGEN_CASES[[c[0] for c in MESHGEN_CASES].index("zero-length segment")] = ("zero-length segment", ZERO, [], "zero-length segment", 12)

TRI = """pakfsi-trimesh 1
nodes 4
1 0 0 1
2 1 0 1
3 1 1 1
4 0 1 1
triangles 2
1 1 2 3
2 1 3 4
edges 4
1 1 2 1
2 2 3 1
3 3 4 1
4 4 1 1
"""
TRI2QUAD_CASES = [
    ("missing file", None, [], "cannot open file", None),
    ("bad header", TRI.replace("pakfsi-trimesh 1", "pakfsi-pslg 1"), [], "bad header", 1),
    ("bad version", TRI.replace("pakfsi-trimesh 1", "pakfsi-trimesh 7"), [], "bad version", 1),
    ("short line", TRI.replace("2 1 3 4\n", "2 1 3\n"), [], "short line", 9),
    ("node index out of range", TRI.replace("2 1 3 4\n", "2 1 3 5\n"), [], "out of range", 9),
    ("clockwise triangle", TRI.replace("2 1 3 4\n", "2 1 4 3\n"), [], "triangle 2 (nodes 1 4 3) is clockwise", None),
    ("degenerate triangle", TRI.replace("4 0 1 1\n", "4 0.5 0.5 1\n"), [], "triangle 2 (nodes 1 3 4) is degenerate",
     None),
    ("boundary edge not in mesh", TRI.replace("4 4 1 1\n", "4 2 4 1\n"), [], "not an edge of exactly one triangle",
     None),
    ("unknown option", TRI, ["--bogus"], "unknown option", None),
]


def run_case(tool, ext_in, ext_out, name, text, args, pattern, line):
    src = "%s_%s.%s" % (os.path.basename(tool), name.replace(" ", "_").replace("<", "").replace("=", "").replace("-", ""), ext_in)
    if text is not None:
        with open(src, "w") as f:
            f.write(text)
    out = src.rsplit(".", 1)[0] + "." + ext_out
    code, stdout, stderr = mt.run([tool, src, out] + args, expect_code=None)
    err_lines = [l for l in stderr.splitlines() if l.strip()]
    prefix = "*ERROR in %s: " % os.path.basename(tool)
    where = "%s:%d:" % (src, line) if line else ""
    ok = (code == 2 and len(err_lines) == 1 and err_lines[0].startswith(prefix + where)
          and pattern in err_lines[0][len(prefix + where):] and not os.path.exists(out) and not os.path.exists(out + ".tmp"))
    c.check(ok, "%s: %s" % (os.path.basename(tool), name), "exit 2, one line '%s...%s%s'" % (prefix, where, pattern),
            "exact", "exit %d, %s" % (code, err_lines))


with open("valid.pslg", "w") as f:
    f.write(SQUARE)
code, out, err = mt.run([mt.MESHGEN, "valid.pslg", "valid.tri", "--quiet"])
c.check(code == 0 and out == "" and os.path.exists("valid.tri"), "meshgen accepts the valid base case (quiet)",
        "exit 0, no stdout", "exact", "exit %d, stdout %r" % (code, out))
with open("valid_tri.tri", "w") as f:
    f.write(TRI)
code, out, err = mt.run([mt.TRI2QUAD, "valid_tri.tri", "valid.quad", "--quiet"])
c.check(code == 0 and out == "" and os.path.exists("valid.quad"), "tri2quad accepts the valid base case (quiet)",
        "exit 0, no stdout", "exact", "exit %d, stdout %r" % (code, out))
for case in MESHGEN_CASES:
    run_case(mt.MESHGEN, "pslg", "tri", *case)
for case in TRI2QUAD_CASES:
    run_case(mt.TRI2QUAD, "tri", "quad", *case)
c.finish()
