#!/usr/bin/python3
# pakfsi-test: timeout=60
"""Outputs round trip: tools_write_outputs (json_writer, csv_writer, results_hdf5) writes a
2-step results.h5/xdmf, a summary.json and a history.csv; this test reads them back with h5py,
json, csv and xml.etree and checks every value, the XDMF structure, and every HDF5 path and
dimension the XDMF references. Then it runs the writer again in --restart mode (results_reopen
with last_step=1, csv_reopen with keep_rows=2, step 2 and row 3 written again) and checks that
the files hold exactly the same values (a restart that failed to drop step 2 or row 3 would
either stop with an error or leave 4 rows; one that kept the mesh only step 2 lived on would
stop with 'mesh bar is already in the file', as pakfsi's restart did before 2026-12-21 when a
run was killed between an output step and its checkpoint).
Reference: the formulas the writer uses (see tests/tools/write_outputs.f90), exact equality
(17 significant digits round-trip a float64 exactly); tolerance 0.
"""

import csv
import json
import math
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

BUILD = os.environ.get("PAKFSI_BUILD", "build/release")
WRITER = os.path.join(BUILD, "tests", "tools_write_outputs")
TMP = os.environ.get("PAKFSI_TMP", ".")

failures = []


def check(condition, what, expected, measured):
    """Record and print one check: what, the reference, the measured value."""
    status = "ok  " if condition else "FAIL"
    print(f"{status} {what}: expected {expected}, measured {measured}")
    if not condition:
        failures.append(what)


# ---- expected data (the writer's formulas) ---------------------------------------------------

def quad_mesh():
    """Coordinates (9, 2), 0-based connectivity (4, 4) and marker (9,) of the 2x2 mesh."""
    xy = np.array([[0.5 * i, 0.5 * j] for j in range(3) for i in range(3)])
    nid = lambda i, j: i + 3 * j
    conn = np.array([[nid(i, j), nid(i + 1, j), nid(i + 1, j + 1), nid(i, j + 1)]
                     for j in range(2) for i in range(2)], dtype=np.int32)
    marker = np.array([0 if (i, j) == (1, 1) else 1 for j in range(3) for i in range(3)])
    return xy, conn, marker


def bar_mesh():
    """Coordinates (6, 2) and 0-based connectivity (2, 4) of the second mesh."""
    xy = np.array([[2, 0], [3, 0], [4, 0], [2, 1], [3, 1], [4, 1]], dtype=float)
    conn = np.array([[0, 1, 4, 3], [1, 2, 5, 4]], dtype=np.int32)
    return xy, conn


def expected_step_fields(step):
    """{group: {field: array}} the writer puts into step `step`."""
    xy, _, _ = quad_mesh()
    s = float(step)
    x, y = xy[:, 0], xy[:, 1]
    fields = {"fluid": {"pressure": s * (x + 2 * y),
                        "velocity": np.column_stack([s * y, -s * x, np.zeros(9)]),
                        "area": np.full(4, 0.25)}}
    if step == 2:
        bxy, _ = bar_mesh()
        fields["solid"] = {"displacement": np.column_stack([0.1 * bxy[:, 0], 0.01 * bxy[:, 1],
                                                            np.zeros(6)]),
                           "stress": np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])}
    return fields


STEP_MESH = {"fluid": "quad2x2", "solid": "bar"}
CENTERS = {"pressure": "Node", "velocity": "Node", "area": "Cell", "displacement": "Node",
           "stress": "Cell"}


# ---- HDF5 ------------------------------------------------------------------------------------

def text(value):
    """str of an h5py string attribute (bytes or str)."""
    return value.decode() if isinstance(value, bytes) else str(value)


def check_h5(path, label):
    """Every dataset, shape, dtype and value of results.h5."""
    with h5py.File(path, "r") as f:
        xy, conn, marker = quad_mesh()
        bxy, bconn = bar_mesh()
        for name, cxy, cconn in (("quad2x2", xy, conn), ("bar", bxy, bconn)):
            c = f[f"meshes/{name}/coordinates"]
            k = f[f"meshes/{name}/connectivity"]
            check(c.shape == cxy.shape and c.dtype == np.float64, f"{label} {name} coordinates "
                  "shape/dtype", f"{cxy.shape} float64", f"{c.shape} {c.dtype}")
            check(np.array_equal(c[()], cxy), f"{label} {name} coordinates values", "exact",
                  f"max |diff| {np.max(np.abs(c[()] - cxy)):.3g}")
            check(k.shape == cconn.shape and k.dtype == np.int32, f"{label} {name} connectivity "
                  "shape/dtype", f"{cconn.shape} int32", f"{k.shape} {k.dtype}")
            check(np.array_equal(k[()], cconn), f"{label} {name} connectivity (0-based)",
                  cconn.tolist(), k[()].tolist())
        m = f["meshes/quad2x2/node_marker"]
        check(m.dtype == np.int32 and np.array_equal(m[()], marker), f"{label} node_marker",
              marker.tolist(), m[()].tolist())
        check("node_marker" not in f["meshes/bar"], f"{label} bar has no node_marker", "absent",
              "present" if "node_marker" in f["meshes/bar"] else "absent")
        steps = sorted(f["steps"])
        check(steps == ["000001", "000002"], f"{label} step groups", ["000001", "000002"], steps)
        for step in (1, 2):
            g = f[f"steps/{step:06d}"]
            check(g.attrs["time"] == 0.5 * step and g.attrs["time"].dtype == np.float64,
                  f"{label} step {step} time [s]", 0.5 * step, g.attrs["time"])
            check(int(g.attrs["step"]) == step and g.attrs["step"].dtype == np.int32,
                  f"{label} step {step} step attribute", step, g.attrs["step"])
            want = expected_step_fields(step)
            check(sorted(g) == sorted(want), f"{label} step {step} groups", sorted(want),
                  sorted(g))
            for group, fields in want.items():
                if group not in g:
                    continue
                check(text(g[group].attrs["mesh"]) == STEP_MESH[group],
                      f"{label} step {step} {group} mesh attribute", STEP_MESH[group],
                      text(g[group].attrs["mesh"]))
                for name, values in fields.items():
                    d = g[group].get(name)
                    if d is None:
                        check(False, f"{label} /steps/{step:06d}/{group}/{name}", "exists",
                              "missing")
                        continue
                    check(d.shape == values.shape and d.dtype == np.float64,
                          f"{label} {group}/{name} shape/dtype", f"{values.shape} float64",
                          f"{d.shape} {d.dtype}")
                    check(d.shape == values.shape and np.array_equal(d[()], values),
                          f"{label} step {step} {group}/{name} values", "exact (tolerance 0)",
                          "equal" if d.shape == values.shape and np.array_equal(d[()], values)
                          else d[()].tolist())
                    check(text(d.attrs["center"]) == CENTERS[name], f"{label} {name} center",
                          CENTERS[name], text(d.attrs["center"]))


# ---- XDMF ------------------------------------------------------------------------------------

H5_TYPES = {("Float", "8"): np.float64, ("Int", "4"): np.int32}


def check_data_item(item, xdmf_dir, where, label):
    """A DataItem: HDF format, file:path exists, Dimensions and NumberType/Precision match."""
    fmt = item.get("Format")
    ref = (item.text or "").strip()
    file_part, _, h5_path = ref.partition(":")
    ok = (fmt == "HDF" and file_part == "results.h5" and h5_path.startswith("/")
          and not os.path.isabs(file_part))
    check(ok, f"{label} {where} DataItem reference", "Format=HDF results.h5:/abs/path",
          f"Format={fmt} {ref}")
    if not ok:
        return None
    with h5py.File(os.path.join(xdmf_dir, file_part), "r") as f:
        if h5_path not in f:
            check(False, f"{label} {where} dataset {h5_path}", "exists", "missing")
            return None
        d = f[h5_path]
        dims = tuple(int(v) for v in item.get("Dimensions", "").split())
        check(dims == d.shape, f"{label} {h5_path} Dimensions", d.shape, dims)
        kind = (item.get("NumberType"), item.get("Precision"))
        check(H5_TYPES.get(kind) == d.dtype, f"{label} {h5_path} NumberType/Precision",
              d.dtype, kind)
        return d.shape


def check_xdmf(path, label, expected_times):
    """XDMF 3 structure as ParaView's Xdmf3 reader reads it, and every referenced dataset."""
    root = ET.parse(path).getroot()
    xdmf_dir = os.path.dirname(path)
    check(root.tag == "Xdmf" and root.get("Version") == "3.0", f"{label} root element",
          "Xdmf Version=3.0", f"{root.tag} Version={root.get('Version')}")
    domains = root.findall("Domain")
    check(len(domains) == 1, f"{label} Domain count", 1, len(domains))
    temporal = domains[0].findall("Grid")
    check(len(temporal) == 1 and temporal[0].get("GridType") == "Collection"
          and temporal[0].get("CollectionType") == "Temporal", f"{label} top grid",
          "one Collection/Temporal grid", [(g.get("GridType"), g.get("CollectionType"))
                                           for g in temporal])
    steps = temporal[0].findall("Grid")
    times = [float(s.find("Time").get("Value")) if s.find("Time") is not None else None
             for s in steps]
    check(times == expected_times, f"{label} step times [s]", expected_times, times)
    for k, step in enumerate(steps, start=1):
        check(step.get("GridType") == "Collection" and step.get("CollectionType") == "Spatial",
              f"{label} step {k} grid", "Collection/Spatial",
              f"{step.get('GridType')}/{step.get('CollectionType')}")
        grids = step.findall("Grid")
        want = expected_step_fields(k)
        check(sorted(g.get("Name") for g in grids) == sorted(want), f"{label} step {k} grids",
              sorted(want), sorted(g.get("Name") for g in grids))
        for grid in grids:
            check_uniform_grid(grid, xdmf_dir, f"step {k} {grid.get('Name')}", label,
                               want.get(grid.get("Name"), {}))


def check_uniform_grid(grid, xdmf_dir, where, label, fields):
    """Topology, Geometry and Attributes of one Uniform grid."""
    check(grid.get("GridType") == "Uniform", f"{label} {where} GridType", "Uniform",
          grid.get("GridType"))
    topo, geom = grid.find("Topology"), grid.find("Geometry")
    if topo is None or geom is None:
        check(False, f"{label} {where} Topology and Geometry", "present", "missing")
        return
    check(topo.get("TopologyType") == "Quadrilateral", f"{label} {where} TopologyType",
          "Quadrilateral", topo.get("TopologyType"))
    conn_shape = check_data_item(topo.find("DataItem"), xdmf_dir, where + " topology", label)
    n_elem = int(topo.get("NumberOfElements", "-1"))
    check(conn_shape is not None and conn_shape == (n_elem, 4), f"{label} {where} "
          "NumberOfElements vs connectivity", f"({n_elem}, 4)", conn_shape)
    check(geom.get("GeometryType") == "XY", f"{label} {where} GeometryType", "XY",
          geom.get("GeometryType"))
    xy_shape = check_data_item(geom.find("DataItem"), xdmf_dir, where + " geometry", label)
    if conn_shape is None or xy_shape is None:
        return
    n_nodes = xy_shape[0]
    names = []
    for attr in grid.findall("Attribute"):
        name, center, atype = attr.get("Name"), attr.get("Center"), attr.get("AttributeType")
        names.append(name)
        shape = check_data_item(attr.find("DataItem"), xdmf_dir, f"{where} {name}", label)
        count = n_nodes if center == "Node" else n_elem if center == "Cell" else None
        expected = (count,) if atype == "Scalar" else (count, 3) if atype == "Vector" else None
        check(count is not None and expected is not None and shape == expected,
              f"{label} {where} {name} ({atype}, {center})", expected, shape)
    want = sorted(fields) + (["node_marker"] if where.endswith("fluid") else [])
    check(sorted(names) == sorted(want), f"{label} {where} attributes", sorted(want),
          sorted(names))


# ---- JSON and CSV ----------------------------------------------------------------------------

EXPECTED_JSON = {
    "case": 'demo "quoted" back\\slash',
    "tab\tkey": 1.5,
    "dofs": 27,
    "converged": True,
    "arrested": False,
    "drag": 1.0 / 3.0,
    "forces": {"lift": -2.5e-7, "history": [1.0, 0.1, 1.0e-20],
               "detail": {"big": 1.0e300, "bad": None, "limits": [None, 2.0, None]}},
    "empty": {},
    "no_values": [],
}


def check_json(path, label):
    """summary.json parses, equals the expected tree exactly, has no .tmp left behind."""
    with open(path, encoding="utf-8") as handle:
        raw = handle.read()
    doc = json.loads(raw)
    check(doc == EXPECTED_JSON, f"{label} summary.json tree", "exact tree (null for NaN/Inf)",
          "equal" if doc == EXPECTED_JSON else doc)
    check(list(doc) == list(EXPECTED_JSON), f"{label} key order", list(EXPECTED_JSON), list(doc))
    check(isinstance(doc["dofs"], int), f"{label} dofs is an integer", "int",
          type(doc["dofs"]).__name__)
    digits = len(raw.split('"drag": ')[1].split("E")[0].replace(".", "").lstrip("-"))
    check(digits == 17, f"{label} significant digits of a real", 17, digits)
    check(not os.path.exists(path + ".tmp"), f"{label} no summary.json.tmp left", "absent",
          "present" if os.path.exists(path + ".tmp") else "absent")


EXPECTED_CSV = [["time", "dt", "newton_iterations", "drag"],
                [0.5, 0.5, 3.0, 1.0 / 3.0], [1.0, 0.5, 4.0, -1.0e-300],
                [1.5, 0.5, 2.0, 12345.678901234567]]


def check_csv(path, label):
    """history.csv: header, 3 rows, exact values, no padding."""
    with open(path, newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    check(rows[0] == EXPECTED_CSV[0], f"{label} csv header", EXPECTED_CSV[0], rows[0])
    check(len(rows) == 4, f"{label} csv line count", 4, len(rows))
    values = [[float(v) for v in r] for r in rows[1:]]
    check(values == EXPECTED_CSV[1:], f"{label} csv values", "exact", values)
    padded = any(v != v.strip() for r in rows for v in r)
    check(not padded, f"{label} csv fields unpadded", "no blanks", "blanks" if padded else "none")


def run_writer(out_dir, *args):
    """Run the Fortran writer; return its stdout (fails the test on a non-zero exit)."""
    proc = subprocess.run([WRITER, out_dir, *args], capture_output=True, text=True, check=False)
    sys.stdout.write(proc.stdout + proc.stderr)
    check(proc.returncode == 0, f"tools_write_outputs {' '.join(args) or '(fresh)'} exit code",
          0, proc.returncode)
    return proc.stdout


def check_all(out_dir, label, stdout):
    """Every check on one output folder."""
    check("json nonfinite count = 3" in stdout, f"{label} json_nonfinite_count", 3,
          stdout.strip().splitlines()[-1] if stdout.strip() else "(no output)")
    check_h5(os.path.join(out_dir, "results.h5"), label)
    check_xdmf(os.path.join(out_dir, "results.xdmf"), label, [0.5, 1.0])
    check_json(os.path.join(out_dir, "summary.json"), label)
    check_csv(os.path.join(out_dir, "history.csv"), label)


def main():
    """Fresh run, checks; restart run, same checks."""
    if not os.access(WRITER, os.X_OK):
        print(f"*ERROR in test_outputs: {WRITER} not built (make -C tests)")
        return 1
    out_dir = os.path.join(TMP, "out")
    os.makedirs(out_dir, exist_ok=True)
    check_all(out_dir, "fresh", run_writer(out_dir))
    check_all(out_dir, "restart", run_writer(out_dir, "--restart"))
    print(f"{len(failures)} check(s) failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
