#!/usr/bin/python3
# pakfsi-test: timeout=60
"""scripts/numdiff.py: a passing case per file type, and each failure class exits 1.

Reference: the pass rule |out - ref| <= atol + rtol * S (S = max |ref| of a CSV column or HDF5
dataset, |ref| of a JSON number). Cases are built so that one entry sits just inside or just
outside its tolerance; the printed worst entry must name it, with its ref and out values.
"""

import json
import os
import subprocess
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from exit_case import check_exit_case  # noqa: E402

ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
NUMDIFF = os.path.join(ROOT, "scripts", "numdiff.py")
TMP = os.environ.get("PAKFSI_TMP", ".")
failures = []


def write(name, text):
    """Write a text file under TMP; return its path."""
    path = os.path.join(TMP, name)
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)
    return path


def write_h5(name, datasets, attrs=None):
    """Write an HDF5 file {path: array} (+ {path: {attr: value}}) under TMP; return its path."""
    path = os.path.join(TMP, name)
    with h5py.File(path, "w") as f:
        for key, value in datasets.items():
            f[key] = value
        for key, values in (attrs or {}).items():
            for attr, value in values.items():
                f[key].attrs[attr] = value
    return path


def numdiff(*args):
    """Run numdiff; return (exit code, output)."""
    proc = subprocess.run([sys.executable, NUMDIFF, *args], capture_output=True, text=True,
                          check=False)
    return proc.returncode, proc.stdout + proc.stderr


def case(what, args, expected_code, must_contain=()):
    """Run one case and check its exit code and the text it must print."""
    code, out = numdiff(*args)
    check_exit_case(what, code, out, expected_code, must_contain, failures)


def main():
    """All cases."""
    ref_csv = write("ref.csv", "time,drag,lift\n0.5,100.0,1.0\n1.0,200.0,-2.0\n")
    # drag: S = 200, rtol 1e-3 -> allowed 0.2; 200.15 passes (diff 0.15), 200.3 fails (0.3).
    case("csv within tolerance", [ref_csv, write("ok.csv", "time,lift,drag\n0.5,1.0,100.0\n"
                                                 "1.0,-2.0,200.15\n"), "--rtol", "1e-3"], 0,
         ["PASS", "column drag row 2"])
    case("csv value out of tolerance", [ref_csv, write("far.csv", "time,drag,lift\n0.5,100.0,"
                                                       "1.0\n1.0,200.3,-2.0\n"), "--rtol", "1e-3"],
         1, ["worst: column drag row 2: ref=200.0 out=200.3", "allowed=0.2"])
    case("csv --col loosens one column", [ref_csv, os.path.join(TMP, "far.csv"), "--rtol", "1e-3",
                                          "--col", "drag=1e-2,0"], 0, ["PASS"])
    case("csv --ignore skips a column", [ref_csv, os.path.join(TMP, "far.csv"), "--rtol", "1e-3",
                                         "--ignore", "drag"], 0, ["PASS"])
    case("csv missing file", [ref_csv, os.path.join(TMP, "nothere.csv")], 1,
         ["OUT file missing"])
    case("csv empty file", [ref_csv, write("empty.csv", "")], 1, ["OUT file empty"])
    case("csv missing column", [ref_csv, write("nocol.csv", "time,drag\n0.5,100\n1.0,200\n")], 1,
         ["column 'lift' missing in OUT"])
    case("csv NaN", [ref_csv, write("nan.csv", "time,drag,lift\n0.5,nan,1.0\n1.0,200,-2\n")], 1,
         ["column drag row 1: non-finite"])
    case("csv row count (shape) mismatch", [ref_csv, write("short.csv", "time,drag,lift\n"
                                                           "0.5,100,1\n")], 1, ["shape mismatch"])
    case("csv non-numeric cell", [ref_csv, write("text.csv", "time,drag,lift\n0.5,abc,1\n"
                                                 "1.0,200,-2\n")], 1, ["not a number: 'abc'"])

    ref = {"drag": 5.57, "name": "dfg", "ok": True, "forces": {"lift": 0.0106, "cd": [1.0, 2.0]},
           "timing": {"solve_s": 1.0}}
    ref_json = write("ref.json", json.dumps(ref))

    def variant(fname, **changes):
        doc = json.loads(json.dumps(ref))
        for path, value in changes.items():
            node = doc
            keys = path.split("__")
            for key in keys[:-1]:
                node = node[key]
            if value is KeyError:
                del node[keys[-1]]
            else:
                node[keys[-1]] = value
        return write(fname, json.dumps(doc).replace('"__nan__"', "NaN"))

    # drag: S = |5.57|, rtol 1e-4 -> allowed 5.57e-4.
    case("json within tolerance (timing ignored)",
         [ref_json, variant("ok.json", drag=5.5704, timing__solve_s=9.0), "--rtol", "1e-4",
          "--ignore", "timing.*"], 0, ["PASS"])
    case("json value out of tolerance", [ref_json, variant("far.json", drag=5.571), "--rtol",
                                         "1e-4"], 1, ["worst: drag: ref=5.57 out=5.571"])
    case("json timing not ignored fails", [ref_json, variant("time.json", timing__solve_s=9.0)],
         1, ["timing.solve_s"])
    case("json --keys scale", [ref_json, variant("lift.json", forces__lift=0.0107), "--keys",
                               "forces.lift=0,1e-3"], 0, ["PASS"])
    case("json missing key", [ref_json, variant("nokey.json", forces__lift=KeyError)], 1,
         ["key 'forces.lift' missing in OUT"])
    case("json null (NaN written by json_writer)", [ref_json, variant("null.json",
                                                                      forces__lift=None)], 1,
         ["forces.lift: null"])
    case("json NaN literal", [ref_json, variant("nan.json", drag="__nan__")], 1,
         ["drag: non-finite"])
    case("json string differs", [ref_json, variant("str.json", name="other")], 1,
         ["name: string differs"])
    case("json boolean differs", [ref_json, variant("bool.json", ok=False)], 1,
         ["ok: boolean differs"])
    case("json array length (shape) mismatch", [ref_json, variant("arr.json",
                                                                  forces__cd=[1.0])], 1,
         ["forces.cd: shape mismatch"])
    case("json empty file", [ref_json, write("empty.json", "")], 1, ["OUT file empty"])

    base = {"steps/000001/fluid/p": np.array([1.0, 2.0, 4.0]),
            "meshes/m/connectivity": np.array([[0, 1, 2, 3]], dtype=np.int32)}
    attrs = {"steps/000001": {"time": 0.5}}
    ref_h5 = write_h5("ref.h5", base, attrs)
    near = dict(base, **{"steps/000001/fluid/p": np.array([1.0, 2.0 + 3e-6, 4.0])})
    far = dict(base, **{"steps/000001/fluid/p": np.array([1.0, 2.0 + 5e-6, 4.0])})
    # p: S = 4, rtol 1e-6 -> allowed 4e-6: diff 3e-6 passes, 5e-6 fails.
    case("h5 within tolerance", [ref_h5, write_h5("ok.h5", near, attrs)], 0, ["PASS"])
    case("h5 value out of tolerance", [ref_h5, write_h5("far.h5", far, attrs)], 1,
         ["worst: /steps/000001/fluid/p[1]: ref=2.0 out=2.000005", "allowed=4e-06"])
    case("h5 attribute out of tolerance", [ref_h5, write_h5("attr.h5", base,
                                                            {"steps/000001": {"time": 0.6}})], 1,
         ["/steps/000001@time"])
    case("h5 missing dataset", [ref_h5, write_h5("miss.h5", {"meshes/m/connectivity":
                                                             base["meshes/m/connectivity"]},
                                                 {})], 1, ["/steps missing in OUT"])
    case("h5 shape mismatch", [ref_h5, write_h5("shape.h5", dict(base, **{
        "steps/000001/fluid/p": np.array([1.0, 2.0])}), attrs)], 1, ["shape mismatch: (3,)"])
    case("h5 NaN", [ref_h5, write_h5("nan.h5", dict(base, **{
        "steps/000001/fluid/p": np.array([1.0, np.nan, 4.0])}), attrs)], 1, ["non-finite"])
    case("h5 empty file", [ref_h5, write("empty.h5", "")], 1, ["OUT file empty"])
    case("bad --col syntax exits 2", [ref_csv, ref_csv, "--col", "drag"], 2,
         ["*ERROR in numdiff"])

    print(f"{len(failures)} case(s) failed: {failures}" if failures else "all cases passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
