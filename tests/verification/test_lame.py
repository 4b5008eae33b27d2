#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Axisymmetric Lame problem: a thick-walled tube under internal pressure, plane strain in z.

Deck: inputs/examples/lame_tube.dat (x axial in [0, 0.25] m, y = r in [a, b] = [1, 2] m,
2 x 16 quads, rollers u_x = 0 on both axial ends, follower pressure p = 100 Pa on r = a,
neo-Hookean E = 1e6 Pa: strains ~2e-4, linear regime). Cases: nu = 0.3 (MEAN_DILATATION and
DISPLACEMENT) and nu = 0.49 (MEAN_DILATATION).
Reference (Lame, plane strain eps_zz = 0), c = p a^2 / (b^2 - a^2):
  u(r) = (1 + nu) c / E ((1 - 2 nu) r + b^2 / r),
  sigma_rr = c (1 - b^2 / r^2), sigma_tt = c (1 + b^2 / r^2), sigma_zz = 2 nu c.
Pass: radial displacement at r = a and r = b within 0.5 % of u(r); element-centre stresses
(results.h5: stress yy = sigma_rr, stress_zz = hoop, stress xx = axial) within 1 % of p of the
exact value at the element centre radius (information: the displacement formulation at
nu = 0.49 is printed too; it is 1 % too stiff here, outside the 0.5 % band).
Run time: about 1 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/lame_tube.dat"
MATERIAL_CARD = "NU=0.3, FORMULATION=MEAN_DILATATION"
E, PRESSURE, R_IN, R_OUT = 1.0e6, 100.0, 1.0, 2.0      # Pa, Pa, m, m (as in the deck)
CASES = ((0.3, "MEAN_DILATATION", True), (0.3, "DISPLACEMENT", True),     # (nu, formulation,
         (0.49, "MEAN_DILATATION", True), (0.49, "DISPLACEMENT", False))  # asserted?)
DISPLACEMENT_RTOL = 0.005        # of u(r)
STRESS_TOL = 0.01                # of p


def lame_displacement(r, nu):
    """Exact radial displacement [m] at radius r [m] (plane strain)."""
    c = PRESSURE * R_IN ** 2 / (R_OUT ** 2 - R_IN ** 2)
    return (1.0 + nu) * c / E * ((1.0 - 2.0 * nu) * r + R_OUT ** 2 / r)


def lame_stresses(r, nu):
    """Exact (sigma_rr, sigma_tt, sigma_zz) [Pa] at radius r [m]."""
    c = PRESSURE * R_IN ** 2 / (R_OUT ** 2 - R_IN ** 2)
    return (c * (1.0 - R_OUT ** 2 / r ** 2), c * (1.0 + R_OUT ** 2 / r ** 2),
            np.full_like(r, 2.0 * nu * c))


def stress_errors(out, nu):
    """Largest element-centre errors / p of (sigma_rr, sigma_tt, sigma_zz)."""
    fields = pr.read_solid_fields(out, "tube")
    r_centre = fields["xy"][fields["conn"], 1].mean(axis=1)
    exact = lame_stresses(r_centre, nu)
    got = (fields["stress"][:, 1], fields["stress_zz"], fields["stress"][:, 0])
    return [float(np.max(np.abs(g - x))) / PRESSURE for g, x in zip(got, exact)]


def main():
    checks = pr.Checks()
    for nu, formulation, asserted in CASES:
        tag = "lame_%g_%s" % (nu, formulation[:4].lower())
        deck = pr.derive_deck(DECK, tag + ".dat", replace=[
            (MATERIAL_CARD, "NU=%g, FORMULATION=%s" % (nu, formulation))])
        summary, _ = pr.run_deck(deck, tag)
        label = "nu = %g %s" % (nu, formulation)
        for track, radius in (("inner", R_IN), ("outer", R_OUT)):
            ref = lame_displacement(radius, nu)
            got = summary["uy_" + track]
            err = got / ref - 1.0
            detail = "u_Lame = %.6e m, measured %.6e m, error %+.4f %%" % (ref, got, 100 * err)
            if asserted:
                checks.check("%s: u(r = %g) within %.1f %% of Lame" % (label, radius,
                                                                        100 * DISPLACEMENT_RTOL),
                             abs(err) <= DISPLACEMENT_RTOL, detail)
            else:
                print("   info %s: u(r = %g): %s" % (label, radius, detail))
        if asserted:
            errs = stress_errors(tag, nu)
            checks.check("%s: element-centre sigma_rr, sigma_tt, sigma_zz within %.0f %% of p"
                         % (label, 100 * STRESS_TOL), max(errs) <= STRESS_TOL,
                         "max errors / p = %.2e, %.2e, %.2e" % tuple(errs))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
