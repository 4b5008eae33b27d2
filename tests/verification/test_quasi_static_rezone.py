#!/usr/bin/python3
# pakfsi-test: timeout=180
"""*QUASI_STATIC with *SOLID REZONE: the cell's mesh smoothed or replaced between states.

Deck: inputs/ctc_quasi_static.dat with D = 8 um, 32 contour nodes, DX = 1 um, REZONE = 1.1 (a
mesh is rezoned once its longest contour segment exceeds 1.1 x the mean, so it happens on the
taper), REZONE_MODE = SMOOTH and REMESH (fsi_solid_rezone, as after a dynamic step).
References (hand checks of every state, as tests/verification/test_quasi_static_ctc.py):
- the rezoning happens: at least one "rezoned" / "remeshed" line in the log;
- cell at rest on its new mesh: |fluid_fx + contact_fx| <= 1e-7 max|contact_fx| (exact at the
  solution; Newton's tolerance gives 1.5e-7 at worst);
- the drive over the cross-section: |wall_fx + fluid_fx - P pi R_CAP^2| <= 1e-9 max(P pi R_CAP^2)
  (Stokes momentum balance of the fluid);
- the path ends by its rules (`resisted_to_the_end`) and p_crit > 0.05 E (the cell resists).
Measured (test runner, one BLAS thread): SMOOTH 8 rezonings, p_crit 31.0 Pa; REMESH 13 remeshes,
p_crit 33.7 Pa (the runs
without REZONE give 24.7-34.5 Pa at this contour, docs/validation.md: the sawtooth).
Run time: about 10-30 s for both runs (contended 2-core machine).
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_quasi_static.dat"
SETTINGS = ["--set", "D=8", "--set", "DX=1.0", "--set", "N_CONTOUR=32", "--set", "REZONE=1.1"]
E, R_CAP = 100.0, 3.5e-6
CELL_RTOL, BALANCE_RTOL = 1e-7, 1e-9
EVENT = {"SMOOTH": "rezoned", "REMESH": "remeshed"}


def main():
    checks = pr.Checks()
    for mode, word in EVENT.items():
        out = "qs_" + mode.lower()
        proc, elapsed = pr.run_pakfsi([pr.repo_path(DECK), "--out", out] + SETTINGS
                                      + ["--set", "REZONE_MODE=" + mode])
        events = sum(1 for line in (proc.stdout + proc.stderr).splitlines()
                     if "solid cell " + word in line)
        summary = pr.load_summary(out)
        header, rows = pr.load_history(out)
        col = {name: pr.history_column(header, rows, name) for name in header}
        p, cfx, ffx, wfx = col["p_drive"], col["contact_fx"], col["fluid_fx"], col["wall_fx"]
        checks.check("%s: the cell's mesh is %s along the path" % (mode, word), events > 0,
                     "%d events over %d states" % (events, len(p)))
        cell = abs(ffx + cfx).max() / max(abs(cfx).max(), 1e-300)
        checks.check("%s: cell at rest, fluid + contact axial force = 0 within %.0e"
                     % (mode, CELL_RTOL), cell <= CELL_RTOL, "worst %.2e" % cell)
        drive = p * math.pi * R_CAP ** 2
        total = abs(wfx + ffx - drive).max() / max(abs(drive).max(), 1e-300)
        checks.check("%s: walls + cell carry P pi R_CAP^2 within %.0e" % (mode, BALANCE_RTOL),
                     total <= BALANCE_RTOL, "worst %.2e" % total)
        checks.check("%s: the path ends by its rules, p_crit > 0.05 E" % mode,
                     summary["resisted_to_the_end"] is True and summary["p_crit"] > 0.05 * E,
                     "end %s, p_crit %.4g Pa at x_c %.2f um, %.1f s"
                     % (summary["end_reason"], summary["p_crit"], summary["p_crit_x"] * 1e6,
                        elapsed))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
