#!/usr/bin/python3
# pakfsi-test: timeout=180
"""*QUASI_STATIC: p_crit / E is independent of E, and of the fluid's viscosity and density.

Deck: inputs/ctc_quasi_static.dat with D = 8 um, 32 contour nodes, DX = 0.5 um, the path cut at
X_END = 65 um (on the taper, before its corner at 66 um; E = 100 Pa, incompressible
neo-Hookean, supports d = 0.75 um, WALL_ENDS=RADIAL).
Reference (exact similarity, docs/theory.md "Quasi-static passage", E-scaling): a state is a
steady Stokes flow around a cell at rest, its elastic law (neo-Hookean, stresses proportional to
E at a given strain; NU dimensionless), and the supports' pressure P_c (d - g)/d. If every
stress-like parameter scales with E -- the drive P, P_c (the *CONTACT default, 100 x the largest
E, does so; an explicit PRESSURE= would have to be scaled by hand) and the asked pressure P_ASK --
the states at E and k E have the same geometry and k times the stresses: P_hold(x_c) / E,
p_crit / E, the deformation, the gap and the contact force / E agree. The Kelvin-Voigt
viscosity ETA and the solid density do not enter a state (elastic part only; the mass centroid
of a uniform body does not depend on its density). The fluid's viscosity mu drops out of a
state at rest: Stokes stresses -p I + mu (grad v + grad v^T) at a given P are the same with
v ~ P / mu (the stabilisation tau ~ h^2 / mu scales alike), so the load on the cell and every
P_hold do not depend on mu; the fluid density does not enter steady Stokes flow.
Runs: E = 100 Pa; E = 1000 Pa (P_CMH2O x 10); E = 100 Pa with mu x 10 and the fluid density x 2.
Tolerances: p_crit / E (the largest state's P on the cut path) within 1e-6 (issue 22); the same
states (count and x_c). The runs are the same sequence of operations on scaled numbers only
until round-off tips a decision (one more Newton iteration or fluid mesh); a state is converged
on the geometry only to GEOMETRY_TOL = 0.01 contour spacings (docs/theory.md 5.2) and its
start comes from the state before, so from there on the states are different samples within
that tolerance: every state's P/E, contact force/E, x_c, deformation and gap are held to the
bound it implies, GEOMETRY_TOL x spacing x max|dP/dx_c| / max|P| (spacing pi D / 2 /
N_CONTOUR, the slope from the history), and the states solved alike in both runs (same Newton
iterations and meshes) must be at least half. Why the cut: past the taper's corner this
discretisation has coexisting equilibria at one x_c (measured with the whole path and WALL_ENDS=
SEGMENT: P_hold 16.5
and 34.5 Pa at x_c = 66.32 um, the branch picked by round-off in an earlier state), so two runs
can differ there by a branch, which is not a property of the scaling.
Measured: p_crit / E differs by 1.4e-9 (E x 10) and 2.9e-10 (mu x 10, rho_f x 2); every state
within 1.2e-5 against the bound 1.8e-3 (8 and 9 of 9 states solved alike).
Run time: about 10-20 s for the three runs (contended 2-core machine).
"""
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/ctc_quasi_static.dat"
BASE = ["--set", "D=8", "--set", "DX=0.5", "--set", "N_CONTOUR=32"]
with open(pr.repo_path(DECK), encoding="utf-8") as deck_file:
    X_END = re.search(r"X_END=\{[^}]*\}", deck_file.read()).group(0)  # the deck's path end
X_END_CUT = "X_END=65"
E_LOW, E_HIGH = 100.0, 1000.0
P_CMH2O_LOW = 0.2
FLUID = "*FLUID, DENSITY=1025.0, VISCOSITY=1.2e-3"
FLUID_CHANGED = "*FLUID, DENSITY=2050.0, VISCOSITY=1.2e-2"
RTOL = 1e-6
GEOMETRY_TOL, SPACING = 0.01, 3.141592653589793 * 8.0e-6 / 2 / 32
# columns compared: (name, divided by E)
STRESS_LIKE = [("p_drive", True), ("contact_fx", True), ("contact_fy", True),
               ("x_c", False), ("deformation", False), ("gap_min", False)]


def run(label, e, p_cmh2o, deck):
    """Run deck (a derived copy in the test folder) at E = e, P_CMH2O = p_cmh2o."""
    summary, elapsed = pr.run_deck(os.path.abspath(deck), label,
                                   BASE + ["--set", "E=%g" % e, "--set", "P_CMH2O=%g" % p_cmh2o])
    header, rows = pr.load_history(label)
    names = [name for name, _ in STRESS_LIKE] + ["newton_iterations", "geometry_iterations"]
    cols = {name: pr.history_column(header, rows, name) for name in names}
    return summary, cols, elapsed


def worst_difference(a, b, e_a, e_b, states):
    """Largest relative difference over the compared columns (stress-like ones over E) at the
    states selected by the boolean mask `states`."""
    worst, where = 0.0, "none"
    for name, scaled in STRESS_LIKE:
        x = a[name] / (e_a if scaled else 1.0)
        y = b[name] / (e_b if scaled else 1.0)
        diff = abs(x - y)[states].max() / max(abs(x).max(), 1e-300)
        if diff >= worst:
            worst, where = diff, name
    return worst, where


def main():
    checks = pr.Checks()
    pr.derive_deck(DECK, "cut.dat", [(X_END, X_END_CUT)])
    pr.derive_deck(os.path.abspath("cut.dat"), "fluid.dat", [(FLUID, FLUID_CHANGED)])
    s_low, c_low, t_low = run("e100", E_LOW, P_CMH2O_LOW, "cut.dat")
    s_high, c_high, t_high = run("e1000", E_HIGH, P_CMH2O_LOW * E_HIGH / E_LOW, "cut.dat")
    s_mu, c_mu, t_mu = run("mu10", E_LOW, P_CMH2O_LOW, "fluid.dat")
    checks.check("the E = 100 Pa path is held on the taper",
                 s_low["end_reason"] == "x_end" and s_low["p_crit"] > 0.05 * E_LOW,
                 "p_crit %.6g Pa at x_c %.3f um, %d states"
                 % (s_low["p_crit"], s_low["p_crit_x"] * 1e6, len(c_low["x_c"])))
    p, x = c_low["p_drive"], c_low["x_c"]
    bound = GEOMETRY_TOL * SPACING * abs(np.diff(p) / np.diff(x)).max() / abs(p).max()
    for label, s, c, e in (("E = 1000 Pa", s_high, c_high, E_HIGH),
                           ("mu x 10, rho_f x 2", s_mu, c_mu, E_LOW)):
        crit = abs(s["p_crit"] / e - s_low["p_crit"] / E_LOW) / (s_low["p_crit"] / E_LOW)
        checks.check("%s: p_crit / E within %.0e" % (label, RTOL), crit <= RTOL,
                     "p_crit/E %.10g against %.10g (difference %.2e)"
                     % (s["p_crit"] / e, s_low["p_crit"] / E_LOW, crit))
        same = len(c["x_c"]) == len(c_low["x_c"]) and \
            abs(c["x_c"] - c_low["x_c"]).max() <= 1e-15
        checks.check("%s: the same states (x_c)" % label, same,
                     "%d vs %d states" % (len(c["x_c"]), len(c_low["x_c"])))
        if not same:
            continue
        alike = ((c["newton_iterations"] == c_low["newton_iterations"])
                 & (c["geometry_iterations"] == c_low["geometry_iterations"]))
        worst, where = worst_difference(c_low, c, E_LOW, e, np.ones(len(alike), dtype=bool))
        checks.check("%s: every state's P/E, contact force/E, x_c, deformation, gap within "
                     "the geometric tolerance's bound" % label,
                     alike.sum() >= len(alike) // 2 and worst <= bound,
                     "worst %.2e (%s), bound %.2e; %d of %d states solved alike"
                     % (worst, where, bound, alike.sum(), len(alike)))
        checks.check("%s: the same verdict for P_ASK scaled alike" % label,
                     s["passed"] == s_low["passed"]
                     and abs(s.get("arrest_position", 0.0) - s_low.get("arrest_position", 0.0))
                     <= bound * s_low["p_crit_x"],
                     "passed %s, arrest_position %s" % (s["passed"], s.get("arrest_position")))
    print("   run times %.1f / %.1f / %.1f s" % (t_low, t_high, t_mu))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
