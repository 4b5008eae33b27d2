#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Added mass at every time step: a STIFF disk (E = 1e7, so elastic waves cross it in 1.6e-4 s,
shorter than every step here) released under gravity in a box of fluid at rest, rho_s = rho_f.
Deck: inputs/examples/fsi_settling_disk.dat with E = 1e7, one step of DT = 1e-3 T, 1e-2 T, 1e-1 T
(T = sqrt(R/g) = 0.707 s).
Reference: the rigid-body added-mass value of the first-step acceleration, g / (1 + C_a) with
C_a = 1.109 for this disk in this box (a = 0.4742 g, from the potential-flow added mass; the
same value test_fsi_settling.py uses). Pass: within 15 % at every DT (the viscous and
discretisation parts are of order 10 %), i.e. incompressibility holds as DT -> 0. Without the
(2 rho/dt)^2 term in tau the smallest step gave 1.11 g (the fluid did not resist at all).
"""
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_settling_disk.dat"
T = 0.7071
A_REF = 0.4742          # first-step acceleration / g


def main():
    checks = pr.Checks()
    for frac in (1e-3, 1e-2, 1e-1):
        dt = frac * T
        tag = "stiff_%g" % frac
        deck = pr.derive_deck(DECK, tag + ".dat", replace=[
            ("E=1.0e3, NU=0.3", "E=1.0e7, NU=0.3"),
            ("*TRANSIENT, DT=0.0707, END=0.5656, OUTPUT_EVERY=8",
             "*TRANSIENT, DT=%.6g, END=%.6g" % (dt, dt))])
        pr.run_deck(deck, tag)
        names, hist = pr.load_history(tag)
        accel = -hist[0, names.index("vy_disk")] / dt
        err = accel / A_REF - 1.0
        checks.check("DT = %g T: first-step acceleration %.4f g (reference %.4f g)" %
                     (frac, accel, A_REF), abs(err) <= 0.15, "%+.1f %%" % (100 * err))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
