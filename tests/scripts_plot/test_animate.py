#!/usr/bin/python3
# pakfsi-test: timeout=180
"""scripts/animate on the tiny FSI case of plot_test_kit.py (3 output steps).

Checks (reference, tolerance):
  - --field pressure writes RUN_DIR/pictures/pressure.gif with one frame per output step:
    3 frames, read back with PIL (exact), all of the same size, frame duration 1000 / fps ms
    (fps 5: 200 ms, exact);
  - the fixed colour range printed is min / max of the pressure over all 3 steps read with
    plain h5py (relative 1e-15: printed with 17 digits);
  - the frames differ (time stamp and field): pixel difference between frames 1 and 3 > 0;
  - --every 2 gives steps 1, 3 (2 frames), --max-frames 2 gives 2 frames, --field mesh draws
    with no colour range (exact).
Run time: about 8 s.
"""

import os
import sys

import numpy as np
from PIL import Image

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_test_kit as kit  # noqa: E402

DPI = ("--dpi", 50)         # small frames: the checks do not need detail
FPS = 5
COLOUR_RTOL = 1e-15


def gif_frames(path):
    """The frames of a GIF as a list of RGB arrays, and the frame durations [ms]."""
    frames, durations = [], []
    with Image.open(path) as im:
        for i in range(im.n_frames):
            im.seek(i)
            frames.append(np.asarray(im.convert("RGB"), dtype=float))
            durations.append(im.info.get("duration"))
    return frames, durations


def printed_range(stdout):
    """(min, max) of the 'colour range [a, b]' printed by animate; None if absent."""
    if "colour range [" not in stdout:
        return None
    lo, hi = stdout.split("colour range [")[1].split("]")[0].split(",")
    return float(lo), float(hi)


def main():
    """Run the case and the checks; return the exit code."""
    checks = kit.run.Checks()
    run_dir = kit.tiny_run()
    h5 = os.path.join(run_dir, "results.h5")
    out = kit.script_ok("animate", [*DPI, run_dir, "--field", "pressure", "--fps", FPS])
    gif = os.path.join(run_dir, "pictures", "pressure.gif")
    frames, durations = gif_frames(gif)
    sizes = {f.shape for f in frames}
    checks.check("one GIF frame per output step", len(frames) == len(kit.TINY_STEPS)
                 and len(sizes) == 1, f"{len(frames)} frames of sizes {sorted(sizes)}, "
                 f"{len(kit.TINY_STEPS)} steps")
    checks.check("frame duration 1000 / fps", all(d == 1000 // FPS for d in durations),
                 f"durations {durations} ms, fps {FPS}")
    diff = float(np.abs(frames[0] - frames[-1]).mean()) if len(frames) > 1 else 0.0
    checks.check("first and last frames differ", diff > 0.0, f"mean |pixel difference| {diff:.2f}")

    p = np.concatenate([kit.h5_fluid_pressure(h5, k) for k in kit.TINY_STEPS])
    vrange = printed_range(out)
    if vrange is None:
        checks.check("colour range printed", False, out)
    else:
        err = max(abs(vrange[0] - p.min()), abs(vrange[1] - p.max())) / np.abs(p).max()
        checks.check("fixed colour range = h5py min/max over all steps", err <= COLOUR_RTOL,
                     f"printed [{vrange[0]:.17g}, {vrange[1]:.17g}], h5py [{p.min():.17g}, "
                     f"{p.max():.17g}], relative error {err:.1e} <= {COLOUR_RTOL:g}")

    every = kit.script_ok("animate", [*DPI, run_dir, "--every", 2, "--out", "every.gif"])
    n_every = len(gif_frames("every.gif")[0])
    checks.check("--every 2 -> steps 1, 3", n_every == 2 and "steps 1..3" in every,
                 f"{n_every} frames; {every.strip()}")
    capped = kit.script_ok("animate", [*DPI, run_dir, "--field", "mesh", "--max-frames", 2,
                                       "--out", "mesh.gif"])
    n_capped = len(gif_frames("mesh.gif")[0])
    checks.check("--field mesh --max-frames 2 -> 2 frames, no colour range",
                 n_capped == 2 and printed_range(capped) is None,
                 f"{n_capped} frames; {capped.strip()}")
    return checks.finish()


if __name__ == "__main__":
    kit.run.main_guard(main)
