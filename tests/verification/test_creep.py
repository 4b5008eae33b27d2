#!/usr/bin/python3
# pakfsi-test: timeout=120
"""Kelvin-Voigt creep: a thin layer in simple shear under a step shear traction.

Deck: inputs/examples/kv_creep.dat (layer [0, 1] x [0, 0.1] m, 10 x 2 quads, bottom clamped,
side edges on rollers u_y = 0 so that simple shear is the exact state, dead shear traction
tau = 1 Pa on the top from t = 0; MATERIAL=VISCOELASTIC, E = 3000 Pa, nu = 0.45, ETA = 1000 Pa s,
density 1e-3 kg/m^3 so inertia is negligible; backward Euler, dt = 0.01 s, 300 steps).
u_inf: the same deck static (*STEADY: the viscous stress vanishes at rest).
Reference (docs/theory.md 2.4, small strain; shear strain here ~1e-3):
  u(t) / u_inf = 1 - exp(-t / t_r),  t_r = eta / G,  G = E / (2 (1 + nu)),  u_inf = tau h / G.
Backward Euler solves eta du/dt + G u = tau h exactly as u_n / u_inf = 1 - (1 + dt / t_r)^(-n):
its first-order error against the exponential is about (dt / (2 t_r)) (t / t_r) exp(-t / t_r)
(relative to u_inf): at t = t_r, 0.19 % of u_inf (0.3 % of u) for dt / t_r = 0.0103.
Pass: the run reaches END = 3 s; u_inf within 0.5 % of tau h / G; u(t) / u_inf within 2 % of
1 - exp(-t / t_r) at t / t_r = 0.25, 0.5, 1, 2, 3; and within 1e-5 (absolute) of the
backward-Euler sequence (so the time integration of the viscous term is the stated scheme).
Run time: about 1 s.
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pakfsi_run as pr  # noqa: E402

DECK = "inputs/examples/kv_creep.dat"
TRANSIENT_CARD = "*TRANSIENT, DT=0.01, END=3.0, OUTPUT_EVERY=300, SCHEME=EULER"
STATIC_CARD = "*STEADY, LOAD_STEPS=1"
E, NU, ETA, TAU, HEIGHT, DT = 3000.0, 0.45, 1000.0, 1.0, 0.1, 0.01    # SI, as in the deck
END_TIME = 3.0                                 # s, as in the deck
TIMES = (0.25, 0.5, 1.0, 2.0, 3.0)             # t / t_r where the creep curve is checked
U_INF_RTOL = 0.005
CREEP_RTOL = 0.02
SCHEME_ATOL = 1e-5


def main():
    checks = pr.Checks()
    shear = E / (2.0 * (1.0 + NU))
    t_relax = ETA / shear
    static = pr.derive_deck(DECK, "static.dat", replace=[(TRANSIENT_CARD, STATIC_CARD)])
    u_inf = pr.run_deck(static, "static")[0]["ux_top"]
    u_ref = TAU * HEIGHT / shear
    err = u_inf / u_ref - 1.0
    checks.check("static u_inf within %.1f %% of tau h / G" % (100 * U_INF_RTOL),
                 abs(err) <= U_INF_RTOL,
                 "tau h / G = %.6e m, measured %.6e m (%+.4f %%)" % (u_ref, u_inf, 100 * err))

    summary, wall = pr.run_deck(pr.repo_path(DECK), "creep")
    header, rows = pr.load_history("creep")
    t = pr.history_column(header, rows, "time")
    u = pr.history_column(header, rows, "ux_top") / u_inf
    checks.check("the run reached END = %g s" % END_TIME, abs(t[-1] - END_TIME) <= 1e-9 * END_TIME,
                 "last time %.9g s after %d steps" % (t[-1], t.size))
    print("creep: t_r = eta / G = %.5f s, dt / t_r = %.4f, %d steps, %.1f s"
          % (t_relax, DT / t_relax, summary["steps"], wall))
    print("   t/t_r    u/u_inf      1-exp(-t/t_r)  rel.err    backward Euler  diff")
    worst_exact, worst_scheme = 0.0, 0.0
    for frac in TIMES:
        i = int(np.argmin(np.abs(t - frac * t_relax)))
        n = int(round(t[i] / DT))
        exact = 1.0 - math.exp(-t[i] / t_relax)
        scheme = 1.0 - (1.0 + DT / t_relax) ** (-n)
        rel = u[i] / exact - 1.0
        worst_exact = max(worst_exact, abs(rel))
        worst_scheme = max(worst_scheme, abs(u[i] - scheme))
        print("   %.4f   %.6f     %.6f       %+.3f %%   %.6f        %.1e"
              % (t[i] / t_relax, u[i], exact, 100 * rel, scheme, u[i] - scheme))
    checks.check("u(t)/u_inf within %.0f %% of 1 - exp(-t G / eta) at t/t_r = %s"
                 % (100 * CREEP_RTOL, ", ".join("%g" % f for f in TIMES)),
                 worst_exact <= CREEP_RTOL, "worst %.3f %%" % (100 * worst_exact))
    checks.check("u(t)/u_inf equals the backward-Euler sequence within %.0e" % SCHEME_ATOL,
                 worst_scheme <= SCHEME_ATOL, "worst difference %.1e" % worst_scheme)
    return checks.finish()


if __name__ == "__main__":
    pr.main_guard(main)
