#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Planar channel and axisymmetric pipe Poiseuille flow against the exact solutions, on three
meshes from meshgen + tri2quad (decks inputs/examples/poiseuille_planar.dat, _pipe.dat).

References (REFERENCES.md, Poiseuille flow), G = -dp/dx = 2, mu = 1:
  planar:  u(y) = G y (H - y) / (2 mu), Q = G H^3 / (12 mu) = 1/6 per unit depth
  pipe:    u(r) = G (R^2 - r^2) / (4 mu), Q = pi G R^4 / (8 mu) = pi / 4
  pressure drop between x = 1 and x = 3: G * 2 = 4 Pa (both)
Checks, per case: the RMS nodal velocity error (relative to u_max), the flow-rate error and the
pressure-drop error fall at every refinement; the observed order of the velocity error and of the
flow rate between the two finest meshes is >= 1.8 (O(h^2)); on the finest mesh the velocity error is
below 0.5 %, the flow rate within 0.5 % and the pressure drop within 0.5 %.
(Run and read-back helpers: tests/verification/pakfsi_run.py.)
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

SIZES = [0.2, 0.1, 0.05]
G, MU = 2.0, 1.0
DOMAIN_AREA = 4.0            # channel / pipe section [0,4] x [0,1] [m^2]
CASES = {
    "planar": dict(deck="inputs/examples/poiseuille_planar.dat",
                   u=lambda x, y: G * y * (1.0 - y) / (2 * MU), umax=G / (8 * MU), q=1.0 / 6.0),
    "pipe": dict(deck="inputs/examples/poiseuille_pipe.dat",
                 u=lambda x, y: G * (1.0 - y ** 2) / (4 * MU), umax=G / (4 * MU), q=math.pi / 4),
}
DP_EXACT = 4.0


def run_case(name, case, size):
    """Run the deck with mesh SIZE=size; return (h_eff, velocity error, Q error, dp error)."""
    deck = pr.derive_deck(case["deck"], "%s_%g.dat" % (name, size),
                          replace=[("*MESH, SIZE=0.1", "*MESH, SIZE=%g" % size)])
    out = "%s_%g" % (name, size)
    summary, _ = pr.run_deck(deck, out)
    fields = pr.read_fields(out)
    xy, vel = fields["xy"], fields["velocity"]
    exact = case["u"](xy[:, 0], xy[:, 1])
    err_u = math.sqrt(np.mean((vel[:, 0] - exact) ** 2 + vel[:, 1] ** 2)) / case["umax"]
    err_q = abs(summary["flux"]["outlet"] / case["q"] - 1.0)
    err_dp = abs(summary["dp"] / DP_EXACT - 1.0)
    h_eff = math.sqrt(DOMAIN_AREA / summary["mesh"]["quads"])
    return h_eff, err_u, err_q, err_dp


def main():
    checks = pr.Checks()
    for name, case in CASES.items():
        rows = [run_case(name, case, s) for s in SIZES]
        print("%s Poiseuille: reference u(y) and Q = %.6f, dp = %.1f" % (name, case["q"], DP_EXACT))
        print("   h_eff      err_u(rms)   err_Q        err_dp")
        for r in rows:
            print("   %.5f   %.3e    %.3e    %.3e" % r)
        order_u = pr.observed_order(rows[1][1], rows[2][1], rows[1][0], rows[2][0])
        order_q = pr.observed_order(rows[1][2], rows[2][2], rows[1][0], rows[2][0])
        print("   observed order (two finest): velocity %.2f, flow rate %.2f (need >= 1.8)"
              % (order_u, order_q))
        checks.check("errors fall at every refinement",
                     all(rows[i + 1][k] < rows[i][k] for i in range(2) for k in (1, 2)))
        checks.check("velocity order >= 1.8", order_u >= 1.8)
        checks.check("flow-rate order >= 1.8", order_q >= 1.8)
        checks.check("finest velocity error < 0.5 %", rows[2][1] < 5e-3)
        checks.check("finest flow-rate error < 0.5 %", rows[2][2] < 5e-3)
        checks.check("finest pressure-drop error < 0.5 %", rows[2][3] < 5e-3)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
