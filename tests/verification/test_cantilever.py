#!/usr/bin/python3
# pakfsi-test: timeout=300
"""Slender cantilever under a tip dead load (Euler elastica), k = P L^2 / (E I) = 1 and 3.

Deck: inputs/examples/cantilever_elastica.dat (L = 1 m, H = 0.02 m, plane strain, SVK, nu = 0,
E I = 1 N m^2 per unit depth, mesh 800 x 4, k = 1: TY = -50 Pa, 5 load steps); k = 3 is the
same deck with TY = -150 Pa and 8 load steps.
Reference (REFERENCES.md, "Slender cantilever under a tip dead load"), relative to L:
  k = 1: shortening u/L = 0.05643, deflection w/L = 0.30172, tip rotation 0.46135 rad
  k = 3: u/L = 0.25442, w/L = 0.60325, rotation 0.98602 rad
u, w: displacement of the tracked node at the middle of the free end; rotation: angle of the
deformed end face (its bottom-to-top chord in results.h5) from the vertical.
Pass: each of u/L, w/L and the rotation within 1 % of the table.
Mesh (measured, k = 1, errors of u/L, w/L): 400 x 2: -1.27 %, -0.62 %; 800 x 4: -0.27 %, -0.13 %;
800 x 8: -0.27 %, -0.13 % (the thickness count does not matter: the error is the bilinear quad's
parasitic shear, ~(G/E) (element length / H)^2); 1600 x 4: -0.02 %, -0.01 %. 800 x 4 is enough.
Run time: about 7 s.
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/cantilever_elastica.dat"
LENGTH = 1.0                     # beam length L [m]
LOAD_CARD = "TY=-50.0"           # k = 1 tip traction in the deck [Pa]
STEPS_CARD = "LOAD_STEPS=5"
CASES = (   # k, TY [Pa], load steps, u/L, w/L, rotation [rad] (REFERENCES.md)
    (1, -50.0, 5, 0.05643, 0.30172, 0.46135),
    (3, -150.0, 8, 0.25442, 0.60325, 0.98602),
)
RTOL = 0.01                      # 1 % of each reference value


def end_face_rotation(out):
    """Rotation [rad] of the free end face x = L: angle of its deformed bottom-to-top chord."""
    fields = pr.read_solid_fields(out, "beam")
    xy, disp = fields["xy"], fields["displacement"]
    on_end = np.flatnonzero(np.abs(xy[:, 0] - LENGTH) <= 1e-9 * LENGTH)
    if on_end.size < 2:
        raise pr.TestFailure("end_face_rotation: fewer than 2 nodes on x = L")
    bottom = on_end[np.argmin(xy[on_end, 1])]
    top = on_end[np.argmax(xy[on_end, 1])]
    chord = (xy[top] + disp[top]) - (xy[bottom] + disp[bottom])
    return math.atan2(chord[0], chord[1])


def main():
    checks = pr.Checks()
    for k, traction, steps, u_ref, w_ref, rot_ref in CASES:
        out = "elastica_k%d" % k
        deck = pr.derive_deck(DECK, out + ".dat", replace=[
            (LOAD_CARD, "TY=%.1f" % traction), (STEPS_CARD, "LOAD_STEPS=%d" % steps)])
        summary, wall = pr.run_deck(deck, out)
        got = {"u/L": -summary["ux_tip"] / LENGTH, "w/L": -summary["uy_tip"] / LENGTH,
               "rotation": end_face_rotation(out)}
        print("k = %d: TY = %g Pa, %d load steps, %d Newton iterations, %d unknowns, %.1f s"
              % (k, traction, steps, summary["newton_iterations"], summary["dofs"], wall))
        for label, ref in (("u/L", u_ref), ("w/L", w_ref), ("rotation", rot_ref)):
            err = got[label] / ref - 1.0
            checks.check("k = %d tip %s within %.0f %% of the elastica" % (k, label, 100 * RTOL),
                         abs(err) <= RTOL, "reference %.5f, measured %.5f, error %+.3f %%"
                         % (ref, got[label], 100 * err))
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
