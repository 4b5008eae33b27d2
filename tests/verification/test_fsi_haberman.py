#!/usr/bin/python3
# pakfsi-test: timeout=300
"""A stiff sphere held on the axis of a tube in Stokes flow, through the axisymmetric FSI path
(deck inputs/examples/fsi_sphere_tube.dat: sphere frame, wall and far fluid moving with -U),
at lambda = d/D = 0.3 and 0.5.
Reference (REFERENCES.md, Haberman & Sayre 1958, and the fine axisymmetric P2/P1 values given
there for lambda > 0.3): drag F = 6 pi mu a U K(lambda), K(0.3) = 2.3695, K(0.5) = 5.945.
Pass: |K/K_ref - 1| <= 2 % at both, and the sphere stays rigid to 1e-4 in volume (with
E = 1e6 and surface pressures of order 10, |dV/V| ~ p / kappa ~ 1e-5 is expected).
"""
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/fsi_sphere_tube.dat"
CASES = {0.3: 2.3695, 0.5: 5.945}      # lambda -> K reference
TUBE_RADIUS, MU, U = 1.0, 1.0, 1.0


def main():
    checks = pr.Checks()
    for lam, k_ref in CASES.items():
        a = lam * TUBE_RADIUS
        tag = "sphere_%g" % lam
        deck = pr.derive_deck(DECK, tag + ".dat", replace=[
            ("*DISK, SOLID=sphere, CX=0.0, CY=0.0, R=0.3,", "*DISK, SOLID=sphere, CX=0.0, CY=0.0, R=%g," % a)])
        summary, wall = pr.run_deck(deck, tag)
        body = summary["solids"]["sphere"]
        k = -body["fluid_force"][0] / (6.0 * math.pi * MU * a * U)
        err = k / k_ref - 1.0
        print("   lambda %.1f: %d unknowns, K = %.5f (reference %.4f), error %+.3f %%, %.1f s"
              % (lam, summary["dofs"], k, k_ref, 100 * err, wall))
        checks.check("K(%.1f) within 2 %%" % lam, abs(err) <= 0.02, "%+.3f %%" % (100 * err))
        checks.check("sphere rigid (|dV/V| <= 1e-4)", abs(body["volume_ratio"] - 1.0) <= 1e-4,
                     "%.2e" % (body["volume_ratio"] - 1.0))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
