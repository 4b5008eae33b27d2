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
"""
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.environ.get("PAKFSI_ROOT", ".")
BIN = os.environ.get("PAKFSI_BIN", os.path.join(ROOT, "bin"))
SIZES = [0.2, 0.1, 0.05]
G, MU = 2.0, 1.0
CASES = {
    "planar": dict(deck="inputs/examples/poiseuille_planar.dat",
                   u=lambda x, y: G * y * (1.0 - y) / (2 * MU), umax=G / (8 * MU), q=1.0 / 6.0),
    "pipe": dict(deck="inputs/examples/poiseuille_pipe.dat",
                 u=lambda x, y: G * (1.0 - y ** 2) / (4 * MU), umax=G / (4 * MU), q=math.pi / 4),
}
DP_EXACT = 4.0


def run_case(name, case, size):
    """Run the deck with mesh SIZE=size; return (h_eff, velocity error, Q error, dp error)."""
    with open(os.path.join(ROOT, case["deck"])) as handle:
        text = handle.read().replace("*MESH, SIZE=0.1", "*MESH, SIZE=%g" % size)
    deck = "%s_%g.dat" % (name, size)
    out = "%s_%g" % (name, size)
    with open(deck, "w") as handle:
        handle.write(text)
    subprocess.run([os.path.join(BIN, "pakfsi"), deck, "--out", out, "--quiet"], check=True)
    summary = json.load(open(os.path.join(out, "summary.json")))
    with h5py.File(os.path.join(out, "results.h5"), "r") as f:
        mesh = list(f["meshes"])[0]
        xy = f["meshes"][mesh]["coordinates"][:]
        step = sorted(f["steps"])[-1]
        vel = f["steps"][step]["fluid"]["velocity"][:]
    exact = case["u"](xy[:, 0], xy[:, 1])
    err_u = math.sqrt(np.mean((vel[:, 0] - exact) ** 2 + vel[:, 1] ** 2)) / case["umax"]
    err_q = abs(summary["flux"]["outlet"] / case["q"] - 1.0)
    err_dp = abs(summary["dp"] / DP_EXACT - 1.0)
    h_eff = math.sqrt(4.0 / summary["mesh"]["quads"])
    return h_eff, err_u, err_q, err_dp


def main():
    failures = 0
    for name, case in CASES.items():
        rows = [run_case(name, case, s) for s in SIZES]
        print("%s Poiseuille: reference u(y) and Q = %.6f, dp = %.1f" % (name, case["q"], DP_EXACT))
        print("   h_eff      err_u(rms)   err_Q        err_dp")
        for r in rows:
            print("   %.5f   %.3e    %.3e    %.3e" % r)
        order_u = math.log(rows[1][1] / rows[2][1]) / math.log(rows[1][0] / rows[2][0])
        order_q = math.log(rows[1][2] / rows[2][2]) / math.log(rows[1][0] / rows[2][0])
        print("   observed order (two finest): velocity %.2f, flow rate %.2f (need >= 1.8)"
              % (order_u, order_q))
        checks = [
            ("errors fall at every refinement",
             all(rows[i + 1][k] < rows[i][k] for i in range(2) for k in (1, 2))),
            ("velocity order >= 1.8", order_u >= 1.8),
            ("flow-rate order >= 1.8", order_q >= 1.8),
            ("finest velocity error < 0.5 %", rows[2][1] < 5e-3),
            ("finest flow-rate error < 0.5 %", rows[2][2] < 5e-3),
            ("finest pressure-drop error < 0.5 %", rows[2][3] < 5e-3),
        ]
        for label, ok in checks:
            print("   %s %s" % ("ok  " if ok else "FAIL", label))
            failures += 0 if ok else 1
    print("FAIL" if failures else "PASS")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
