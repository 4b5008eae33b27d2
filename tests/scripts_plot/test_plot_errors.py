#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Error cases of scripts/plot_fields and scripts/animate: each exits 2 (bad input) with one
line '*ERROR in <script>: <message>' on stderr naming the cause, and writes no picture.

Cases (reference: the message fragment expected, exact substring):
  - RUN_DIR without results.h5 (both scripts): "<RUN_DIR>/results.h5 not found";
  - results.h5 that is not HDF5: "is not a readable HDF5 file";
  - unknown field (both): "unknown field 'velocity'";
  - step not in the run: "step 99 is not an output step" (and the range 1..3);
  - --steps not a list of integers, --xlim 2,1, --dpi 0, --steps with --all: the option named;
  - animate --out x.avi: "the suffix must be .gif or .mp4"; --out x.mp4 without ffmpeg:
    "ffmpeg is not installed" (with ffmpeg installed: the MP4 is written instead, exit 0).
The run folder is the tiny FSI case of plot_test_kit.py. Run time: about 6 s.
"""

import os
import shutil
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_test_kit as kit  # noqa: E402

EXIT_BAD_INPUT = 2


def check_error(checks, name, args, fragment):
    """Run scripts/<name> args; exit 2, one *ERROR line of <name> on stderr holding fragment."""
    proc = kit.script(name, args)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    ok = (proc.returncode == EXIT_BAD_INPUT and len(lines) == 1
          and lines[0].startswith(f"*ERROR in {name}: ") and fragment in lines[0])
    checks.check(f"{name} {' '.join(map(str, args))}", ok,
                 f"exit {proc.returncode} (expected {EXIT_BAD_INPUT}), "
                 f"stderr {proc.stderr.strip()!r}, expected fragment {fragment!r}")


def main():
    """Run the error cases; return the exit code."""
    from matplotlib import animation
    checks = kit.run.Checks()
    os.makedirs("empty")
    for name in ("plot_fields", "animate"):
        check_error(checks, name, ["empty"], "empty/results.h5 not found")
    os.makedirs("garbage")
    with open(os.path.join("garbage", "results.h5"), "w", encoding="utf-8") as handle:
        handle.write("not an HDF5 file\n")
    check_error(checks, "plot_fields", ["garbage"], "is not a readable HDF5 file")

    run_dir = kit.tiny_run()
    pictures = os.path.join(run_dir, "pictures")
    check_error(checks, "plot_fields", [run_dir, "--field", "velocity"],
                "unknown field 'velocity'")
    check_error(checks, "animate", [run_dir, "--field", "velocity"], "unknown field 'velocity'")
    check_error(checks, "plot_fields", [run_dir, "--steps", "2,99"],
                "step 99 is not an output step")
    check_error(checks, "plot_fields", [run_dir, "--steps", "99"], "output steps 1..3")
    check_error(checks, "plot_fields", [run_dir, "--steps", "two"], "--steps 'two'")
    check_error(checks, "plot_fields", [run_dir, "--xlim", "2,1"], "--xlim")
    check_error(checks, "plot_fields", [run_dir, "--dpi", "0"], "--dpi")
    check_error(checks, "plot_fields", [run_dir, "--steps", "1", "--all"], "--all")
    check_error(checks, "animate", [run_dir, "--out", "x.avi"], "the suffix must be .gif or .mp4")
    checks.check("no picture written by the failed calls", not os.path.exists(pictures),
                 f"{pictures} exists: {os.listdir(pictures) if os.path.isdir(pictures) else ''}")
    if animation.writers.is_available("ffmpeg") or shutil.which("ffmpeg"):
        proc = kit.script("animate", [run_dir, "--dpi", 50, "--out", "x.mp4"])
        checks.check("ffmpeg installed: animate writes an MP4", proc.returncode == 0
                     and os.path.getsize("x.mp4") > 0, f"exit {proc.returncode}")
    else:
        check_error(checks, "animate", [run_dir, "--out", "x.mp4"], "ffmpeg is not installed")
    return checks.finish()


if __name__ == "__main__":
    kit.run.main_guard(main)
