#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Volume change of a neo-Hookean body under uniform external pressure (pure dilatation).

Deck: inputs/examples/sphere_pressure.dat: axisymmetric sphere R = 1 m (half disk on the axis),
E = 1000 Pa, nu = 0.45, MEAN_DILATATION, kappa = E / (3 (1 - 2 nu)), follower pressure
P = 0.1 kappa ramped over 0.5 s, TRANSIENT with a tiny density (quasi-static; a free body is
singular in statics). Derived cases:
  sphere, INCOMPRESSIBLE (mu = E / 3), P = 100 mu;
  planar (plane-strain) disk: the same deck without *FLOW, GEOMETRY=AXISYMMETRIC.
References (uniform F, so the isochoric stress of a pure dilatation vanishes in 3D):
  sphere: F = l I, J = l^3, sigma = kappa (J - 1) I = -P I  =>  J = 1 - P / kappa = 0.9;
  incompressible sphere: J = 1 (V = V0), sigma = -P I;
  plane-strain disk: F = diag(l, l, 1), J = l^2, in-plane stress
     sigma_xx = mu J^(-5/3) (l^2 - 1) / 3 + kappa (J - 1) = -P, solved for l by bisection here.
Pass: volume ratio (summary.json volume_ratio) within 0.5 % of J (sphere and disk) and within
0.1 % of 1 (incompressible); every element: |J_e - J| <= 1e-6 and in-plane Cauchy stress
|sigma_xx + P|, |sigma_yy + P|, |sigma_xy| <= 1e-6 P (the discrete solution is homogeneous,
so exact up to the Newton tolerance).
Run time: about 1 s.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/sphere_pressure.dat"
SOLID = "ball"
MATERIAL_CARD = "NU=0.45, FORMULATION=MEAN_DILATATION"
LOAD_CARD = "P=333.3333333333333"
AXISYMMETRIC_CARD = "*FLOW, GEOMETRY=AXISYMMETRIC"
E, NU = 1000.0, 0.45                       # Pa, - (as in the deck)
KAPPA = E / (3.0 * (1.0 - 2.0 * NU))
MU = E / (2.0 * (1.0 + NU))
MU_INCOMPRESSIBLE = E / 3.0
VOLUME_RTOL = 0.005                       # compressible cases, of J
INCOMPRESSIBLE_TOL = 0.001                # |V / V0 - 1|
FIELD_TOL = 1e-6                          # element J (absolute) and stress (of P)
BISECTION_STEPS = 200


def plane_strain_stretch(pressure):
    """In-plane stretch l of a plane-strain neo-Hookean disk under external pressure."""
    def stress_plus_p(stretch):
        jac = stretch * stretch
        return (MU * jac ** (-5.0 / 3.0) * (jac - 1.0) / 3.0 + KAPPA * (jac - 1.0) + pressure)
    low, high = 0.1, 1.0                  # stress_plus_p(low) < 0 < stress_plus_p(high)
    for _ in range(BISECTION_STEPS):
        mid = 0.5 * (low + high)
        if stress_plus_p(mid) > 0.0:
            high = mid
        else:
            low = mid
    return 0.5 * (low + high)


def run_case(checks, tag, replace, pressure, j_ref, volume_tol):
    """Run one derived deck and check its volume ratio and element fields."""
    deck = pr.derive_deck(DECK, tag + ".dat", replace=replace)
    summary, _ = pr.run_deck(deck, tag)
    ratio = summary["solids"][SOLID]["volume_ratio"]
    err = ratio - j_ref
    checks.check("%s: volume ratio within %.1f %% of J = %.10f" % (tag, 100 * volume_tol, j_ref),
                 abs(err) <= volume_tol * j_ref,
                 "P = %.6g Pa, measured V/V0 = %.10f, error %+.2e" % (pressure, ratio, err))
    fields = pr.read_solid_fields(tag, SOLID)
    j_err = float(np.max(np.abs(fields["J"] - j_ref)))
    stress = fields["stress"]
    s_err = float(max(np.max(np.abs(stress[:, 0] + pressure)),
                      np.max(np.abs(stress[:, 1] + pressure)),
                      np.max(np.abs(stress[:, 2])))) / pressure
    checks.check("%s: homogeneous state, every element J and sigma = -P I" % tag,
                 j_err <= FIELD_TOL and s_err <= FIELD_TOL,
                 "max |J_e - J| = %.1e, max stress error / P = %.1e (tolerance %.0e)"
                 % (j_err, s_err, FIELD_TOL))


def main():
    checks = pr.Checks()
    pressure = 0.1 * KAPPA
    print("kappa = %.6g Pa, mu = %.6g Pa, P = 0.1 kappa = %.6g Pa" % (KAPPA, MU, pressure))
    run_case(checks, "sphere_md", [], pressure, 1.0 - pressure / KAPPA, VOLUME_RTOL)
    p_inc = 100.0 * MU_INCOMPRESSIBLE
    run_case(checks, "sphere_incompressible",
             [(MATERIAL_CARD, "FORMULATION=INCOMPRESSIBLE"), (LOAD_CARD, "P=%.17g" % p_inc)],
             p_inc, 1.0, INCOMPRESSIBLE_TOL)
    stretch = plane_strain_stretch(pressure)
    print("plane-strain disk: l = %.12f from sigma_xx(l) = -P" % stretch)
    run_case(checks, "disk_planar", [(AXISYMMETRIC_CARD, "** planar variant")], pressure,
             stretch * stretch, VOLUME_RTOL)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
