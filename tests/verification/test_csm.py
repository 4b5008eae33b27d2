#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Turek & Hron (2006) CSM1 and CSM2: the elastic flag under gravity, static, solid only.

Decks: inputs/benchmarks/csm1.dat and csm2.dat as committed (St. Venant-Kirchhoff, plane strain,
nu = 0.4, rho = 1000 kg/m^3, g = 2 m/s^2 downward; mu_s = 0.5e6 Pa and 2.0e6 Pa; mesh 288 x 16).
Reference (REFERENCES.md, "Turek & Hron: reference values"), displacement of point A = (0.6, 0.2):
  CSM1: ux = -7.187e-3 m, uy = -66.10e-3 m;   CSM2: ux = -0.4690e-3 m, uy = -16.97e-3 m.
Pass: |u/u_ref - 1| <= 1 % for both components of both cases, and global equilibrium of the
final state: the clamp reaction (history.csv reaction_flag_x/_y) balances the weight,
|R_y| = rho g V0 within 1e-6 relative and |R_x| <= 1e-6 rho g V0 (per unit depth).
Run time: about 5 s.
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

RHO, GRAVITY = 1000.0, 2.0           # kg/m^3, m/s^2 (both decks)
CASES = (   # name, deck, ux_ref, uy_ref [m]
    ("CSM1", "inputs/benchmarks/csm1.dat", -7.187e-3, -66.10e-3),
    ("CSM2", "inputs/benchmarks/csm2.dat", -0.4690e-3, -16.97e-3),
)
DISPLACEMENT_RTOL = 0.01             # 1 % of the reference value
EQUILIBRIUM_RTOL = 1e-6              # reaction vs weight


def main():
    checks = pr.Checks()
    for name, deck, ux_ref, uy_ref in CASES:
        out = name.lower()
        summary, wall = pr.run_deck(pr.repo_path(deck), out)
        print("%s (%s): %d unknowns, %d load steps, %d Newton iterations, %.1f s"
              % (name, deck, summary["dofs"], summary["steps"], summary["newton_iterations"],
                 wall))
        for comp, ref in (("ux_A", ux_ref), ("uy_A", uy_ref)):
            got = summary[comp]
            err = got / ref - 1.0
            checks.check("%s %s within %.0f %% of Turek-Hron" % (name, comp,
                                                                   100 * DISPLACEMENT_RTOL),
                         abs(err) <= DISPLACEMENT_RTOL,
                         "reference %.4e m, measured %.4e m, error %+.3f %%"
                         % (ref, got, 100 * err))
        header, rows = pr.load_history(out)
        weight = RHO * GRAVITY * summary["solids"]["flag"]["volume0"]
        react_x = pr.history_column(header, rows, "reaction_flag_x")[-1]
        react_y = pr.history_column(header, rows, "reaction_flag_y")[-1]
        checks.check("%s clamp reaction balances the weight rho g V0 = %.6g N/m" % (name, weight),
                     abs(abs(react_y) / weight - 1.0) <= EQUILIBRIUM_RTOL
                     and abs(react_x) <= EQUILIBRIUM_RTOL * weight,
                     "R = (%.3e, %.10g) N/m, tolerance %.0e relative" % (react_x, react_y,
                                                                         EQUILIBRIUM_RTOL))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
