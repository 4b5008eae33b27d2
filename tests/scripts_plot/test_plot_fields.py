#!/usr/bin/python3
# pakfsi-test: timeout=180
"""scripts/plot_fields on the tiny FSI case of plot_test_kit.py (3 output steps).

Checks (reference, tolerance):
  - --all --field pressure,mesh writes exactly the 6 files <field>_step<kkkkkk>.png
    (k = 1, 2, 3) into --out, each a PNG that PIL opens (exact);
  - the printed colour range of each pressure picture equals min / max of the fluid pressure of
    that step read with plain h5py (relative 1e-15: printed with 17 digits);
  - the pressure picture is not blank: its grey-level pixel variance exceeds 2 x that of the
    same picture drawn from a copy of results.h5 whose pressure is constant (measured at 60 dpi:
    3859 vs 1086 at step 2); a constant field must still draw (mid colour, no 0/0);
  - --units mm scales velocities: the speed range printed in mm/s is 1000 x the one in m/s
    (relative 1e-12); the default unit of this 4.5 m model is m (the range is printed in m/s);
  - --times 0.25,0.59,9.0 draws the nearest output steps 1 and 3 (exact, each once), with a
    *WARNING line for 9.0 s, outside the run.
Run time: about 8 s.
"""

import os
import shutil
import sys

import h5py
import numpy as np
from PIL import Image

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_test_kit as kit  # noqa: E402

FIELDS = ("pressure", "mesh")
DPI = ("--dpi", 60)         # small pictures: the checks do not need detail, the test is faster
COLOUR_RTOL = 1e-15
UNIT_RTOL = 1e-12
MM_PER_M = 1000.0
BLANK_FACTOR = 2.0          # variance of the real picture / variance of the constant one
CONSTANT_PRESSURE = 1.5     # [Pa]


def grey_variance(path):
    """Variance of the grey levels (0..255) of a PNG."""
    return float(np.asarray(Image.open(path).convert("L"), dtype=float).var())


def constant_pressure_copy(run_dir, copy_dir):
    """A copy of a run folder whose fluid pressure is CONSTANT_PRESSURE at every step."""
    shutil.copytree(run_dir, copy_dir)
    with h5py.File(os.path.join(copy_dir, "results.h5"), "r+") as f:
        for name in f["steps"]:
            f["steps"][name]["fluid"]["pressure"][...] = CONSTANT_PRESSURE
    return copy_dir


def main():
    """Run the case and the checks; return the exit code."""
    checks = kit.run.Checks()
    run_dir = kit.tiny_run()
    h5 = os.path.join(run_dir, "results.h5")
    out = kit.script_ok("plot_fields", [*DPI, run_dir, "--all", "--field", ",".join(FIELDS),
                                        "--out", "pics"])
    expected = sorted(f"{field}_step{k:06d}.png" for field in FIELDS for k in kit.TINY_STEPS)
    written = sorted(os.listdir("pics"))
    checks.check("the 6 expected PNG files, nothing else", written == expected,
                  f"written {written}")
    formats = {name: Image.open(os.path.join("pics", name)).format for name in written}
    checks.check("every file is a PNG", all(v == "PNG" for v in formats.values()),
                 f"formats {sorted(set(formats.values()))}")

    for k in kit.TINY_STEPS:
        p = kit.h5_fluid_pressure(h5, k)
        lo, hi = kit.colour_range(out, f"pressure_step{k:06d}.png")
        scale = max(abs(p.min()), abs(p.max()))
        err = max(abs(lo - p.min()), abs(hi - p.max())) / scale
        checks.check(f"step {k}: pressure colour range = h5py min/max", err <= COLOUR_RTOL,
                     f"printed [{lo:.17g}, {hi:.17g}], h5py [{p.min():.17g}, {p.max():.17g}], "
                     f"relative error {err:.2e} <= {COLOUR_RTOL:g}")

    flat = constant_pressure_copy(run_dir, "flat")
    flat_out = kit.script_ok("plot_fields", [*DPI, flat, "--steps", 2, "--field", "pressure",
                                             "--out", "flat_pics"])
    lo, hi = kit.colour_range(flat_out, "pressure_step000002.png")
    checks.check("constant pressure draws with range [c, c]", lo == hi == CONSTANT_PRESSURE,
                 f"[{lo:g}, {hi:g}], c = {CONSTANT_PRESSURE:g} Pa")
    var_real = grey_variance(os.path.join("pics", "pressure_step000002.png"))
    var_flat = grey_variance(os.path.join("flat_pics", "pressure_step000002.png"))
    checks.check("pressure picture not blank", var_real > BLANK_FACTOR * var_flat,
                 f"grey variance {var_real:.1f} > {BLANK_FACTOR:g} x {var_flat:.1f} "
                 f"(constant pressure)")

    t_proc = kit.script("plot_fields", [*DPI, run_dir, "--times", "0.25,0.59,9.0",
                                        "--out", "t_pics"])
    t_written = sorted(os.listdir("t_pics")) if os.path.isdir("t_pics") else []
    checks.check("--times 0.25,0.59,9.0 -> steps 1 and 3, a warning for 9.0",
                 t_proc.returncode == 0
                 and t_written == ["speed_step000001.png", "speed_step000003.png"]
                 and "*WARNING in plot_fields: time 9 s" in t_proc.stderr,
                 f"exit {t_proc.returncode}, written {t_written} (output times "
                 f"{kit.TINY_TIMES} s), stderr {t_proc.stderr.strip()!r}")

    m_lo, m_hi = kit.colour_range(t_proc.stdout, "speed_step000003.png")
    checks.check("default unit m for a 4.5 m model", " m/s" in t_proc.stdout
                 and "mm/s" not in t_proc.stdout, "speed range printed in m/s")
    mm_out = kit.script_ok("plot_fields", [*DPI, run_dir, "--steps", 3, "--units", "mm",
                                           "--out", "mm_pics"])
    mm_lo, mm_hi = kit.colour_range(mm_out, "speed_step000003.png")
    err = abs(mm_hi - MM_PER_M * m_hi) / (MM_PER_M * m_hi)
    checks.check("--units mm: speed in mm/s = 1000 x m/s", err <= UNIT_RTOL and mm_lo == 0.0
                 and " mm/s" in mm_out,
                 f"max {mm_hi:.17g} mm/s vs 1000 x {m_hi:.17g} m/s, relative {err:.1e} "
                 f"<= {UNIT_RTOL:g}")
    return checks.finish()


if __name__ == "__main__":
    kit.run.main_guard(main)
