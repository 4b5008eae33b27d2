#!/usr/bin/python3
# pakfsi-test: timeout=240
"""scripts/scene_report, the account `make run` ends with, on three runs of the default scene
inputs/ctc_capillary.dat: as shipped (the cell passes), cut by --steps 3, and failing (*NEWTON,
MAX_ITER=6 with DT_MIN = DT/4: pakfsi_run.failing_scene_deck, exit 3).

Reference: each run's own summary.json and results.h5, read here with json and plain h5py.
Checks (exact: the numbers as the script formats them, from the same doubles):
  - passing run: exit 0; 'complete: <steps> steps'; outcome 'passed'; the cell line names the
    passage time (4 significant digits), the largest deformation index (4 decimals) and the
    volume change 100 (volume_ratio - 1) % (4 decimals); the wall time = timing.total_s (0.1 s);
    the picture line names RUN_DIR/speed_step<k>.png with k the last output step of results.h5,
    a PNG that PIL opens; the deck's *FLOW card says GEOMETRY=AXISYMMETRIC, so the picture is
    drawn mirrored: its bytes differ from plot_fields' picture of the same step without --mirror;
  - cut run: 'cut short', '3 steps';
  - failed run: 'FAILED (exit code 3) at step N', 'last good step N-1' with N from summary.json,
    the failure message printed; --no-picture draws nothing.
Run time: about 20-30 s (three short runs of the default scene, two pictures).
"""

import hashlib
import os
import sys

import h5py
from PIL import Image

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_test_kit as kit  # noqa: E402

pr = kit.run
DECK = "inputs/ctc_capillary.dat"


def last_output_step(run_dir):
    """The last output step of RUN_DIR/results.h5 (plain h5py)."""
    with h5py.File(os.path.join(run_dir, "results.h5"), "r") as f:
        return max(int(f["steps"][name].attrs["step"]) for name in f["steps"])


def digest(path):
    """SHA-256 of a file's bytes."""
    with open(path, "rb") as handle:
        return hashlib.sha256(handle.read()).hexdigest()


def check_passing_run(checks):
    """The shipped scene: outcome, numbers and the mirrored picture."""
    deck = pr.repo_path(DECK)
    summary, _ = pr.run_deck(deck, "pass")
    out = kit.script_ok("scene_report", ["pass", "--deck", deck])
    print(out)
    cell = summary["solids"]["cell"]
    checks.check("run line: complete, %d steps" % summary["steps"],
                 f"complete: {summary['steps']} steps" in out)
    checks.check("outcome line: passed", "  outcome    passed\n" in out)
    expected = [f"cell passed at t = {cell['passage_time']:.4g} s",
                f"max deformation index {cell['max_deformation']:.4f}",
                f"volume change {100.0 * (cell['volume_ratio'] - 1.0):+.4f} %"]
    checks.check("cell line: passage time, max deformation, volume change",
                 all(text in out for text in expected), "; ".join(expected))
    checks.check("wall time = timing.total_s",
                 f"  wall time  {summary['timing']['total_s']:.1f} s" in out)
    picture = os.path.join("pass", "speed_step%06d.png" % last_output_step("pass"))
    checks.check("picture line names the last output step's PNG next to the results",
                 f"  picture    {picture}  (last output step: step " in out, picture)
    ok = os.path.isfile(picture)
    if checks.check("the PNG exists and PIL opens it", ok):
        with Image.open(picture) as image:
            image.verify()
        mirrored = digest(picture)
        kit.script_ok("plot_fields", ["pass", "--field", "speed", "--out", "flat"])
        flat = os.path.join("flat", os.path.basename(picture))
        checks.check("--deck of an axisymmetric model mirrors the picture (differs from "
                     "plot_fields without --mirror)", digest(flat) != mirrored)


def check_cut_and_failed_runs(checks):
    """A run cut by --steps and a failing run: the run line says so."""
    pr.run_pakfsi([pr.repo_path(DECK), "--out", "cut", "--steps", "3", "--quiet"])
    out = kit.script_ok("scene_report", ["cut", "--no-picture"])
    checks.check("cut run: 'cut short', 3 steps", "cut short" in out and "3 steps" in out)
    pr.run_pakfsi([pr.failing_scene_deck("failing.dat"), "--out", "failed", "--quiet"],
                  expect_rc=pr.EXIT_NUMERICAL)
    failure = pr.load_summary("failed")["failure"]
    out = kit.script_ok("scene_report", ["failed", "--no-picture"])
    print(out)
    checks.check("failed run: exit code, step, last good step and message printed",
                 f"FAILED (exit code 3) at step {failure['step']} " in out
                 and f"last good step {failure['step'] - 1} " in out
                 and failure["message"] in out)
    checks.check("--no-picture: no picture line, no PNG",
                 "picture" not in out and not any(n.endswith(".png") for n in os.listdir("failed")))


def main():
    """Run the cases and the checks; return the exit code."""
    checks = pr.Checks()
    check_passing_run(checks)
    check_cut_and_failed_runs(checks)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
