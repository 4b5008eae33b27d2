"""Shared helpers of the tests of scripts/plot_fields and scripts/animate (not a test itself):
the tiny FSI case they draw, running a script, and reading results.h5 independently of
scripts/pakfsi_results.py (plain h5py, so the scripts' reader is checked, not trusted).

The tiny case: inputs/examples/fsi_constriction_disk.dat (soft disk of radius 0.15 m carried
into a channel constriction) coarsened to MESH SIZE = 0.2 m and 3 steps of DT = 0.2 s (output
steps 1, 2, 3 at t = 0.2, 0.4, 0.6 s); the disk moves by about 0.4 m, over two of its fluid
element sizes, so a picture drawn at x0 instead of x0 + u is told apart. About 1 s.
"""

import os
import subprocess
import sys

import h5py
import numpy as np

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get("PAKFSI_ROOT", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "tests", "verification"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import pakfsi_run as run  # noqa: E402,F401  (re-exported: Checks, TestFailure, main_guard)

SOURCE_DECK = "inputs/examples/fsi_constriction_disk.dat"
TINY_EDITS = (("*MESH, SIZE=0.1, MIN_ANGLE=28", "*MESH, SIZE=0.2, MIN_ANGLE=28"),
              ("*TRANSIENT, DT=0.1, END=2.0", "*TRANSIENT, DT=0.2, END=0.6"))
TINY_STEPS = (1, 2, 3)                 # output steps of the tiny case
TINY_TIMES = (0.2, 0.4, 0.6)           # their times [s]
SOLID = "disk"                         # the deck's solid name
SCRIPT_TIMEOUT_S = 120.0               # one script call [s] (debug builds share the machine)


def tiny_run(out="run"):
    """Run the tiny case into folder `out` (relative to the current folder); return `out`."""
    deck = run.derive_deck(SOURCE_DECK, "tiny.dat", replace=TINY_EDITS)
    run.run_pakfsi([deck, "--out", out, "--quiet"])
    return out


def script(name, args):
    """Run scripts/<name> with `args`; return the CompletedProcess (text stdout / stderr)."""
    cmd = [os.path.join(ROOT, "scripts", name)] + [str(a) for a in args]
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=SCRIPT_TIMEOUT_S,
                              check=False, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired as err:
        raise run.TestFailure(f"{' '.join(cmd)} exceeded {SCRIPT_TIMEOUT_S:g} s") from err


def script_ok(name, args):
    """Run a script that must succeed; return its stdout (TestFailure with stderr otherwise)."""
    proc = script(name, args)
    if proc.returncode != 0:
        raise run.TestFailure(f"scripts/{name} {' '.join(map(str, args))} exited "
                              f"{proc.returncode}:\n{proc.stderr}")
    return proc.stdout


def h5_step(f, step):
    """The group /steps/<kkkkkk> of an open results.h5."""
    return f["steps"]["%06d" % step]


def h5_fluid_pressure(path, step):
    """Fluid nodal pressure (n,) [Pa] of output step `step`, read with plain h5py."""
    with h5py.File(path, "r") as f:
        return h5_step(f, step)["fluid"]["pressure"][:]


def h5_solid_deformed(path, solid, step):
    """x0 + u (n, 2) [m] and the connectivity (ne, 4) of a solid, read with plain h5py."""
    with h5py.File(path, "r") as f:
        mesh = f["meshes"]["solid_" + solid]
        u = h5_step(f, step)["solid_" + solid]["displacement"][:, :2]
        return mesh["coordinates"][:] + u, mesh["connectivity"][:], np.abs(u).max()


def outline_by_counting(conn):
    """Outline edges of a quad mesh by counting each undirected edge (a set of node pairs)."""
    count = {}
    for quad in conn.tolist():
        for a, b in zip(quad, quad[1:] + quad[:1]):
            key = (min(a, b), max(a, b))
            count[key] = count.get(key, 0) + 1
    return {edge for edge, n in count.items() if n == 1}


def colour_range(stdout, path_end):
    """(min, max) printed by plot_fields for the picture whose path ends with `path_end`."""
    for line in stdout.splitlines():
        if path_end in line and "colour range [" in line:
            lo, hi = line.split("colour range [")[1].split("]")[0].split(",")
            return float(lo), float(hi)
    raise run.TestFailure(f"no colour range line for {path_end} in:\n{stdout}")
