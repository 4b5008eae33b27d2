#!/usr/bin/python3
# pakfsi-test: timeout=600
"""Micropipette aspiration of a large incompressible elastic cell, through the dynamic FSI + SSI
path run to rest (deck inputs/examples/micropipette_aspiration.dat: pipette of inner radius
a = 1 um and wall parameter eta_w = (b - a)/a = 1, its end face concentric with the cell; sphere
R = 5 a, neo-Hookean + Kelvin-Voigt, E = 100 Pa, exactly incompressible; suction by the fluid
pressure; the cell held at the mouth by the *CONTACT supports).
References, both for an incompressible elastic half-space at small dP/E, L = 3 Phi dP a/(2 pi E):
  - Theret, Levesque, Sato, Nerem & Schneider 1988, J. Biomech. Eng. 110:190: Phi = 2.0 for a
    thick wall (2.0-2.1 over the walls of that paper);
  - the same half-space problem (frictionless surface, rigid annular punch in full contact)
    solved by tests/verification/halfspace_aspiration.py: Phi(eta_w = 1) = 2.0514.
dP is the suction that acts on the tongue, p(bath) - p(pipette), p(pipette) the mean fluid
pressure in the pipette between 0.5 a and 1.5 a behind the mouth (the leak through the contact
film drops up to 0.4 % of the applied suction along the pipette; the error against the applied
suction is printed too). L = ux(rim) - ux(tip): how far the tip has moved into the pipette
beyond the cell surface held under the pipette wall (the deck's *TRACK points).
Pass, at dP/E = 0.05 and 0.025 (two runs):
  - |L / L_ref - 1| <= 5 % against either reference;
  - linearity: L / dP at the two suctions agree within 3 % (the neo-Hookean response departs
    from the linear one by O(dP/E): Phi_FE = 2.01-2.03, 2.00, 1.96 at dP/E = 0.025, 0.05, 0.1,
    about -4 % per 0.1 of dP/E; and the contact jitter moves L by up to +-0.5 % at 0.025);
  - at rest: the least-squares slope of L over the last 10 creep times t_r = eta / G = 3 eta/E,
    times t_r, is below 0.1 % of L (the contact supports leave a step-to-step jitter of about
    0.2 % in L; its standard deviation over the window is printed);
  - the wall holds the cell: the contact force's axial component balances the fluid force on
    the cell within 1 % (Newton's law at rest), and the gap to the wall stays positive.
Mesh refinement, the cell-size check (R = 10 a) and wall times: docs/validation.md,
"Micropipette aspiration".
Run time: 2 runs of 30 s each on a lightly loaded machine, 140-150 s each at load average 7
(release build).
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import halfspace_aspiration as hs  # noqa: E402
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/micropipette_aspiration.dat"
A = 1.0e-6                  # pipette inner radius [m] (deck: A = 1 um)
E = 100.0                   # Young's modulus [Pa] (deck: E)
ETA = 0.01                  # Kelvin-Voigt viscosity [Pa s] (deck: ETA)
ETA_W = 1.0                 # pipette wall parameter (deck: ETA_W)
PHI_THERET = 2.0            # Theret's wall function for a thick wall [-]
SUCTIONS = (5.0, 2.5)       # applied suction dP [Pa]: dP/E = 0.05 and 0.025
L_RTOL = 0.05               # against either reference
LINEARITY_RTOL = 0.03       # L/dP between the two suctions (softening + contact jitter)
REST_RTOL = 1e-3            # change of L per creep time at the end of the run
REST_WINDOW = 10            # creep times in the slope fit (DT = two creep times)
BALANCE_RTOL = 0.01         # contact force against fluid force at rest


def halfspace_length(phi, suction):
    """Aspirated length of the half-space model [m] for wall function phi and suction [Pa]."""
    return 3.0 * phi * suction * A / (2.0 * math.pi * E)


def pipette_pressure(out):
    """Mean fluid pressure [Pa] in the pipette 0.5 a to 1.5 a behind the mouth, last step."""
    fields = pr.read_fields(out)
    x, r = fields["xy"][:, 0], fields["xy"][:, 1]
    inside = (x > -1.5 * A) & (x < -0.5 * A) & (r < A)
    if not inside.any():
        raise pr.TestFailure(f"{out}: no fluid node in the pipette between 0.5 a and 1.5 a")
    return float(fields["pressure"][inside].mean())


def aspirated_lengths(header, rows):
    """Aspirated length L = ux_rim - ux_tip [m] at every step of a history."""
    return (pr.history_column(header, rows, "ux_rim")
            - pr.history_column(header, rows, "ux_tip"))


def rest_drift(time, length, creep_time):
    """(slope x creep_time / L, std(L) / L) over the last REST_WINDOW creep times."""
    window = time >= time[-1] - REST_WINDOW * creep_time * (1.0 + 1e-9)
    slope = np.polyfit(time[window], length[window], 1)[0]
    return (abs(slope) * creep_time / abs(length[-1]),
            float(np.std(length[window]) / abs(length[-1])))


def check_length(checks, length, acting, applied, phi, source):
    """Check the aspirated length [m] against the half-space model with wall function phi."""
    ref = halfspace_length(phi, acting)
    err = length / ref - 1.0
    print("   L = %.5f a, %s: Phi = %.4f, L_ref = %.5f a: error %+.2f %% (tolerance %.0f %%);"
          " against the applied dP: %+.2f %%"
          % (length / A, source, phi, ref / A, 100 * err, 100 * L_RTOL,
             100 * (length / halfspace_length(phi, applied) - 1.0)))
    checks.check("L within %.0f %% of %s at dP/E = %.3f" % (100 * L_RTOL, source, applied / E),
                 abs(err) <= L_RTOL, "%+.2f %%" % (100 * err))


def run_case(checks, suction, phi_halfspace):
    """Run the deck at one suction, check L against both references and rest; return L / dP."""
    tag = "aspiration_dp%g" % suction
    summary, wall = pr.run_deck(pr.repo_path(DECK), tag, extra=["--set", "DP=%g" % suction])
    deck_values = [summary["parameters"][k] for k in ("A", "E", "ETA", "ETA_W")]
    if not all(math.isclose(v, w) for v, w in zip(deck_values, (A * 1e6, E, ETA, ETA_W))):
        raise pr.TestFailure("the deck's A [um], E, ETA, ETA_W = %s differ from the test's "
                             "%s" % (deck_values, (A * 1e6, E, ETA, ETA_W)))
    header, rows = pr.load_history(tag)
    time = pr.history_column(header, rows, "time")
    length = aspirated_lengths(header, rows)
    acting = 0.0 - pipette_pressure(tag)     # the bath is at p = 0
    print("   dP = %g Pa (dP/E = %.3f), acting on the tongue %.4f Pa; %d unknowns, %.1f s"
          % (suction, suction / E, acting, summary["dofs"], wall))
    check_length(checks, length[-1], acting, suction, PHI_THERET, "Theret 1988")
    check_length(checks, length[-1], acting, suction, phi_halfspace, "the half-space solution")
    creep_time = 3.0 * ETA / E
    drift, jitter = rest_drift(time, length, creep_time)
    checks.check("at rest: L changes by < %.1f %% per creep time over the last %d"
                 % (100 * REST_RTOL, REST_WINDOW), drift < REST_RTOL,
                 "slope %.2e per t_r = %.2g s, jitter (std) %.2e, t = %.3g s"
                 % (drift, creep_time, jitter, time[-1]))
    contact = pr.history_column(header, rows, "contact_fx_cell")[-1]
    fluid = pr.history_column(header, rows, "fx_cell")[-1]
    gap = pr.history_column(header, rows, "gap_min_cell")
    checks.check("the wall holds the cell: contact_fx + fluid fx = 0 within %.0f %%"
                 % (100 * BALANCE_RTOL), abs(contact + fluid) <= BALANCE_RTOL * abs(fluid)
                 and gap.min() > 0.0,
                 "contact %.4e N, fluid %.4e N, suction x pi a^2 = %.4e N, min gap %.4f a"
                 % (contact, fluid, acting * math.pi * A * A, gap.min() / A))
    return length[-1] / acting


def main():
    checks = pr.Checks()
    phi_halfspace, _ = hs.wall_function(ETA_W)
    compliance = [run_case(checks, suction, phi_halfspace) for suction in SUCTIONS]
    spread = compliance[1] / compliance[0] - 1.0
    checks.check("linear: L/dP at dP/E = %.3f and %.3f agree within %.0f %%"
                 % (SUCTIONS[0] / E, SUCTIONS[1] / E, 100 * LINEARITY_RTOL),
                 abs(spread) <= LINEARITY_RTOL, "%+.2f %%" % (100 * spread))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
