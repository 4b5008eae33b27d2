#!/usr/bin/python3
"""numdiff: compare a result file with its reference, number by number, with a tolerance.

  numdiff.py REF OUT [--rtol R] [--atol A] [--col NAME=RTOL,ATOL ...]
                     [--keys PATTERN=RTOL,ATOL[,SCALE] ...] [--ignore PATTERN ...]

A number passes when |out - ref| <= atol + rtol * S, with S the reference's scale:
  .csv   columns matched by header name; S = max |ref| of the column
  .json  numeric leaves matched by key path (e.g. forces.lift, forces.history[2]); S = |ref| of
         the number, or max |ref| of a numeric array, or the SCALE given with --keys;
         strings, booleans and nulls must be equal in kind and value (null = a non-finite number:
         always fails), arrays must have equal lengths
  .h5    every dataset and attribute of REF (path, or path@attribute) must exist in OUT with the
         same shape; S = max |ref| of the dataset; string data must be equal
--col NAME=RTOL,ATOL sets the tolerance of a CSV column or an HDF5 dataset path; --keys does the
same for JSON key paths (fnmatch patterns, e.g. 'forces.*'); --ignore PATTERN skips matching
columns / key paths / dataset paths (e.g. 'timing.*'). Extra entries in OUT are reported, not
failed.
Fails (exit 1) on a missing or empty file, a missing column / key / dataset, a shape or length
mismatch, NaN or Inf in either file, a non-numeric cell, or a number out of tolerance; then prints
the failures and the worst entry (where, ref, out, |diff|, allowed). Exit 0 with a one-line
summary when everything passes; exit 2 on a bad command line.
Defaults: --rtol 1e-6 --atol 0.
"""

import argparse
import csv
import fnmatch
import json
import math
import os
import sys

DEFAULT_RTOL = 1.0e-6
DEFAULT_ATOL = 0.0
MAX_LISTED_FAILURES = 10      # failure lines printed before "... and N more"
EXIT_PASS, EXIT_FAIL, EXIT_USAGE = 0, 1, 2


class Tolerance:
    """rtol, atol and an optional fixed scale S for one entry."""

    def __init__(self, rtol, atol, scale=None):
        self.rtol = rtol
        self.atol = atol
        self.scale = scale

    def allowed(self, scale):
        """Largest |diff| accepted for a reference scale S."""
        s = self.scale if self.scale is not None else scale
        return self.atol + self.rtol * s


class Comparison:
    """Collects failures, warnings, the count of numbers compared and the worst entry."""

    def __init__(self, options):
        self.options = options
        self.failures = []
        self.warnings = []
        self.n_numbers = 0
        self.worst = None          # (ratio, where, ref, out, diff, allowed)

    def fail(self, text):
        """Record a failure that is not a number out of tolerance."""
        self.failures.append(text)

    def warn(self, text):
        """Record something worth telling that does not fail the comparison."""
        self.warnings.append(text)

    def number(self, where, ref, out, scale, tol):
        """Compare one number pair; return True when it passes."""
        self.n_numbers += 1
        if not (math.isfinite(ref) and math.isfinite(out)):
            self.fail(f"{where}: non-finite value (ref={ref!r}, out={out!r})")
            return False
        diff = abs(out - ref)
        allowed = tol.allowed(scale)
        if diff == 0.0:
            ratio = 0.0
        elif allowed > 0.0:
            ratio = diff / allowed
        else:
            ratio = math.inf
        if self.worst is None or ratio > self.worst[0]:
            self.worst = (ratio, where, ref, out, diff, allowed)
        if diff > allowed:
            self.fail(f"{where}: ref={ref!r} out={out!r} |diff|={diff:.6g} > allowed={allowed:.6g}")
            return False
        return True

    def worst_line(self):
        """Text of the worst entry (the largest |diff| / allowed)."""
        if self.worst is None:
            return "worst: none (no numbers compared)"
        ratio, where, ref, out, diff, allowed = self.worst
        return (f"worst: {where}: ref={ref!r} out={out!r} |diff|={diff:.6g} "
                f"allowed={allowed:.6g} (|diff|/allowed={ratio:.3g})")


def parse_tolerance_spec(spec, with_scale):
    """Split 'NAME=RTOL,ATOL[,SCALE]' into (NAME, Tolerance); raise ValueError when malformed."""
    name, sep, values = spec.rpartition("=")
    if not sep or not name:
        raise ValueError(f"expected NAME=RTOL,ATOL, got {spec!r}")
    parts = [float(v) for v in values.split(",")]
    if len(parts) == 2:
        return name, Tolerance(parts[0], parts[1])
    if with_scale and len(parts) == 3:
        return name, Tolerance(parts[0], parts[1], parts[2])
    raise ValueError(f"expected RTOL,ATOL{'[,SCALE]' if with_scale else ''} in {spec!r}")


class Options:
    """Tolerances and ignore patterns of one comparison."""

    def __init__(self, rtol=DEFAULT_RTOL, atol=DEFAULT_ATOL, columns=None, keys=None,
                 ignore=None):
        self.default = Tolerance(rtol, atol)
        self.columns = dict(columns or {})     # exact CSV column / HDF5 path -> Tolerance
        self.keys = dict(keys or {})           # fnmatch pattern of JSON key path -> Tolerance
        self.ignore = list(ignore or [])       # fnmatch patterns

    def ignored(self, where):
        """True when an entry name matches an --ignore pattern."""
        return any(fnmatch.fnmatchcase(where, pattern) for pattern in self.ignore)

    def column_tolerance(self, name):
        """Tolerance of a CSV column or HDF5 dataset path."""
        return self.columns.get(name, self.default)

    def key_tolerance(self, path):
        """Tolerance of a JSON key path (first matching --keys pattern, else the default)."""
        for pattern, tol in self.keys.items():
            if fnmatch.fnmatchcase(path, pattern):
                return tol
        return self.default


# ---- CSV -------------------------------------------------------------------------------------

def read_csv(path, result):
    """Return (header, rows) of a CSV file, or None after recording why it cannot be used."""
    with open(path, newline="", encoding="utf-8") as handle:
        rows = [row for row in csv.reader(handle) if row]
    if not rows:
        result.fail(f"{path}: no header line")
        return None
    header, data = [h.strip() for h in rows[0]], rows[1:]
    if len(set(header)) != len(header):
        result.fail(f"{path}: duplicate column names in header")
        return None
    for number, row in enumerate(data, start=2):
        if len(row) != len(header):
            result.fail(f"{path}:{number}: {len(row)} fields for {len(header)} columns")
            return None
    return header, data


def parse_cell(text, where, result):
    """Float value of a CSV cell, or None (recorded as a failure) when it is not a number."""
    try:
        return float(text)
    except ValueError:
        result.fail(f"{where}: not a number: {text!r}")
        return None


def compare_csv(ref_path, out_path, result):
    """Compare two CSV tables column by column (S = max |ref| of the column)."""
    ref_table = read_csv(ref_path, result)
    out_table = read_csv(out_path, result)
    if ref_table is None or out_table is None:
        return
    (ref_header, ref_rows), (out_header, out_rows) = ref_table, out_table
    if not ref_rows:
        result.fail(f"{ref_path}: no data rows")
        return
    if len(ref_rows) != len(out_rows):
        result.fail(f"shape mismatch: {len(ref_rows)} data rows in REF, {len(out_rows)} in OUT")
        return
    for extra in sorted(set(out_header) - set(ref_header)):
        result.warn(f"column {extra!r} only in OUT")
    for ref_col, name in enumerate(ref_header):
        if result.options.ignored(name):
            continue
        if name not in out_header:
            result.fail(f"column {name!r} missing in OUT")
            continue
        out_col = out_header.index(name)
        tol = result.options.column_tolerance(name)
        ref_values = [parse_cell(r[ref_col], f"REF {name}[{i}]", result)
                      for i, r in enumerate(ref_rows)]
        out_values = [parse_cell(r[out_col], f"OUT {name}[{i}]", result)
                      for i, r in enumerate(out_rows)]
        finite = [abs(v) for v in ref_values if v is not None and math.isfinite(v)]
        scale = max(finite) if finite else 0.0
        for i, (a, b) in enumerate(zip(ref_values, out_values)):
            if a is not None and b is not None:
                result.number(f"column {name} row {i + 1}", a, b, scale, tol)


# ---- JSON ------------------------------------------------------------------------------------

def is_number(value):
    """True for a JSON number (int or float, not bool)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def kind_of(value):
    """JSON kind name of a Python value from json.load."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "boolean"
    if is_number(value):
        return "number"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list):
        return "array"
    return "object"


def compare_json_values(path, ref, out, result):
    """Compare two JSON values recursively at key path `path`."""
    if result.options.ignored(path):
        return
    where = path or "(top)"
    ref_kind, out_kind = kind_of(ref), kind_of(out)
    if ref_kind == "null" or out_kind == "null":
        result.fail(f"{where}: null (a non-finite number) in "
                    + ("REF and OUT" if ref_kind == out_kind == "null"
                       else "REF" if ref_kind == "null" else "OUT"))
        return
    if ref_kind != out_kind:
        result.fail(f"{where}: {ref_kind} in REF, {out_kind} in OUT")
        return
    if ref_kind == "object":
        for key in sorted(set(out) - set(ref)):
            result.warn(f"key {join_key(path, key)!r} only in OUT")
        for key, value in ref.items():
            sub = join_key(path, key)
            if key not in out:
                if not result.options.ignored(sub):
                    result.fail(f"key {sub!r} missing in OUT")
                continue
            compare_json_values(sub, value, out[key], result)
    elif ref_kind == "array":
        compare_json_arrays(path, ref, out, result)
    elif ref_kind == "number":
        tol = result.options.key_tolerance(path)
        result.number(where, float(ref), float(out), abs(float(ref)), tol)
    elif ref != out:
        result.fail(f"{where}: {ref_kind} differs: ref={ref!r} out={out!r}")


def compare_json_arrays(path, ref, out, result):
    """Compare two JSON arrays; a numeric array uses its max |ref| as scale S."""
    if len(ref) != len(out):
        result.fail(f"{path}: shape mismatch: {len(ref)} entries in REF, {len(out)} in OUT")
        return
    if ref and all(is_number(v) for v in ref) and all(is_number(v) for v in out):
        tol = result.options.key_tolerance(path)
        scale = max(abs(float(v)) for v in ref)
        for i, (a, b) in enumerate(zip(ref, out)):
            result.number(f"{path}[{i}]", float(a), float(b), scale, tol)
        return
    for i, (a, b) in enumerate(zip(ref, out)):
        compare_json_values(f"{path}[{i}]", a, b, result)


def join_key(path, key):
    """Key path of member `key` under `path` (dot separated)."""
    return f"{path}.{key}" if path else str(key)


def nonstandard_constant(token):
    """json.load hook: NaN / Infinity literals are not JSON; keep them as non-finite floats."""
    return float(token.replace("Infinity", "inf"))


def compare_json(ref_path, out_path, result):
    """Compare two JSON documents key path by key path."""
    docs = []
    for label, path in (("REF", ref_path), ("OUT", out_path)):
        try:
            with open(path, encoding="utf-8") as handle:
                docs.append(json.load(handle, parse_constant=nonstandard_constant))
        except json.JSONDecodeError as err:
            result.fail(f"{label} {path}: not valid JSON: {err}")
            return
    compare_json_values("", docs[0], docs[1], result)


# ---- HDF5 ------------------------------------------------------------------------------------

def compare_arrays(where, ref, out, tol, result):
    """Compare two numpy arrays of equal shape (numeric: S = max |ref|; else equality)."""
    import numpy as np
    if ref.shape != out.shape:
        result.fail(f"{where}: shape mismatch: {ref.shape} in REF, {out.shape} in OUT")
        return
    numeric = (np.issubdtype(ref.dtype, np.number) and np.issubdtype(out.dtype, np.number)
               and not np.issubdtype(ref.dtype, np.complexfloating))
    if not numeric:
        if ref.dtype.kind != out.dtype.kind or not np.array_equal(ref, out):
            result.fail(f"{where}: non-numeric data differ")
        return
    ref_f = ref.astype(np.float64).ravel()
    out_f = out.astype(np.float64).ravel()
    bad = ~(np.isfinite(ref_f) & np.isfinite(out_f))
    if bad.any():
        i = int(np.argmax(bad))
        result.fail(f"{where}: {int(bad.sum())} non-finite value(s), first at flat index {i} "
                    f"(ref={ref_f[i]!r}, out={out_f[i]!r})")
        return
    if ref_f.size == 0:
        return
    scale = float(np.max(np.abs(ref_f)))
    diff = np.abs(out_f - ref_f)
    allowed = tol.allowed(scale)
    i = int(np.argmax(diff))
    index = np.unravel_index(i, ref.shape) if ref.ndim else ()
    # Count every element; report the worst one (and every failing dataset once).
    result.n_numbers += ref_f.size - 1
    result.number(f"{where}{list(index) if index else ''}", float(ref_f[i]), float(out_f[i]),
                  scale, tol)
    n_bad = int((diff > allowed).sum())
    if n_bad > 1:
        result.fail(f"{where}: {n_bad} of {ref_f.size} values out of tolerance")


def compare_attributes(where, ref_obj, out_obj, result):
    """Compare the attributes of two HDF5 objects (path@name)."""
    import numpy as np
    for name in sorted(set(out_obj.attrs) - set(ref_obj.attrs)):
        result.warn(f"attribute {where}@{name} only in OUT")
    for name in ref_obj.attrs:
        label = f"{where}@{name}"
        if result.options.ignored(label):
            continue
        if name not in out_obj.attrs:
            result.fail(f"attribute {label} missing in OUT")
            continue
        compare_arrays(label, np.asarray(ref_obj.attrs[name]), np.asarray(out_obj.attrs[name]),
                       result.options.column_tolerance(label), result)


def compare_h5(ref_path, out_path, result):
    """Compare every dataset and attribute of REF with OUT (matched by path)."""
    try:
        import h5py
    except ImportError:
        result.fail("h5py is not available (run with /usr/bin/python3)")
        return
    try:
        ref_file, out_file = h5py.File(ref_path, "r"), h5py.File(out_path, "r")
    except OSError as err:
        result.fail(f"cannot open as HDF5: {err}")
        return
    with ref_file, out_file:
        entries = []
        ref_file.visititems(lambda name, obj: entries.append((name, obj)))
        out_names = set()
        out_file.visit(out_names.add)
        for extra in sorted(out_names - {name for name, _ in entries}):
            result.warn(f"/{extra} only in OUT")
        compare_attributes("/", ref_file, out_file, result)
        for name, ref_obj in entries:
            where = "/" + name
            if result.options.ignored(where):
                continue
            if name not in out_file:
                result.fail(f"{where} missing in OUT")
                continue
            out_obj = out_file[name]
            if isinstance(ref_obj, h5py.Dataset) != isinstance(out_obj, h5py.Dataset):
                result.fail(f"{where}: dataset in one file, group in the other")
                continue
            if isinstance(ref_obj, h5py.Dataset):
                compare_arrays(where, ref_obj[()], out_obj[()],
                               result.options.column_tolerance(where), result)
            compare_attributes(where, ref_obj, out_obj, result)


# ---- driver ----------------------------------------------------------------------------------

COMPARERS = {".csv": compare_csv, ".json": compare_json, ".h5": compare_h5, ".hdf5": compare_h5}


def compare_files(ref_path, out_path, options):
    """Compare OUT with REF; return the Comparison (its .failures empty when they agree)."""
    result = Comparison(options)
    kind = os.path.splitext(ref_path)[1].lower()
    if kind not in COMPARERS:
        result.fail(f"{ref_path}: unknown file type {kind!r} (expected .csv, .json, .h5)")
        return result
    for label, path in (("REF", ref_path), ("OUT", out_path)):
        if not os.path.isfile(path):
            result.fail(f"{label} file missing: {path}")
        elif os.path.getsize(path) == 0:
            result.fail(f"{label} file empty: {path}")
    if result.failures:
        return result
    COMPARERS[kind](ref_path, out_path, result)
    return result


def report(ref_path, out_path, result, stream=sys.stdout):
    """Print the outcome; return the exit code (0 pass, 1 fail)."""
    for text in result.warnings:
        print(f"numdiff: note: {text}", file=stream)
    if not result.failures:
        print(f"numdiff: PASS {out_path} vs {ref_path}: {result.n_numbers} numbers within "
              f"tolerance; {result.worst_line()}", file=stream)
        return EXIT_PASS
    print(f"numdiff: FAIL {out_path} vs {ref_path}: {len(result.failures)} failure(s)",
          file=stream)
    for text in result.failures[:MAX_LISTED_FAILURES]:
        print(f"  {text}", file=stream)
    if len(result.failures) > MAX_LISTED_FAILURES:
        print(f"  ... and {len(result.failures) - MAX_LISTED_FAILURES} more", file=stream)
    print(f"  {result.worst_line()}", file=stream)
    return EXIT_FAIL


def options_from_dict(spec):
    """Options from a tolerances.json entry {"rtol", "atol", "columns", "keys", "ignore"}.

    "columns" / "keys" map a name or pattern to {"rtol":.., "atol":.., "scale":..} or to
    [rtol, atol] (scale only for keys)."""
    def tol(value):
        if isinstance(value, dict):
            return Tolerance(float(value.get("rtol", spec.get("rtol", DEFAULT_RTOL))),
                             float(value.get("atol", spec.get("atol", DEFAULT_ATOL))),
                             value.get("scale"))
        return Tolerance(*[float(v) for v in value])
    return Options(rtol=float(spec.get("rtol", DEFAULT_RTOL)),
                   atol=float(spec.get("atol", DEFAULT_ATOL)),
                   columns={k: tol(v) for k, v in spec.get("columns", {}).items()},
                   keys={k: tol(v) for k, v in spec.get("keys", {}).items()},
                   ignore=spec.get("ignore", []))


def parse_arguments(argv):
    """Command line -> (ref, out, Options); exits 2 on a malformed tolerance."""
    parser = argparse.ArgumentParser(description="Numeric diff of .csv / .json / .h5 results.")
    parser.add_argument("ref", help="reference file")
    parser.add_argument("out", help="file to check")
    parser.add_argument("--rtol", type=float, default=DEFAULT_RTOL)
    parser.add_argument("--atol", type=float, default=DEFAULT_ATOL)
    parser.add_argument("--col", action="append", default=[], metavar="NAME=RTOL,ATOL")
    parser.add_argument("--keys", action="append", default=[], nargs="+",
                        metavar="PATTERN=RTOL,ATOL[,SCALE]")
    parser.add_argument("--ignore", action="append", default=[], nargs="+", metavar="PATTERN")
    args = parser.parse_args(argv)
    try:
        columns = dict(parse_tolerance_spec(s, False) for s in args.col)
        keys = dict(parse_tolerance_spec(s, True) for group in args.keys for s in group)
    except ValueError as err:
        print(f"*ERROR in numdiff: {err}", file=sys.stderr)
        sys.exit(EXIT_USAGE)
    ignore = [p for group in args.ignore for p in group]
    return args.ref, args.out, Options(args.rtol, args.atol, columns, keys, ignore)


def main(argv):
    """Run one comparison from the command line; return the exit code."""
    ref, out, options = parse_arguments(argv)
    return report(ref, out, compare_files(ref, out, options))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
